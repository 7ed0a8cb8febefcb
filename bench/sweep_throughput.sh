#!/usr/bin/env bash
# Sweep throughput: the 1000-case passive pedestrian sweep (scenarios/sweeps/
# pedestrian_below_knee_lhs.toml: 150 ms cases, Latin-hypercube over speed, impact height, knee
# flexion and ankle dorsiflexion) on 1 and on 2 threads, whole sweeps timed from the command line.
# Prints, per thread count: cases per second (wall), CPU seconds per case, the simulated time run
# (a diverged case stops early), and the speed-up from 1 to 2 threads; checks that the rows are
# the same. Other processes on the machine lower the wall-clock figures: the load average before
# and after each run is printed beside them. Usage (Release build):
#   bench/sweep_throughput.sh [build/legsim] [jobs list, default "1 2"] [cases, default 1000]
# With a case count other than 1000 the same sweep is drawn with that many cases (its
# latin_hypercube.count replaced; issue 16's target: 10 000 cases on 2 threads in 5 min).
# A thread count listed more than once is run again and its best rate kept ("1 2 1 2 1 2": the
# best of three, for a machine that other jobs share).
set -euo pipefail
cd "$(dirname "$0")/.."
legsim=${1:-build/legsim}
jobs_list=${2:-1 2}
sweep=scenarios/sweeps/pedestrian_below_knee_lhs.toml
count=${3:-1000}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
if [ "$count" != 1000 ]; then
  # The base is a built-in name, so the copy resolves it wherever it lies.
  sed "s/^count = 1000$/count = $count/" "$sweep" > "$scratch/sweep.toml"
  grep -q "^count = $count$" "$scratch/sweep.toml" || { echo "cannot set the case count"; exit 2; }
  sweep="$scratch/sweep.toml"
fi
echo "sweep $sweep; $(nproc) cores"
declare -A rate
for j in $jobs_list; do
  load=$(cut -d' ' -f1 /proc/loadavg)
  rm -rf "$scratch/jobs$j"
  TIMEFORMAT='%R %U %S'
  times=$({ time "$legsim" sweep "$sweep" --out "$scratch/jobs$j" --jobs "$j" --quiet \
              2>/dev/null || [ $? -eq 3 ]; } 2>&1)
  read -r wall user sys <<< "$times"
  results="$scratch/jobs$j/results.csv"
  cases=$(($(wc -l < "$results") - 1))
  completed=$(grep -c ',completed,' "$results" || true)
  # simulated_time is the last column but one (numbers only, no quoting).
  simulated=$(tail -n +2 "$results" | sed -E 's/.*,([^,]*),[^,]*$/\1/' | awk '{s += $1} END {print s}')
  this=$(echo "$cases / $wall" | bc -l)
  if [ -z "${rate[$j]:-}" ] || [ "$(echo "$this > ${rate[$j]}" | bc)" = 1 ]; then rate[$j]=$this; fi
  printf "jobs %s: %d cases (%d completed, %.1f s simulated) in %.1f s wall: %.2f cases/s; %.1f ms CPU per case; load average %s before, %s after\n" \
    "$j" "$cases" "$completed" "$simulated" "$wall" "$this" \
    "$(echo "1000 * ($user + $sys) / $cases" | bc -l)" "$load" "$(cut -d' ' -f1 /proc/loadavg)"
done
if [ -n "${rate[1]:-}" ] && [ -n "${rate[2]:-}" ]; then
  printf "best: %.2f cases/s on 1 thread, %.2f on 2; speed-up 1 -> 2 threads: %.2f\n" \
    "${rate[1]}" "${rate[2]}" "$(echo "${rate[2]} / ${rate[1]}" | bc -l)"
  # The rows do not depend on the number of threads (all columns but the wall time).
  if cmp -s <(sed 's/,[^,]*$//' "$scratch/jobs1/results.csv") \
            <(sed 's/,[^,]*$//' "$scratch/jobs2/results.csv"); then
    echo "rows identical for 1 and 2 threads"
  else
    echo "rows DIFFER between 1 and 2 threads"; exit 1
  fi
fi
