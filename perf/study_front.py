#!/usr/bin/python3
"""Run time against error: the dry dam break (cases/dambreak_dry.toml, Koshizuka & Oka
geometry) by WCSPH and by ISPH (DV and DI) at several resolutions, each run's wall time
against its surge-front error from Martin & Moyce (1952) Table 2 over 0.8 <= T <= 2.5.

    /usr/bin/python3 perf/study_front.py [--wisp build/wisp] [--n 24,40,60] [--threads 2]
                                         [--schemes wcsph,isph-dv,isph-di] [--keep DIR]
                                         [--set KEY=VALUE ...] [--compare KEY=VALUE ...]

--n lists the resolutions as particles across the column (dr0 = a / n, a = 0.146 m).
Prints one row per run: scheme, n, dr0, fluid particles, steps, wall s, mean dt, the
largest and the RMS relative front error, and each scheme's wall time against WCSPH's
at the same n. Then, with two or more resolutions, self-convergence: each run's RMS
relative difference from the finest run of the same scheme over the same times, with the
observed order between successive resolutions (the experiment is slowed by its gate and
friction, so its error alone cannot show convergence). --set gives every run a case-file
key beyond the scheme's own (e.g. --set boundary.wall_pressure=extrapolated). --compare
runs each (scheme, n) a second time with its keys added (after --set) and prints the two
runs' steps and wall times and the RMS relative difference of their fronts over the same
times (e.g. --schemes isph-di --n 40,80 --compare time.courant=0.25: how far a larger step
moves ISPH's front). Needs Debian's python3-h5py and python3-numpy.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "io", "python"))
from wisp_reader import Result  # noqa: E402
from wisp_runs import add_common_arguments, add_set_argument, chosen_schemes, key_value, output_dir, run_case  # noqa: E402

A = 0.146  # column width, m
SCHEMES = {
    "wcsph": [],
    "isph-dv": ["method.scheme=isph", "isph.variant=dv", "isph.surface_laplacian=brookshaw"],   # the paper's
    "isph-di": ["method.scheme=isph", "isph.variant=di"],
}


def martin_moyce():
    path = os.path.join(ROOT, "cases", "reference", "martin_moyce_1952_n2_2_a2.25in_table2_front.csv")
    rows = [line.strip().split(",") for line in open(path) if line[:1].isdigit()]
    T, Z = np.array([[float(r[0]), float(r[1])] for r in rows]).T
    keep = (T >= 0.8) & (T <= 2.5)
    return T[keep], Z[keep]


def run(wisp, n, scheme, threads, outdir, extra_sets, tag=""):
    out = os.path.join(outdir, f"dry_{scheme}_{n}{tag}.h5")
    sets = [f"domain.dr0={A / n!r}", "time.t_end=0.22", "output.every=0"] + SCHEMES[scheme] + extra_sets
    cmd, done = run_case(wisp, "dambreak_dry.toml", out, sets, threads)
    if done.returncode != 0:
        raise SystemExit(f"study_front: {' '.join(cmd)} failed:\n{done.stderr}")
    return Result(out)


def front_at(result, T_ref):
    """The run's front x / a at the times T_ref."""
    t, x = result.probes["front"]
    return np.interp(T_ref, t * np.sqrt(2 * 9.81 / A), x / A)


def front_errors(result, T_ref, Z_ref):
    rel = (front_at(result, T_ref) - Z_ref) / Z_ref
    return np.abs(rel).max(), np.sqrt(np.mean(rel ** 2))


def self_convergence(fronts, resolutions, schemes):
    """Each run's RMS relative difference from the finest run of its scheme, and the order."""
    finest = max(resolutions)
    print(f"# self-convergence: RMS relative front difference from n = {finest} of the same scheme")
    print(f"{'scheme':8} {'n':>3} {'diff':>8} {'order':>6}")
    for scheme in schemes:
        last = None
        for n in sorted(resolutions)[:-1]:
            diff = np.sqrt(np.mean(((fronts[scheme, n] - fronts[scheme, finest]) / fronts[scheme, finest]) ** 2))
            order = f"{np.log(last[1] / diff) / np.log(n / last[0]):6.2f}" if last and diff > 0 else f"{'':6}"
            print(f"{scheme:8} {n:3d} {100 * diff:7.2f}% {order}")
            last = (n, diff)


def compare(args, base, resolutions, schemes, outdir):
    """Each (scheme, n) again with --compare's keys: steps, wall s and the fronts' RMS
    difference at 35 times over 0.8 <= T <= 2.5 (not only the data's)."""
    T = np.linspace(0.8, 2.5, 35)
    print(f"# with {' '.join('--set ' + k for k in args.compare)} against without: RMS relative front difference "
          f"at {len(T)} times over 0.8 <= T <= 2.5")
    print(f"{'scheme':8} {'n':>3} {'steps':>6} {'steps':>6} {'wall s':>8} {'wall s':>8} {'diff':>8}")
    for n in resolutions:
        for scheme in schemes:
            r = run(args.wisp, n, scheme, args.threads, outdir, args.set + args.compare, "_compared")
            ours, other = front_at(base[scheme, n], T), front_at(r, T)
            diff = np.sqrt(np.mean(((other - ours) / ours) ** 2))
            a, b = base[scheme, n].summary, r.summary
            print(f"{scheme:8} {n:3d} {int(a['steps']):6d} {int(b['steps']):6d} {a['wall_s']:8.2f} {b['wall_s']:8.2f} "
                  f"{100 * diff:7.2f}%", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_common_arguments(ap)
    ap.add_argument("--n", default="24,40,60", help="particles across the column, comma-separated")
    ap.add_argument("--schemes", default="wcsph,isph-dv,isph-di")
    add_set_argument(ap)
    ap.add_argument("--compare", action="append", default=[], metavar="KEY=VALUE", type=key_value,
                    help="run each (scheme, n) again with this key too and print how far its front moves; repeat for more")
    args = ap.parse_args()
    schemes = chosen_schemes(ap, args.schemes, SCHEMES)
    T_ref, Z_ref = martin_moyce()
    outdir = output_dir(args, "wisp_study_")
    print(f"# dry dam break to T = 2.5, front against Martin & Moyce Table 2 at {len(T_ref)} times, "
          f"{args.threads} threads; wall s of the whole run")
    print(f"{'scheme':8} {'n':>3} {'dr0':>9} {'fluid':>6} {'steps':>6} {'wall s':>8} {'mean dt':>9} "
          f"{'max err':>8} {'rms err':>8} {'x WCSPH':>8}")
    resolutions = [int(v) for v in args.n.split(",")]
    fronts, base = {}, {}
    for n in resolutions:
        wcsph_wall = None
        for scheme in schemes:
            r = run(args.wisp, n, scheme, args.threads, outdir, args.set)
            fronts[scheme, n] = front_at(r, T_ref)
            base[scheme, n] = r
            s = r.summary
            worst, rms = front_errors(r, T_ref, Z_ref)
            if scheme == "wcsph":
                wcsph_wall = s["wall_s"]
            speed = f"{wcsph_wall / s['wall_s']:8.2f}" if wcsph_wall else f"{'':8}"
            print(f"{scheme:8} {n:3d} {A / n:9.5f} {int(s['particles']):6d} {int(s['steps']):6d} {s['wall_s']:8.2f} "
                  f"{s['mean_dt']:9.3g} {100 * worst:7.1f}% {100 * rms:7.1f}% {speed}", flush=True)
    if len(resolutions) > 1:
        self_convergence(fronts, resolutions, schemes)
    if args.compare:
        compare(args, base, resolutions, schemes, outdir)


if __name__ == "__main__":
    main()
