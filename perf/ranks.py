#!/usr/bin/python3
"""Ranks against threads on one machine: the same case as P MPI ranks x T threads, in turns.

For each configuration (scheme, dr0) it runs case A (cases/dambreak_wet.toml) for a fixed
number of steps as every layout in --layouts (default "1x2,2x1": one rank of two threads,
two ranks of one thread), --repeats times in turns, and prints each layout's time of a
step (the mean of /series step_wall_s over the steps after the first, the first rank's
clock; the median over the turns), its phases per step from /summary (the solve, the
assembly, the rest; the last turn's, over every step) and the shares between ranks
(seconds and bytes per step), and the ratio of each layout to the first. Layouts are
compared within one run of this script: this machine is noisy.

  perf/ranks.py                      # the issue's four configurations, 3 turns
  perf/ranks.py --preconditioners    # ISPH at its default tol 0.01: Jacobi and BoomerAMG
  perf/ranks.py --quick              # one small configuration, one turn
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile

import h5py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "cases", "dambreak_wet.toml")

# (label, dr0, steps, extra --set keys)
CONFIGURATIONS = [
    ("WCSPH", 0.0025, 300, []),
    ("WCSPH", 0.0005, 30, []),
    ("ISPH BoomerAMG 1e-6", 0.0025, 60, ["method.scheme=isph", "isph.preconditioner=boomeramg", "isph.tol=1e-6"]),
    ("ISPH BoomerAMG 1e-6", 0.00125, 30, ["method.scheme=isph", "isph.preconditioner=boomeramg", "isph.tol=1e-6"]),
]

# Where Jacobi and BoomerAMG cross on P ranks, at ISPH's default tolerance (0.01).
PRECONDITIONERS = [
    (f"ISPH {name} 0.01", dr0, steps, ["method.scheme=isph", f"isph.preconditioner={name}"])
    for dr0, steps in ((0.0025, 60), (0.00125, 30), (0.000625, 15))
    for name in ("jacobi", "boomeramg")
]


def run(wisp, layout, dr0, steps, keys, out):
    ranks, threads = layout
    command = [wisp, "run", CASE, "--quiet", "--threads", str(threads), "--out", out,
               "--set", f"domain.dr0={dr0}", "--set", f"time.max_steps={steps}", "--set", "output.every=100.0"]
    for k in keys:
        command += ["--set", k]
    if ranks > 1:
        command = ["mpirun", "--oversubscribe", "-np", str(ranks), "--bind-to", "core"] + command
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"ranks.py: {' '.join(command)} failed:\n{done.stderr}")
    with h5py.File(out, "r") as f:
        walls = f["series"]["step_wall_s"][...][1:]   # the first step sets up what the others reuse
        step = float(walls.mean())
        s = f["summary"].attrs
        n = int(s["steps"])
        phases = {k: float(s[k]) / n for k in ("ppe_solve", "ppe_assemble", "exchange")}
        phases["bytes"] = float(s["exchange_bytes"]) / n
        phases["particles"] = int(s["particles"]) + int(s["boundary_particles"])
    return step, phases


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--wisp", default=os.path.join(ROOT, "build", "wisp"))
    parser.add_argument("--layouts", default="1x2,2x1", help="ranks x threads, comma-separated")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="one small configuration, one turn")
    parser.add_argument("--preconditioners", action="store_true", help="ISPH at tol 0.01, Jacobi and BoomerAMG")
    a = parser.parse_args()
    layouts = [tuple(int(v) for v in l.split("x")) for l in a.layouts.split(",")]
    configurations = [("WCSPH", 0.01, 20, [])] if a.quick else PRECONDITIONERS if a.preconditioners else CONFIGURATIONS
    repeats = 1 if a.quick else a.repeats
    print("| case A | particles | layout (ranks x threads) | step (ms) | solve | assembly | rest | shares (ms, kB) | step / first layout's |")
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for label, dr0, steps, keys in configurations:
            times = {l: [] for l in layouts}
            phases = {}
            for _ in range(repeats):   # in turns, so that drift in the machine's speed hits every layout
                for l in layouts:
                    t, p = run(a.wisp, l, dr0, steps, keys, os.path.join(scratch, "r.h5"))
                    times[l].append(t)
                    phases[l] = p
            first = statistics.median(times[layouts[0]])
            for l in layouts:
                t = statistics.median(times[l])
                p = phases[l]
                rest = t - p["ppe_solve"] - p["ppe_assemble"]
                print(f"| {label}, dr0 = {dr0} | {p['particles']} | {l[0]} x {l[1]} | {1e3 * t:.2f} | {1e3 * p['ppe_solve']:.2f} | "
                      f"{1e3 * p['ppe_assemble']:.2f} | {1e3 * rest:.2f} | {1e3 * p['exchange']:.2f}, {p['bytes'] / 1e3:.0f} | "
                      f"{t / first:.3f} |", flush=True)


if __name__ == "__main__":
    main()
