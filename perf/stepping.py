#!/usr/bin/python3
"""WCSPH's ways to step, per simulated second and against a reference in time: case A by the
engine's defaults (cases/dambreak.toml) with the predictor-corrector, position Verlet, and
Verlet with dual stepping (time.stepping = "dual", with and without the density's
re-initialisation) at several Courant numbers, and with --riemann the Riemann formulation
(wcsph.formulation = "riemann") by each of them, each run once, in turns, on the same machine.
Per run it prints the wall time and its ratio to the old defaults' (the predictor-corrector at
Courant 0.3; the defaults are now Verlet with dual stepping at Courant 0.6), the steps, the steps a neighbour list served, and the floor probe beside the
reference run's (the predictor-corrector at Courant 0.1): its mean over 0.3 s to t_end and that
mean's difference from the reference's, its noise (the RMS of the series less its 10 ms running
mean) and the RMS difference of the two running means from 0.05 s on. The flow is chaotic: two
runs that differ little (Verlet, and dual stepping without re-initialisation at the same
Courant number: round-off, and the steps one list a step's skin shortens) differ by tens of
Pa there too.

    perf/stepping.py [--dr0 0.0025] [--t-end 0.5] [--courants 0.3,0.6,0.8] [--riemann] [--keep DIR [--reuse]]

Needs Debian's python3-h5py and numpy. At dr0 = 0.0025 to 0.5 s: about 8 minutes on 2 cores.
"""
import argparse
import os
import sys

import h5py
import numpy as np

from wisp_runs import add_common_arguments, output_dir, run_case

PC = ["time.integrator=predictor_corrector"]   # the defaults until issue 34 (item 5)
VERLET = ["time.integrator=verlet", "time.stepping=single"]
DUAL = ["time.integrator=verlet", "time.stepping=dual"]
RIEMANN = ["wcsph.formulation=riemann"]


def probes(path):
    with h5py.File(path, "r") as f:
        floor = f["probes"]["floor_x0.4"]
        s = f["summary"].attrs
        return (floor["t"][()], floor["value"][()]), float(s["wall_s"]), int(s["steps"]), int(s["advection_steps"])


def running_mean(values, width):
    return np.convolve(values, np.ones(width) / width, mode="same")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dr0", type=float, default=0.0025)
    ap.add_argument("--t-end", type=float, default=0.5)
    ap.add_argument("--courants", default="0.3,0.6,0.8", help="the Courant numbers of the dual runs")
    ap.add_argument("--riemann", action="store_true",
                    help="add the Riemann formulation (wcsph.formulation = riemann) by each way to step, after the others")
    ap.add_argument("--reuse", action="store_true", help="with --keep: read the runs already there instead of running them")
    add_common_arguments(ap)
    args = ap.parse_args()
    outdir = output_dir(args, "wisp_stepping_")
    base = [f"domain.dr0={args.dr0}", f"time.t_end={args.t_end}", "output.every=0.05"]
    runs = [("reference: predictor-corrector, Courant 0.1", PC + ["time.courant=0.1"]),
            ("predictor-corrector, Courant 0.3 (the old defaults)", PC),
            ("Verlet, Courant 0.3", VERLET)]
    for c in args.courants.split(","):
        runs.append((f"Verlet, dual, Courant {c}", DUAL + [f"time.courant={c}"]))
        runs.append((f"Verlet, dual, no re-initialisation, Courant {c}", DUAL + [f"time.courant={c}", "time.density_reinit=none"]))
    if args.riemann:
        runs += [("Riemann, predictor-corrector, Courant 0.3", RIEMANN + PC), ("Riemann, Verlet, Courant 0.3", RIEMANN + VERLET)]
        runs += [(f"Riemann, Verlet, dual, Courant {c}", RIEMANN + DUAL + [f"time.courant={c}"]) for c in args.courants.split(",")]
    results = []
    for k, (name, sets) in enumerate(runs):
        out = os.path.join(outdir, f"run{k}.h5")
        if not (args.reuse and os.path.exists(out)):
            _, proc = run_case(args.wisp, "dambreak.toml", out, base + sets, args.threads)
            if proc.returncode != 0:
                print(f"{name}: failed: {proc.stderr.strip()}")
                continue
        results.append((name, probes(out)))
        print(f"ran {name} ({results[-1][1][1]:.1f} s)", file=sys.stderr)
    default_wall = results[1][1][1]
    times = np.arange(0.05, args.t_end, 5e-4)
    late = times >= 0.3
    width = 20   # 10 ms
    ref_on = np.interp(times, *results[0][1][0])
    ref, ref_mean = running_mean(ref_on, width), ref_on[late].mean()
    print(f"case A (cases/dambreak.toml), dr0 = {args.dr0}, to t = {args.t_end} s, {args.threads} threads; the floor probe "
          f"(x = 0.4 m) beside the reference's")
    print(f"{'run':50s} {'wall s':>6s} {'/ defaults':>10s} {'steps':>6s} {'a list':>6s} {'mean Pa':>7s} {'vs ref':>7s} "
          f"{'noise Pa':>8s} {'RMS Pa':>6s}")
    for name, (floor, wall, steps, lists) in results:
        on = np.interp(times, *floor)
        smooth = running_mean(on, width)
        mean = on[late].mean()
        noise = np.sqrt(np.mean((on - smooth)[late] ** 2))
        print(f"{name:50s} {wall:6.1f} {wall / default_wall:10.3f} {steps:6d} {steps / lists:6.2f} {mean:7.1f} "
              f"{100 * (mean / ref_mean - 1):+6.2f}% {noise:8.1f} {np.sqrt(np.mean((smooth - ref) ** 2)):6.1f}")


if __name__ == "__main__":
    main()
