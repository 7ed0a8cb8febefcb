#!/usr/bin/env bash
# One-step set-up on Debian 12 (as root): installs what is missing, builds in Release, then
#   ./setup.sh run   - runs the built-in default scenario and prints the injury summary
#   ./setup.sh test  - runs the whole test suite (CTest)
#   ./setup.sh asan  - the sanitizer job instead (CI, docs/fuzzing.md): clang with ASan, UBSan and
#                      libFuzzer in build-asan; the fuzz regressions and a short seeded fuzz run
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
pkgs="build-essential cmake pkg-config libode-dev libfcl-dev libsundials-dev libeigen3-dev \
libgtest-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev libopenmpi-dev"
# Only the sanitizer job needs clang (libFuzzer and the sanitizer runtimes are in libclang-rt).
[ "$mode" = asan ] && pkgs="$pkgs clang-14 libclang-rt-14-dev"
missing=$(dpkg-query -W -f='${Package} ${Status}\n' $pkgs 2>/dev/null | grep -v 'install ok installed' | cut -d' ' -f1 || true)
for p in $pkgs; do dpkg-query -W "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "${missing// /}" ]; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq $missing >/dev/null
fi
# The seeded fuzz driver under ASan and UBSan: the regressions, then the mutants of the Release
# suite's fuzz test (seed 1; its first 200 hold the constructor leak the fuzzer found) for at
# most FUZZ_SECONDS. Any finding, leak or sanitizer report fails the job.
if [ "$mode" = asan ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DLEGSIM_SANITIZE=ON -DLEGSIM_FUZZ=ON -DLEGSIM_BUILD_TESTS=OFF -DLEGSIM_BUILD_BENCH=OFF \
    -DLEGSIM_WERROR=OFF >/dev/null
  cmake --build build-asan -j "$(nproc)" --target legsim_fuzz_scenarios legsim_libfuzzer_scenarios
  fuzz=build-asan/tests/fuzz/legsim_fuzz_scenarios
  $fuzz tests/fuzz/regressions
  $fuzz --inputs 2000 --seed 1 --max-time "${FUZZ_SECONDS:-100}" --save build-asan/fuzz-findings
  exit 0
fi
# MPI sweeps (legsim sweep --mpi) when Open MPI is there.
mpi=OFF; dpkg-query -W -f='${Status}' libopenmpi-dev 2>/dev/null | grep -q 'ok installed' && mpi=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLEGSIM_WERROR=ON -DLEGSIM_MPI=$mpi >/dev/null
cmake --build build -j "$(nproc)"
case "$mode" in
  run) ./build/legsim run --out out ;;
  test) cd build && ctest --output-on-failure -j "$(nproc)" ;;
  *) echo "usage: ./setup.sh [run|test|asan]" >&2; exit 2 ;;
esac
