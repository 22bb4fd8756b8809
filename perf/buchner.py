#!/usr/bin/python3
"""Buchner's (2002) end-wall probe P1 against wisp runs of cases/dambreak_buchner.toml.

    perf/buchner.py RESULT.h5 [RESULT.h5 ...] [--png FILE]

For each run and for the data (cases/reference/buchner_2002_pressure_P1_pysph.csv), in
units of rho0 g H and T = t sqrt(g / H), H = 0.6 m:
  impact   the first T at which the probe passes 0.2 rho g H;
  5 ms     the same for the signal's 5 ms running mean (a ringing signal's first swing
           past 0.2 is not yet the impact; the data, digitised markers, keep their own);
  peak     the largest value before T = 4.5 (the impact), as sampled, and of its 1 ms
           running mean (a probe's sampling time; a one-step spike does not survive it);
  impulse  the integral of p over the impact, T from impact to impact + 1;
  plateau  the mean over 3.5 <= T <= 5.0, before the plunging back-wave;
  wave     the largest value after T = 5 (the back-wave).
The data are digitised markers, scattered rather than time-ordered: they are sorted by T
and their peak and plateau read as for a run. Needs Debian's python3-h5py, numpy and,
for --png, matplotlib.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "io", "python"))
from wisp_reader import Result  # noqa: E402

sys.path.insert(0, HERE)
from measures import running_mean  # noqa: E402

H, G, RHO0 = 0.6, 9.81, 1000.0
DATA = os.path.join(ROOT, "cases", "reference", "buchner_2002_pressure_P1_pysph.csv")


def first_above(T, p, level=0.2):
    hit = np.nonzero(p > level)[0]
    return T[hit[0]] if len(hit) else np.nan


def measures(T, p, dt_1ms=None):
    """The table's columns for a signal p (over rho g H) against T, both ascending in T."""
    impact = first_above(T, p)
    impact_5ms = first_above(T, running_mean(T, p, 5 * dt_1ms)) if dt_1ms else impact
    before = T < 4.5
    peak = p[before].max() if before.any() else np.nan
    smooth = running_mean(T, p, dt_1ms) if dt_1ms else p
    peak_1ms = smooth[before].max() if before.any() else np.nan
    window = (T >= impact) & (T <= impact + 1.0)
    impulse = np.trapz(p[window], T[window]) if window.sum() > 1 else np.nan
    plateau = p[(T >= 3.5) & (T <= 5.0)].mean()
    wave = p[T > 5.0].max() if (T > 5.0).any() else np.nan
    return impact, peak, peak_1ms, impulse, plateau, wave, impact_5ms


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="+")
    ap.add_argument("--png", help="plot the probes against the data into this file")
    args = ap.parse_args()

    data = np.loadtxt(DATA, delimiter=",", comments="#", skiprows=4)
    order = np.argsort(data[:, 0])
    dT, dp = data[order, 0], data[order, 1]
    t_scale = np.sqrt(G / H)            # T per second
    one_ms = 1e-3 * t_scale             # 1 ms in units of T
    rows = [("Buchner (2002) data", measures(dT, dp))]
    signals = []
    for path in args.results:
        r = Result(path)
        t, v = r.probes["P1"]
        T, p = t * t_scale, v / (RHO0 * G * H)
        rows.append((os.path.basename(path), measures(T, p, one_ms)))
        signals.append((os.path.basename(path), T, p))

    print("%-34s %7s %7s %9s %8s %8s %7s %7s" % ("run", "impact", "peak", "peak 1ms", "impulse", "plateau", "wave", "5 ms"))
    for name, (impact, peak, peak_1ms, impulse, plateau, wave, impact_5ms) in rows:
        print("%-34s %7.3f %7.3f %9.3f %8.3f %8.3f %7.3f %7.3f" %
              (name, impact, peak, peak_1ms, impulse, plateau, wave, impact_5ms))
    ref = rows[0][1]
    for name, m in rows[1:]:
        print("%-34s impact %+.3f in T (%+.3f by the 5 ms mean), peak (1 ms) %+.0f %%, plateau %+.0f %%" %
              (name, m[0] - ref[0], m[6] - ref[0], 100 * (m[2] / ref[1] - 1), 100 * (m[4] / ref[4] - 1)))

    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 4.5))
        ax.plot(dT, dp, "ko", ms=3, label="Buchner (2002)")
        for name, T, p in signals:
            ax.plot(T, running_mean(T, p, one_ms), lw=0.8, label=name + " (1 ms mean)")
        ax.set_xlabel("t sqrt(g/H)")
        ax.set_ylabel("p / (rho g H)")
        ax.set_xlim(0, 7.5)
        ax.set_ylim(-0.3, 2.0)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.png, dpi=100)


if __name__ == "__main__":
    main()
