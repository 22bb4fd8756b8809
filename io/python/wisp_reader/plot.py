"""wisp-plot: a wisp result as PNGs. Particles coloured by pressure at chosen times (the
colour scale spans the fluid's 1st to 99th percentile, so that one spike does not wash
the field out), each pressure probe against time, and the wave's advance against what
fits the case: on a dry bed the front probe against Ritter's shallow-water tip and, for a
column twice as high as wide, the experiments of Martin & Moyce (1952, Table 2) and
Koshizuka & Oka (1996), in Z = x_front / a against T = t sqrt(2 g / a); on a wet bed the
bore, read from the frames, against Stoker's solution.

    wisp-plot RESULT.h5 [--times 0.2 0.3 0.5] [--outdir DIR] [--column-width A]
    wisp-plot RESULT.h5 --frame N OUT.png [--field p]      one frame (N from 0; -1 the last)
    wisp-plot --movie RESULT.h5 OUT.gif|OUT.mp4 [--field p] [--fps 10]   every frame
    (or: python3 -m wisp_reader.plot ...)

Prints the path of every picture it writes (a movie also a progress line on stderr).
The field is p, rho, ux, uz or speed. A .gif needs Pillow (python3-pil), an .mp4 ffmpeg. Needs python3-h5py, -numpy and -matplotlib.
"""
import argparse
import os
import subprocess
import sys

import numpy as np

from . import FLUID, ReadError, Result
from .movie import FIELDS, write_frame, write_movie
from .shallow_water import G, DamBreak, bore_position, ritter_front, stoker

HERE = os.path.dirname(os.path.abspath(__file__))
# Installed, the reference data sit in the package; in the source tree, in cases/reference.
REFERENCE_DIRS = [os.path.join(HERE, "reference"), os.path.join(HERE, "..", "..", "..", "cases", "reference")]


def read_reference(name):
    """A reference CSV: '#' comment lines, one header line, then numbers."""
    for d in REFERENCE_DIRS:
        path = os.path.join(d, name)
        if os.path.isfile(path):
            with open(path) as f:
                rows = [line for line in f if line.strip() and not line.startswith("#")][1:]
            return np.array([[float(v) for v in row.split(",")] for row in rows])
    raise ReadError(f"reference data {name} not found in {' or '.join(REFERENCE_DIRS)}")


def save(fig, outdir, name):
    import matplotlib.pyplot as plt
    path = os.path.join(outdir, name)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path


def plot_particles(r, t, outdir, stem):
    index = int(np.argmin(np.abs(r.times - t)))
    path = os.path.join(outdir, f"{stem}_p_t{r.times[index]:.3f}.png")
    write_frame(r, index, path, "p", f"{stem}: {r.scheme}")
    import matplotlib.pyplot as plt
    plt.close("all")
    return path


def plot_pressure_probe(r, name, outdir, stem):
    import matplotlib.pyplot as plt
    t, p = r.probe(name)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t, p, lw=0.7)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("p (Pa)")
    ax.set_title(f"{stem}: pressure probe {name} ({r.scheme})")
    return save(fig, outdir, f"{stem}_probe_{name}.png")


def plot_dry_front(r, name, dam, a, outdir, stem):
    """Dry bed: the front probe, Ritter's tip, and the n^2 = 2 experiments when they apply."""
    import matplotlib.pyplot as plt
    t, x = r.probe(name)
    T = t * np.sqrt(2 * G / a)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(T, x / a, lw=1.2, label=f"wisp {r.scheme}")
    T_line = np.linspace(0, max(3.5, T.max() if len(T) else 0), 50)
    ax.plot(T_line, [ritter_front(Ti / np.sqrt(2 * G / a), dam.a, dam.h0) / a for Ti in T_line], "k--", lw=0.8,
            label="Ritter (1892), shallow water")
    if abs(dam.h0 / dam.a - 2.0) < 0.05:
        mm = read_reference("martin_moyce_1952_n2_2_a2.25in_table2_front.csv")
        ko = read_reference("koshizuka_oka_1996_front_exp_pysph.csv")
        ax.plot(mm[:, 0], mm[:, 1], "o", label="Martin & Moyce (1952), Table 2")
        ax.plot(ko[:, 0], ko[:, 1], "s", mfc="none", label="Koshizuka & Oka (1996)")
    ax.set_xlim(0, T_line[-1])
    ax.set_ylim(0, max(1.05 * dam.tank_length / a, 1.0))
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = x_front / a")
    ax.legend()
    ax.set_title(f"{stem}: surge front, a = {a} m, column {dam.h0 / dam.a:.2g} a high")
    return save(fig, outdir, f"{stem}_front_{name}.png")


