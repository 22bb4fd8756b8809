#!/usr/bin/python3
"""Stability stress map: the paper's case A (cases/dambreak_wet.toml) at dr0 = 0.01 m to
t = 1 s, over a grid of

  scheme       wcsph, isph
  viscosity    laminar, artificial alpha = 0.01, artificial alpha = 0.1 (the walls' alpha the same)
  h / dr0      1.0, 1.2, 1.5, 2.0, 2.4
  Courant      0.05, 0.1, 0.2, 0.4
  tensile      off, on (Monaghan 2000)
  stabiliser   WCSPH: the paper's density summation, or continuity with Fourtakas' density
               diffusion; ISPH: no shifting, or Lind's shifting

(480 runs; --quick: 8 runs, 0.3 s each, at h = 1.2 and 2.4 dr0, Courant 0.1 and 0.4,
artificial viscosity 0.1, tensile off, the paper's stabiliser). Each run is classified, in
this order, by stated criteria over its frames (every 0.1 s):

  diverged     the run stopped: a non-finite value or a particle through a wall (and when)
  clumped      the smallest distance between two fluid particles fell below 0.3 dr0
  compressed   the largest |rho / rho0 - 1| of a fluid particle off the free surface passed 10 %
  stable       none of these

    perf/stability.py --out DIR [--quick] [--wisp build/wisp] [--threads 2]

Writes DIR/runs/*.h5, DIR/results.csv, DIR/stability_wcsph.png and stability_isph.png (one
map per scheme) and DIR/report.md. Resumes: complete result files are read, not rerun.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study import (Runner, arguments, pyplot, run_columns, save_figure, table,  # noqa: E402
                   write_csv)
from wisp_reader import FLUID  # noqa: E402

DR0, RHO0 = 0.01, 1000.0
CLASSES = ["stable", "compressed", "clumped", "diverged"]
VISCOSITY = {"laminar": ["viscosity.model=laminar"],
             "art0.01": ["viscosity.model=artificial", "viscosity.alpha=0.01", "viscosity.alpha_wall=0.01"],
             "art0.1": ["viscosity.model=artificial", "viscosity.alpha=0.1", "viscosity.alpha_wall=0.1"]}
STABILISER = {"wcsph": {"summation": ["method.density=summation"],
                        "fourtakas": ["method.density=continuity", "wcsph.density_diffusion=fourtakas"]},
              "isph": {"no-shift": ["isph.shifting=none"], "lind": ["isph.shifting=lind"]}}


def grid(quick):
    if quick:
        return [(s, "art0.1", h, c, False, list(STABILISER[s])[0])
                for s in ("wcsph", "isph") for h in (1.2, 2.4) for c in (0.1, 0.4)]
    return [(s, v, h, c, t, st) for s in ("wcsph", "isph") for v in VISCOSITY for h in (1.0, 1.2, 1.5, 2.0, 2.4)
            for c in (0.05, 0.1, 0.2, 0.4) for t in (False, True) for st in STABILISER[s]]


def smallest_pair_distance(x, z):
    """The smallest distance between two of the points (a k-d tree, scipy)."""
    if len(x) < 2:
        return np.inf
    from scipy.spatial import cKDTree
    d, _ = cKDTree(np.column_stack([x, z])).query(np.column_stack([x, z]), k=2)
    return float(d[:, 1].min())


def classify(result):
    """(class, when, smallest pair distance / dr0, largest density deviation)."""
    closest, deviation = np.inf, 0.0
    first_bad = {}
    for k in range(len(result.times)):
        f = result.frame(k)
        fluid = f["kind"] == FLUID
        inner = fluid & (f["surface"] == 0)
        d = smallest_pair_distance(f["x"][fluid], f["z"][fluid]) / DR0
        dev = float(np.abs(f["rho"][inner] / RHO0 - 1).max()) if inner.any() else 0.0
        closest, deviation = min(closest, d), max(deviation, dev)
        if d < 0.3:
            first_bad.setdefault("clumped", f["t"])
        if dev > 0.10:
            first_bad.setdefault("compressed", f["t"])
    if result.summary["status"] != "completed":
        return "diverged", result.summary["t"], closest, deviation
    for c in ("clumped", "compressed"):
        if c in first_bad:
            return c, first_bad[c], closest, deviation
    return "stable", None, closest, deviation


def draw_map(rows, scheme, out):
    plt = pyplot()
    from matplotlib.colors import ListedColormap
    mine = [r for r in rows if r["scheme"] == scheme]
    ys = sorted({(r["viscosity"], r["tensile"], r["stabiliser"]) for r in mine})
    xs = sorted({(r["h_factor"], r["courant"]) for r in mine})
    cell = np.full((len(ys), len(xs)), np.nan)
    for r in mine:
        cell[ys.index((r["viscosity"], r["tensile"], r["stabiliser"])), xs.index((r["h_factor"], r["courant"]))] = \
            CLASSES.index(r["class"])
    colours = ListedColormap(["#4caf50", "#ffc107", "#ff7043", "#b71c1c"])
    fig, ax = plt.subplots(figsize=(1.2 + 0.45 * len(xs), 1.2 + 0.35 * len(ys)))
    ax.imshow(cell, cmap=colours, vmin=-0.5, vmax=3.5, aspect="auto")
    ax.set_xticks(range(len(xs)), [f"h {h:g}\nC {c:g}" for h, c in xs], fontsize=6)
    ax.set_yticks(range(len(ys)), [f"{v}, tensile {'on' if t else 'off'}, {s}" for v, t, s in ys], fontsize=6)
    handles = [plt.Rectangle((0, 0), 1, 1, color=colours(k)) for k in range(4)]
    ax.legend(handles, CLASSES, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=7)
    ax.set_title(f"{scheme}: case A, dr0 = {DR0} m, t = 1 s", fontsize=9)
    return save_figure(fig, out, f"stability_{scheme}")


def where_it_stops(rows, scheme):
    """For each h / dr0 and viscosity: how the scheme's runs were classified, and the largest
    Courant number at which some setting did not diverge."""
    lines = []
    for h in sorted({r["h_factor"] for r in rows if r["scheme"] == scheme}):
        for v in VISCOSITY:
            mine = [r for r in rows if r["scheme"] == scheme and r["h_factor"] == h and r["viscosity"] == v]
            if not mine:
                continue
            running = [r["courant"] for r in mine if r["class"] != "diverged"]
            lines.append([h, v] + [sum(r["class"] == c for r in mine) for c in CLASSES] +
                         [max(running) if running else None])
    return table(["h / dr0", "viscosity"] + CLASSES + ["largest Courant not diverged"], lines)


def report(rows, out, quick, plots):
    lines = ["# Stability stress map" + (" (--quick: a corner of the grid, 0.3 s)" if quick else ""), "",
             "Case A at dr0 = 0.01 m. Every number comes from the runs in `runs/`, made or read by this "
             "invocation of `perf/stability.py`; `results.csv` has one row per run. Criteria, in order: "
             "diverged (the run stopped: non-finite value or a particle through a wall), clumped (two fluid "
             "particles closer than 0.3 dr0 in a frame), compressed (a fluid particle off the surface more "
             "than 10 % from rho0), else stable.", ""]
    for scheme in ("wcsph", "isph"):
        mine = [r for r in rows if r["scheme"] == scheme]
        if not mine:
            continue
        counts = ", ".join(f"{c} {sum(r['class'] == c for r in mine)}" for c in CLASSES)
        lines += [f"## {scheme}", "", f"![{scheme}](stability_{scheme}.png)", "", f"{len(mine)} runs: {counts}.", "",
                  where_it_stops(rows, scheme), ""]
    lines += ["## Against the paper's conclusions", "",
              "d) *ISPH is generally more stable than WCSPH; artificial viscosity stabilises WCSPH at a cost in "
              "accuracy.* Stable runs: " + ", ".join(
                  f"{s} {sum(r['class'] == 'stable' for r in rows if r['scheme'] == s)} of "
                  f"{sum(1 for r in rows if r['scheme'] == s)}" for s in ("wcsph", "isph")) +
              "; the tables above give the counts per h and viscosity: how much artificial viscosity buys each scheme.", "",
              "e) *Both are unstable with a small h (too few neighbours) and clump with a large one; h = 1.2 dr0 "
              "is proposed.* The tables above give, per h, how many runs diverged, clumped or compressed, and the "
              "largest Courant number at which some setting still ran.", "",
              "## Every run", "",
              table(["scheme", "viscosity", "h/dr0", "Courant", "tensile", "stabiliser", "class", "when (s)",
                     "closest / dr0", "max |rho/rho0 - 1|", "wall s"],
                    [[r["scheme"], r["viscosity"], r["h_factor"], r["courant"], "on" if r["tensile"] else "off",
                      r["stabiliser"], r["class"], r["when"], r["closest_dr0"], r["max_density_deviation"], r["wall_s"]]
                     for r in rows]), "", "Plots: " + ", ".join(os.path.basename(p) for p in plots) + "."]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    args = arguments(__doc__).parse_args()
    runs = grid(args.quick)
    runner = Runner(args, "stability", len(runs))
    rows = []
    for scheme, visc, h, courant, tensile, stabiliser in runs:
        name = f"{scheme}_{visc}_h{h:g}_C{courant:g}_tensile-{'on' if tensile else 'off'}_{stabiliser}"
        sets = [f"method.scheme={scheme}", f"domain.dr0={DR0}", f"method.h_factor={h}", f"time.courant={courant}",
                f"corrections.tensile={'true' if tensile else 'false'}", f"time.t_end={0.3 if args.quick else 1.0}",
                "output.every=0.1"] + VISCOSITY[visc] + STABILISER[scheme][stabiliser]
        result = runner.run(name, "dambreak_wet.toml", sets)
        cls, when, closest, deviation = classify(result)
        row = {"name": name, "scheme": scheme, "viscosity": visc, "h_factor": h, "courant": courant,
               "tensile": tensile, "stabiliser": stabiliser, "class": cls, "when": when, "closest_dr0": closest,
               "max_density_deviation": deviation}
        row.update(run_columns(result))
        row["threads"] = args.threads
        rows.append(row)
    write_csv(os.path.join(args.out, "results.csv"), rows)
    plots = [draw_map(rows, s, args.out) for s in ("wcsph", "isph")]
    report(rows, args.out, args.quick, plots)
    print(f"stability: {len(rows)} runs; " + ", ".join(f"{c} {sum(r['class'] == c for r in rows)}" for c in CLASSES) +
          f"; {os.path.join(args.out, 'report.md')}")


if __name__ == "__main__":
    main()
