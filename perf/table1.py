#!/usr/bin/python3
"""The paper's Table 1: case A (cases/dambreak_wet.toml) by ISPH and by WCSPH at the
paper's five resolutions, wall time and mean dt of each run, beside the paper's figures
(a Core2 Duo T7500 laptop).

    /usr/bin/python3 perf/table1.py [--wisp build/wisp] [--t-end 3.2] [--threads 2]
                                    [--dr0 0.012,0.01,0.0075,0.005,0.0025] [--keep DIR]

The paper ran 3.2 s of flow; --t-end shortens every run alike (the paper's times are then
not comparable, its mean dt still is). Needs Debian's python3-h5py and python3-numpy.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "io", "python"))
from wisp_reader import Result  # noqa: E402
from wisp_runs import add_common_arguments, output_dir, run_case  # noqa: E402

# dr0: (particles, ISPH s, WCSPH s, ISPH mean dt, WCSPH mean dt), docs/method.md section 10.
PAPER = {
    0.0025: (11861, 15520, 77102, 1.8e-4, 1.6e-5),
    0.005: (3280, 1867, 11322, 3.8e-4, 3.4e-5),
    0.0075: (1461, 418, 3372, 7.3e-4, 5.2e-5),
    0.01: (820, 165, 1422, 9.5e-4, 7.2e-5),
    0.012: (560, 77, 810, 1.3e-3, 8.3e-5),
}


def run(wisp, dr0, scheme, t_end, threads, outdir):
    out = os.path.join(outdir, f"table1_{scheme}_{dr0}.h5")
    sets = [f"domain.dr0={dr0!r}", f"time.t_end={t_end!r}", "output.every=0", f"method.scheme={scheme}"]
    cmd, done = run_case(wisp, "dambreak_wet.toml", out, sets, threads)
    if done.returncode == 2:
        raise SystemExit(f"table1: {' '.join(cmd)}:\n{done.stderr}")
    if done.returncode != 0:   # the run failed: its summary says why and when; the table goes on
        print(f"# {scheme} at dr0 = {dr0}: {done.stderr.strip().splitlines()[0]}", flush=True)
    return Result(out).summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_common_arguments(ap)
    ap.add_argument("--t-end", type=float, default=3.2)
    ap.add_argument("--dr0", default="0.012,0.01,0.0075,0.005,0.0025")
    args = ap.parse_args()
    outdir = output_dir(args, "wisp_table1_")
    print(f"# case A, {args.t_end:g} s of flow, {args.threads} threads; wisp wall s and mean dt beside the paper's "
          f"(3.2 s on a Core2 Duo T7500)")
    print(f"{'dr0':>7} {'fluid':>6} {'paper':>6} | {'ISPH s':>8} {'WCSPH s':>8} {'ratio':>6} | "
          f"{'paper ISPH':>10} {'WCSPH':>7} {'ratio':>6} | {'dt ISPH':>9} {'dt WCSPH':>9} | {'paper dt':>8} {'':>8}")
    for dr0 in [float(v) for v in args.dr0.split(",")]:
        isph = run(args.wisp, dr0, "isph", args.t_end, args.threads, outdir)
        wcsph = run(args.wisp, dr0, "wcsph", args.t_end, args.threads, outdir)
        paper = PAPER.get(dr0)
        p = (f"{paper[0]:6d}", f"{paper[1]:10d}", f"{paper[2]:7d}", f"{paper[2] / paper[1]:6.1f}", f"{paper[3]:8.2g}",
             f"{paper[4]:8.2g}") if paper else (f"{'':6}", f"{'':10}", f"{'':7}", f"{'':6}", f"{'':8}", f"{'':8}")
        for name, r in (("ISPH", isph), ("WCSPH", wcsph)):
            if r["status"] != "completed":
                print(f"# {name} at dr0 = {dr0} stopped at t = {r['t']:.3g} s: its row times a shorter run")
        print(f"{dr0:7.4f} {int(isph['particles']):6d} {p[0]} | {isph['wall_s']:8.1f} {wcsph['wall_s']:8.1f} "
              f"{wcsph['wall_s'] / isph['wall_s']:6.1f} | {p[1]} {p[2]} {p[3]} | {isph['mean_dt']:9.3g} "
              f"{wcsph['mean_dt']:9.3g} | {p[4]} {p[5]}", flush=True)


if __name__ == "__main__":
    main()
