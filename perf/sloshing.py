#!/usr/bin/python3
"""Sloshing's first mode against linear theory: cases/sloshing.toml (water 0.2 m deep in a
0.4 m tank, released from a free surface tilted by +-0.01 m) by WCSPH and ISPH at several
resolutions, each run's period against T = 2 pi / omega, omega^2 = g k tanh(k H), k = pi / L.

    /usr/bin/python3 perf/sloshing.py [--wisp build/wisp] [--n 40,80,160] [--schemes wcsph,isph]
                                      [--t-end 3] [--threads 2] [--keep DIR] [--set KEY=VALUE ...]

--n lists the resolutions as particles across the tank (dr0 = L / n). The period is read from
the fluid's centre of mass x_c (every frame, 0.01 s apart): the tilt is mostly the first mode,
and x_c weighs the odd modes n as 1 / n^2, so the third mode (1/9 of the tilt's first) is 1/81
of it there. Its zero crossings about L / 2 (the level surface's, by symmetry) are found by
linear interpolation; the period is twice the mean time between successive ones. Prints one
row per run: scheme, n, dr0, fluid particles, steps, wall s, the period, its error from
linear theory and the observed order between successive resolutions, and the first mode's
amplitude at the last crossing against its start (the damping). Needs Debian's python3-h5py
and python3-numpy.
"""
import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "io", "python"))
from wisp_reader import FLUID, Result  # noqa: E402
from wisp_runs import add_common_arguments, add_set_argument, chosen_schemes, output_dir, run_case  # noqa: E402

L, H, G = 0.4, 0.2, 9.81
SCHEMES = {"wcsph": ["method.scheme=wcsph"], "isph": ["method.scheme=isph"]}


def linear_period():
    k = math.pi / L
    return 2 * math.pi / math.sqrt(G * k * math.tanh(k * H))


def centre_of_mass(result):
    """x_c of the fluid at every frame: (t, x_c)."""
    t, xc = [], []
    for i in range(len(result.frame_names)):
        f = result.frame(i)
        fluid = f["kind"] == FLUID
        t.append(f["t"]), xc.append(f["x"][fluid].mean())
    return np.array(t), np.array(xc)


def period(t, xc):
    """Twice the mean time between successive zero crossings of x_c - L / 2, and the
    amplitude |x_c - L / 2| at the first frame and its largest over the last half period."""
    d = xc - L / 2
    crossings = [t[i] - d[i] * (t[i + 1] - t[i]) / (d[i + 1] - d[i]) for i in range(len(d) - 1) if d[i] * d[i + 1] < 0]
    if len(crossings) < 2:
        raise SystemExit(f"sloshing: {len(crossings)} crossings of x_c = L / 2 by t = {t[-1]}: run longer (--t-end)")
    half = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    last = np.abs(d[t >= crossings[-1] - half]).max()
    return 2 * half, abs(d[0]), last


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_common_arguments(ap)
    ap.add_argument("--n", default="40,80,160", help="particles across the tank, comma-separated")
    ap.add_argument("--schemes", default="wcsph,isph")
    ap.add_argument("--t-end", type=float, default=3.0, help="s of flow (3: four periods)")
    ap.add_argument("--every", type=float, default=0.01, help="s between frames, where x_c is read")
    add_set_argument(ap)
    args = ap.parse_args()
    schemes = chosen_schemes(ap, args.schemes, SCHEMES)
    outdir = output_dir(args, "wisp_sloshing_")
    T0 = linear_period()
    print(f"# sloshing to t = {args.t_end} s; linear theory's first-mode period {T0:.5f} s; {args.threads} threads")
    print(f"{'scheme':6} {'n':>4} {'dr0':>9} {'parts':>6} {'steps':>6} {'wall s':>8} {'period':>8} {'error':>8} {'order':>6} "
          f"{'damping':>8}")
    for scheme in schemes:
        last = None
        for n in [int(v) for v in args.n.split(",")]:
            out = os.path.join(outdir, f"sloshing_{scheme}_{n}.h5")
            sets = [f"domain.dr0={L / n!r}", f"time.t_end={args.t_end!r}", f"output.every={args.every!r}"] + SCHEMES[scheme] + args.set
            cmd, done = run_case(args.wisp, "sloshing.toml", out, sets, args.threads)
            if done.returncode != 0:
                raise SystemExit(f"sloshing: {' '.join(cmd)} failed:\n{done.stderr}")
            r = Result(out)
            T, first, end = period(*centre_of_mass(r))
            err = (T - T0) / T0
            order = f"{math.log(abs(last[1] / err)) / math.log(n / last[0]):6.2f}" if last and err != 0 else f"{'':6}"
            s = r.summary
            print(f"{scheme:6} {n:4d} {L / n:9.6f} {int(s['particles']):6d} {int(s['steps']):6d} "
                  f"{s['wall_s']:8.2f} {T:8.5f} {100 * err:7.2f}% {order} {end / first:8.3f}", flush=True)
            last = (n, err)


if __name__ == "__main__":
    main()
