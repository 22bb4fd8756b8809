#!/usr/bin/python3
"""Draw a wisp result as PNGs: particles coloured by pressure at chosen times, each
pressure probe against time, and each front probe against Martin & Moyce (1952)
Table 2 and Koshizuka & Oka (1996), in Z = x_front / a against T = t sqrt(2 g / a).

    /usr/bin/python3 perf/plot_result.py RESULT.h5 [--times 0.2 0.3 0.5] [--outdir DIR] [--column-width A]

a defaults to the width of the fluid column against the left wall (the first fluid
rectangle at x0 = 0 of the case). Needs python3-h5py, python3-numpy, python3-matplotlib.
"""
import argparse
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "io", "python"))
from wisp_reader import FLUID, Result  # noqa: E402

REFERENCE = os.path.join(here, "..", "cases", "reference")


def read_reference(name):
    """A reference CSV: '#' comment lines, one header line, then numbers."""
    with open(os.path.join(REFERENCE, name)) as f:
        rows = [line for line in f if line.strip() and not line.startswith("#")][1:]
    return np.array([[float(v) for v in row.split(",")] for row in rows])


def save(fig, outdir, name):
    path = os.path.join(outdir, name)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path


def plot_particles(r, t, outdir, stem):
    f = r.frame_at(t)
    fig, ax = plt.subplots(figsize=(9, 4))
    fluid = f["kind"] == FLUID
    ax.scatter(f["x"][~fluid], f["z"][~fluid], s=1, c="0.6", marker="s", linewidths=0)
    sc = ax.scatter(f["x"][fluid], f["z"][fluid], s=2, c=f["p"][fluid], cmap="viridis", linewidths=0)
    fig.colorbar(sc, ax=ax, label="p (Pa)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title(f"{stem}: {r.scheme}, t = {f['t']:.3f} s")
    return save(fig, outdir, f"{stem}_p_t{f['t']:.3f}.png")


def plot_pressure_probe(r, name, outdir, stem):
    t, p = r.probe(name)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t, p, lw=0.7)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("p (Pa)")
    ax.set_title(f"{stem}: pressure probe {name} ({r.scheme})")
    return save(fig, outdir, f"{stem}_probe_{name}.png")


def plot_front(r, name, a, outdir, stem):
    t, x = r.probe(name)
    T = t * np.sqrt(2 * 9.81 / a)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(T, x / a, lw=1.2, label=f"wisp {r.scheme}")
    mm = read_reference("martin_moyce_1952_n2_2_a2.25in_table2_front.csv")
    ko = read_reference("koshizuka_oka_1996_front_exp_pysph.csv")
    ax.plot(mm[:, 0], mm[:, 1], "o", label="Martin & Moyce (1952), Table 2")
    ax.plot(ko[:, 0], ko[:, 1], "s", mfc="none", label="Koshizuka & Oka (1996)")
    ax.set_xlim(0, max(3.5, T.max() if len(T) else 0))
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = x_front / a")
    ax.legend()
    ax.set_title(f"{stem}: surge front, a = {a} m")
    return save(fig, outdir, f"{stem}_front_{name}.png")


def column_width(case_toml):
    case = tomllib.loads(case_toml)
    at_wall = [r for r in case["domain"]["fluid"] if abs(r[0]) < 1e-12]
    return max(at_wall, key=lambda r: r[3])[2] if at_wall else case["domain"]["fluid"][0][2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--times", type=float, nargs="*", default=[0.2, 0.3, 0.5], help="frame times to draw, s")
    ap.add_argument("--outdir", default=".")
    ap.add_argument("--column-width", type=float, default=None, help="a, m, for the front plot")
    args = ap.parse_args()
    r = Result(args.result)
    os.makedirs(args.outdir, exist_ok=True)
    stem = os.path.splitext(os.path.basename(args.result))[0]
    written = [plot_particles(r, t, args.outdir, stem) for t in args.times]
    a = args.column_width or column_width(r.case_toml)
    for name, kind in r.probe_kinds.items():
        if kind == "pressure":
            written.append(plot_pressure_probe(r, name, args.outdir, stem))
        elif kind == "front":
            written.append(plot_front(r, name, a, args.outdir, stem))
    for w in written:
        print(w)


if __name__ == "__main__":
    main()
