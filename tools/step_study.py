#!/usr/bin/env python3
"""Runs one scenario at several time steps and tabulates the outputs a user reads.

    tools/step_study.py SCENARIO [--steps 0.1,0.05,0.025,0.0125] [--legsim build/legsim]
                        [--set key=value ...] [--out DIR] [--markdown]

Each step is one `legsim run --set simulation.time_step="<s> ms"`; the outputs are read from its
summary.json (criteria, peaks of the ligament forces, the knee channels, the impactor force, the
first failure time, the end of the evaluation window), all over the run's evaluation window. The table shows each output per step, the differences between successive
steps, their ratio (2 for a first-order output when the step halves) and the Richardson estimate
of the converged value from the last three steps, with the shipped (first) step's error against it.
"""
import argparse
import json
import math
import os
import subprocess
import sys


def run_case(legsim, scenario, step_ms, overrides, out_dir):
    sets = ["--set", f'simulation.time_step="{step_ms} ms"']
    for o in overrides:
        sets += ["--set", o]
    os.makedirs(out_dir, exist_ok=True)
    proc = subprocess.run([legsim, "run", scenario, "--out", out_dir, *sets],
                          capture_output=True, text=True)
    with open(os.path.join(out_dir, "summary.json")) as f:
        return proc.returncode, json.load(f)


def outputs(summary):
    """The outputs a user reads, name -> (value, unit[, at the window's end]): those of injury/StepRefinement.h
    (userOutputs, what `legsim run --convergence` compares), with the criteria narrowed to the
    headline ones (TI, femur bending and compression) and the knee channels in mm and deg, so the
    table stays readable; and the count of failed fibres."""
    out = {}
    peaks = summary.get("peaks", {})

    def largest(channel):
        p = peaks.get(channel)
        if p is None:
            return None
        return p["max"] if abs(p["max"]) >= abs(p["min"]) else p["min"]

    def edge(channel):  # the value came in the window's last step (summary.json, session 9)
        p = peaks[channel]
        key = "max_at_window_end" if abs(p["max"]) >= abs(p["min"]) else "min_at_window_end"
        return bool(p.get(key, False))

    for name, p in sorted(peaks.items()):
        if name.endswith((".ACL.force", ".PCL.force", ".MCL.force", ".LCL.force")):
            out[name] = (p["max"], "N", bool(p.get("max_at_window_end", False)))
        elif name.endswith((".knee.bending_angle",)):
            out[name] = (math.degrees(largest(name)), "deg", edge(name))
        elif name.endswith((".knee.shear_displacement",)):
            out[name] = (1000 * largest(name), "mm", edge(name))
        elif name == "impactor.force" or name.endswith(".impactor.force"):
            out[name] = (p["max"], "N", bool(p.get("max_at_window_end", False)))
    for c in summary.get("criteria", []):
        if c["name"].endswith(("tibia_index_revised", "bending_moment_peak", "axial_compression")):
            out[c["name"]] = (c["value"], c["unit"], bool(c.get("at_window_end", False)))
    # Failures inside the evaluation window (ADR 0021), and where the window closed.
    window = summary.get("evaluation_window", {}).get("end_s", float("inf"))
    times = [e["time_s"] for e in summary.get("ligament_failures", []) if e["time_s"] <= window]
    out["first ligament failure"] = (1000 * min(times) if times else float("nan"), "ms")
    out["failed fibres"] = (float(len(times)), "1")
    if math.isfinite(window):
        out["evaluation window end"] = (1000 * window, "ms")
    return out


# The smallest ratio of successive changes (observed order 0.5) from which the Richardson
# estimate is used: nearer 1 the values are not yet in their asymptotic range, and the estimate
# c + d2 / (r - 1) grows without bound (kajzer_shear_40kmh: knee shear 49.89 / 49.01 / 48.75 /
# 48.5 mm gave "44.67 mm converged", the LCL's 41.7 N gave 0.4 N). Then the finest value is used.
MIN_RATIO = 2 ** 0.5


def richardson(a, b, c):
    """Converged estimate and observed order from three values at steps h, h/2, h/4."""
    d1, d2 = b - a, c - b
    if d1 == 0 or d2 == 0 or d1 * d2 < 0:
        return c, float("nan")
    r = d1 / d2
    if r <= 1.0:  # the increments do not shrink: no estimate beyond the finest value
        return c, float("nan")
    if r < MIN_RATIO:  # order below 0.5: not yet asymptotic, c + d2 / (r - 1) would run away
        return c, math.log2(r)
    return c + d2 / (r - 1.0), math.log2(r)


def study(legsim, scenario, steps, overrides, out):
    """Runs the scenario at each step; returns (exit codes, rows, output names)."""
    rows, codes = [], []
    for s in steps:
        code, summary = run_case(legsim, scenario, s, overrides,
                                 os.path.join(out, f"{scenario}_{s}ms"))
        codes.append(code)
        rows.append(outputs(summary))
    names = sorted(set().union(*rows),
                   key=lambda n: (n.startswith(("first", "failed", "evaluation")), n))
    return codes, rows, names


def table_row(name, rows):
    """Values per step, observed order, extrapolated value and the first step's error."""
    vals = [r.get(name, (float("nan"), ""))[0] for r in rows]
    unit = next((r[name][1] for r in rows if name in r), "")
    est, p = (richardson(*vals[-3:]) if len(vals) >= 3 else (float("nan"), float("nan")))
    err = (vals[0] - est) / est if est != 0.0 and math.isfinite(est) else float("nan")
    return vals, unit, p, est, err


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--steps", default="0.1,0.05,0.025,0.0125", help="time steps, ms")
    ap.add_argument("--legsim", default="build/legsim")
    ap.add_argument("--set", action="append", default=[], dest="overrides")
    ap.add_argument("--out", default="/tmp/legsim_step_study")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    steps = [s.strip() for s in a.steps.split(",")]
    codes, rows, names = study(a.legsim, a.scenario, steps, a.overrides, a.out)
    sep = " | " if a.markdown else "  "
    head = ["output"] + [f"{s} ms" for s in steps] + ["order", "extrapolated", f"{steps[0]} ms err"]
    print(f"# {a.scenario}: exit codes {codes}")
    if a.markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
    else:
        print(sep.join(head))
    for n in names:
        vals, unit, p, est, err = table_row(n, rows)
        cells = [f"{n} [{unit}]"] + [f"{v:.4g}" for v in vals] + [f"{p:.2f}", f"{est:.4g}",
                                                                     f"{100 * err:+.1f} %"]
        print(("| " + " | ".join(cells) + " |") if a.markdown else sep.join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