def plot_wet_bore(r, dam, outdir, stem):
    """Wet bed: the bore, where the surface first stands above halfway between h1 and Stoker's
    h_m, against x = a + S t until it reaches the far wall."""
    import matplotlib.pyplot as plt
    h_m, _, _, S = stoker(dam.h0, dam.h1)
    threshold = 0.5 * (h_m + dam.h1)
    ts, xs = [], []
    for k in range(len(r.times)):
        f = r.frame(k)
        fluid = f["kind"] == FLUID
        ts.append(f["t"])
        xs.append(bore_position(f["x"][fluid], f["z"][fluid], dam, threshold))
    t_wall = (dam.tank_length - dam.a) / S
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(ts, xs, "o-", ms=3, lw=1, label=f"wisp {r.scheme} (surface above {threshold:.3g} m)")
    t_line = np.linspace(0, t_wall, 20)
    ax.plot(t_line, dam.a + S * t_line, "k--", lw=0.8, label=f"Stoker (1957): bore at {S:.3f} m/s, h_m = {h_m:.3g} m")
    ax.set_xlim(0, max(ts[-1] if ts else 0, 1e-9))
    ax.set_ylim(0, 1.05 * dam.tank_length)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("bore position x (m)")
    ax.legend(fontsize=8)
    ax.set_title(f"{stem}: wet-bed bore, h0 = {dam.h0} m, h1 = {dam.h1} m")
    return save(fig, outdir, f"{stem}_bore.png")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="wisp-plot", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("out", nargs="?", help="the picture of --frame, or the movie of --movie")
    ap.add_argument("--frame", type=int, default=None, help="draw frame N alone (0 the first, -1 the last) into OUT")
    ap.add_argument("--movie", action="store_true", help="draw every frame into OUT (.gif or .mp4)")
    ap.add_argument("--field", default="p", choices=sorted(FIELDS), help="colours the fluid (default p)")
    ap.add_argument("--fps", type=float, default=10.0, help="frames a second of the movie (default 10)")
    ap.add_argument("--times", type=float, nargs="*", default=[0.2, 0.3, 0.5], help="frame times to draw, s")
    ap.add_argument("--outdir", default=".", help="folder for the PNGs (must exist)")
    ap.add_argument("--column-width", type=float, default=None, help="a, m, for the front plot (default: the case's)")
    args = ap.parse_intermixed_args(argv)   # OUT may follow --frame N
    import matplotlib
    matplotlib.use("Agg")
    try:
        if not os.path.isdir(args.outdir):
            raise ReadError(f"{args.outdir}: no such folder (create it first)")
        if (args.frame is not None or args.movie) != (args.out is not None):
            raise ReadError("OUT goes with --frame N or --movie, and they need it")
        if args.frame is not None and args.movie:
            raise ReadError("--frame and --movie: one at a time")
        r = Result(args.result)
        stem = os.path.splitext(os.path.basename(args.result))[0]
        if args.out is not None:
            title = f"{stem}: {r.scheme}"
            if args.movie:
                print(write_movie(r, args.out, args.field, title, args.fps))
            else:
                print(write_frame(r, args.frame, args.out, args.field, title))
            return 0
        written = [plot_particles(r, t, args.outdir, stem) for t in args.times] if len(r.times) else []
        dam = DamBreak.of(r.case_toml)
        for name, kind in r.probe_kinds.items():
            if kind == "pressure":
                written.append(plot_pressure_probe(r, name, args.outdir, stem))
            elif kind == "front" and dam is not None and dam.dry:
                written.append(plot_dry_front(r, name, dam, args.column_width or dam.a, args.outdir, stem))
        if dam is not None and not dam.dry and len(r.times):
            written.append(plot_wet_bore(r, dam, args.outdir, stem))
    except (ReadError, OSError, ValueError, subprocess.CalledProcessError) as e:   # ffmpeg that fails
        print(f"wisp-plot: {e}", file=sys.stderr)
        return 2
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
