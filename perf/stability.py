#!/usr/bin/python3
"""Stability stress map: the paper's case A (cases/dambreak_wet.toml) at dr0 = 0.01 m (or
--dr0) to t = 1 s, over a grid of

  scheme       wcsph, isph
  viscosity    laminar, artificial alpha = 0.01, artificial alpha = 0.1 (the walls' alpha the same)
  h / dr0      1.0, 1.2, 1.5, 2.0, 2.4
  Courant      0.05, 0.1, 0.2, 0.4
  tensile      off, on (Monaghan 2000)
  stabiliser   WCSPH: the paper's density summation, or continuity with Fourtakas' density
               diffusion; ISPH: no shifting, or Lind's shifting

(480 runs; --quick: 8 runs, 0.3 s each, at h = 1.2 and 2.4 dr0, Courant 0.1 and 0.4,
artificial viscosity 0.1, tensile off, the paper's stabiliser).

The paper's grid runs cases/dambreak_wet.toml with one C_t on all three bounds of Eq. 23
(time.courant, courant_force and courant_viscous the same), as the paper does.

--grid defaults maps today's defaults instead: case A by cases/dambreak.toml (the same
tank, column, bed and probes, no method key), every key at the engine's default but

  scheme       wcsph, isph
  kernel       cubic, wendland
  h / dr0      1.2, 1.5, 2.0
  Courant      0.1, 0.2, 0.4 (time.courant; the force bound keeps its default: for ISPH
               its own coefficient, for WCSPH time.courant's)
  ISPH option  the defaults; isph.pressure_gradient = "difference"; isph.negative_pressure
               = "walls" (the walls' tension clamped only); both

(90 runs; --schemes isph --options defaults: ISPH's 18 at its defaults). Each run is
classified, in this order, by stated criteria over its frames (every 0.1 s), twice:
strictly (one pair, one particle) and tolerantly (at most 0.1 % of the fluid particles at
any frame, --tolerated 0.001; at dr0 = 0.01 case A has 820 fluid particles, so 0.1 %
tolerates none: one pair is 0.24 %; at --dr0 0.005, 3,280, so three):

  diverged     the run stopped: a non-finite value or a particle through a wall (and when)
  clumped      strict: the smallest distance between two fluid particles fell below 0.3 dr0;
               tolerant: more than 0.1 % of the fluid particles have a neighbour that close
  compressed   strict: the largest |rho / rho0 - 1| of a fluid particle off the free surface
               passed 10 %; tolerant: more than 0.1 % of those particles passed it
  stable       none of these

    perf/stability.py --out DIR [--grid paper|defaults] [--quick] [--dr0 0.01] [--schemes wcsph,isph]
                      [--options defaults,...] [--set KEY=VALUE ...] [--wisp build/wisp] [--threads 2]

--set adds a case key to every run of the grid (for example --set time.courant_force=0.05
to map another force bound); its keys are part of each run's name, so a grid with other
--set keys does not reuse these runs. A run the grid sets itself (scheme, kernel, h,
Courant, the option's keys) is set after --set and wins.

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
from wisp_runs import key_value  # noqa: E402

DR0, RHO0 = 0.01, 1000.0   # DR0: the grid's resolution (--dr0)
CLASSES = ["stable", "compressed", "clumped", "diverged"]
VISCOSITY = {"laminar": ["viscosity.model=laminar"],
             "art0.01": ["viscosity.model=artificial", "viscosity.alpha=0.01", "viscosity.alpha_wall=0.01"],
             "art0.1": ["viscosity.model=artificial", "viscosity.alpha=0.1", "viscosity.alpha_wall=0.1"]}
STABILISER = {"wcsph": {"summation": ["method.density=summation"],
                        "fourtakas": ["method.density=continuity", "wcsph.density_diffusion=fourtakas"]},
              "isph": {"no-shift": ["isph.shifting=none"], "lind": ["isph.shifting=lind"]}}


# --grid defaults: cases/dambreak.toml (case A by the engine's defaults), and ISPH's options
# of issue 35 beside them (WCSPH: its defaults alone).
ISPH_OPTION = {"defaults": [], "difference": ["isph.pressure_gradient=difference"],
               "walls-clamp": ["isph.negative_pressure=walls"],
               "difference+walls-clamp": ["isph.pressure_gradient=difference", "isph.negative_pressure=walls"]}
TOLERATED = 0.001   # the tolerant criterion's share of the fluid particles (--tolerated)


def defaults_grid():
    """(scheme, kernel, h, Courant, option) of --grid defaults."""
    return [(s, k, h, c, o) for s in ("wcsph", "isph") for k in ("cubic", "wendland") for h in (1.2, 1.5, 2.0)
            for c in (0.1, 0.2, 0.4) for o in (ISPH_OPTION if s == "isph" else ["defaults"])]


def grid(quick):
    if quick:
        return [(s, "art0.1", h, c, False, list(STABILISER[s])[0])
                for s in ("wcsph", "isph") for h in (1.2, 2.4) for c in (0.1, 0.4)]
    return [(s, v, h, c, t, st) for s in ("wcsph", "isph") for v in VISCOSITY for h in (1.0, 1.2, 1.5, 2.0, 2.4)
            for c in (0.05, 0.1, 0.2, 0.4) for t in (False, True) for st in STABILISER[s]]


def nearest_distances(x, z):
    """Each point's distance to its nearest other point (a k-d tree, scipy)."""
    if len(x) < 2:
        return np.full(len(x), np.inf)
    from scipy.spatial import cKDTree
    d, _ = cKDTree(np.column_stack([x, z])).query(np.column_stack([x, z]), k=2)
    return d[:, 1]


def classify(result, tolerated=TOLERATED, dr0=DR0):
    """(class, when, class by the tolerant criterion, its when, smallest pair distance / dr0,
    largest density deviation)."""
    closest, deviation = np.inf, 0.0
    first_bad, first_bad_tolerant = {}, {}
    for k in range(len(result.times)):
        f = result.frame(k)
        fluid = f["kind"] == FLUID
        inner = fluid & (f["surface"] == 0)
        near = nearest_distances(f["x"][fluid], f["z"][fluid]) / dr0
        dev = np.abs(f["rho"][inner] / RHO0 - 1) if inner.any() else np.zeros(1)
        closest, deviation = min(closest, float(near.min(initial=np.inf))), max(deviation, float(dev.max()))
        if near.size and near.min() < 0.3:
            first_bad.setdefault("clumped", f["t"])
        if dev.max() > 0.10:
            first_bad.setdefault("compressed", f["t"])
        if near.size and np.mean(near < 0.3) > tolerated:
            first_bad_tolerant.setdefault("clumped", f["t"])
        if np.mean(dev > 0.10) > tolerated:
            first_bad_tolerant.setdefault("compressed", f["t"])

    def verdict(bad):
        if result.summary["status"] != "completed":
            return "diverged", result.summary["t"]
        for c in ("clumped", "compressed"):
            if c in bad:
                return c, bad[c]
        return "stable", None

    return (*verdict(first_bad), *verdict(first_bad_tolerant), closest, deviation)


def draw_map(rows, scheme, out, key="class", dr0=DR0):
    plt = pyplot()
    from matplotlib.colors import ListedColormap
    mine = [r for r in rows if r["scheme"] == scheme]
    ys = sorted({r["setting"] for r in mine})
    xs = sorted({(r["h_factor"], r["courant"]) for r in mine})
    cell = np.full((len(ys), len(xs)), np.nan)
    for r in mine:
        cell[ys.index(r["setting"]), xs.index((r["h_factor"], r["courant"]))] = CLASSES.index(r[key])
    colours = ListedColormap(["#4caf50", "#ffc107", "#ff7043", "#b71c1c"])
    fig, ax = plt.subplots(figsize=(1.2 + 0.45 * len(xs), 1.2 + 0.35 * len(ys)))
    ax.imshow(cell, cmap=colours, vmin=-0.5, vmax=3.5, aspect="auto")
    ax.set_xticks(range(len(xs)), [f"h {h:g}\nC {c:g}" for h, c in xs], fontsize=6)
    ax.set_yticks(range(len(ys)), ys, fontsize=6)
    handles = [plt.Rectangle((0, 0), 1, 1, color=colours(k)) for k in range(4)]
    ax.legend(handles, CLASSES, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=7)
    criterion = "" if key == "class" else ", tolerant criterion"
    ax.set_title(f"{scheme}: case A, dr0 = {dr0} m, t = 1 s{criterion}", fontsize=9)
    return save_figure(fig, out, f"stability_{scheme}" + ("" if key == "class" else "_tolerant"))


def where_it_stops(rows, scheme, key="class"):
    """For each h / dr0 and group (the viscosity, or --grid defaults' kernel): how the
    scheme's runs were classified, and the largest Courant number at which some setting did
    not diverge."""
    lines = []
    for h in sorted({r["h_factor"] for r in rows if r["scheme"] == scheme}):
        for g in sorted({r["group"] for r in rows if r["scheme"] == scheme}):
            mine = [r for r in rows if r["scheme"] == scheme and r["h_factor"] == h and r["group"] == g]
            if not mine:
                continue
            running = [r["courant"] for r in mine if r[key] != "diverged"]
            lines.append([h, g] + [sum(r[key] == c for r in mine) for c in CLASSES] +
                         [max(running) if running else None])
    return table(["h / dr0", "group"] + CLASSES + ["largest Courant not diverged"], lines)


def counts(rows, key):
    return ", ".join(f"{c} {sum(r[key] == c for r in rows)}" for c in CLASSES)


def report(rows, out, quick, plots, grid_name, tolerated, extra_sets, dr0=DR0):
    lines = ["# Stability stress map" + (" (--quick: a corner of the grid, 0.3 s)" if quick else ""), "",
             f"Case A at dr0 = {dr0:g} m, grid `{grid_name}`"
             + (f", with {', '.join('`' + s + '`' for s in extra_sets)} on every run" if extra_sets else "")
             + ". Every number comes from the runs in `runs/`, made or "
             "read by this invocation of `perf/stability.py`; `results.csv` has one row per run. Criteria, in "
             "order: diverged (the run stopped: non-finite value or a particle through a wall), clumped (two fluid "
             "particles closer than 0.3 dr0 in a frame), compressed (a fluid particle off the surface more "
             "than 10 % from rho0), else stable; the tolerant criterion counts a run clumped or compressed only "
             f"where more than {100 * tolerated:g} % of the fluid particles are so at a frame.", ""]
    for scheme in ("wcsph", "isph"):
        mine = [r for r in rows if r["scheme"] == scheme]
        if not mine:
            continue
        lines += [f"## {scheme}", "", f"![{scheme}](stability_{scheme}.png) ![{scheme}, tolerant](stability_{scheme}_tolerant.png)",
                  "", f"{len(mine)} runs: {counts(mine, 'class')}; by the tolerant criterion {counts(mine, 'class_tolerant')}.",
                  "", where_it_stops(rows, scheme), "", "By the tolerant criterion:", "",
                  where_it_stops(rows, scheme, "class_tolerant"), ""]

    def stable(key):
        return ", ".join(f"{s} {sum(r[key] == 'stable' for r in rows if r['scheme'] == s)} of "
                         f"{sum(1 for r in rows if r['scheme'] == s)}" for s in ("wcsph", "isph"))

    lines += ["## Against the paper's conclusions", "",
              "d) *ISPH is generally more stable than WCSPH; artificial viscosity stabilises WCSPH at a cost in "
              f"accuracy.* Stable runs: {stable('class')} (tolerant criterion: {stable('class_tolerant')})"
              "; the tables above give the counts per h and group.", "",
              "e) *Both are unstable with a small h (too few neighbours) and clump with a large one; h = 1.2 dr0 "
              "is proposed.* The tables above give, per h, how many runs diverged, clumped or compressed, and the "
              "largest Courant number at which some setting still ran.", "",
              "## Every run", "",
              table(["scheme", "setting", "h/dr0", "Courant", "class", "when (s)", "tolerant class", "when (s)",
                     "closest / dr0", "max |rho/rho0 - 1|", "wall s"],
                    [[r["scheme"], r["setting"], r["h_factor"], r["courant"], r["class"], r["when"], r["class_tolerant"],
                      r["when_tolerant"], r["closest_dr0"], r["max_density_deviation"], r["wall_s"]]
                     for r in rows]), "", "Plots: " + ", ".join(os.path.basename(p) for p in plots) + "."]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def planned_runs(grid_name, quick, extra_sets=(), schemes=("wcsph", "isph"), options=tuple(ISPH_OPTION), dr0=DR0):
    """(name, case file, row fields, --set keys) of every run of the grid: `extra_sets` (--set)
    first, so that the grid's own keys win, and named in each run's name."""
    t_end = 0.3 if quick else 1.0
    common = [f"domain.dr0={dr0}", f"time.t_end={t_end}", "output.every=0.1"]
    suffix = ("" if dr0 == DR0 else f"_dr0-{dr0:g}") + "".join("_" + "".join(ch if ch.isalnum() or ch in ".-" else "-" for ch in s) for s in extra_sets)
    if grid_name == "defaults":
        cells = [c for c in defaults_grid() if c[0] in schemes and c[4] in options]
        if quick:
            cells = [c for c in cells if c[2] == 1.2 and c[3] in (0.1, 0.4) and c[1] == "cubic" and c[4] in ("defaults", "difference")]
        for scheme, kernel, h, courant, option in cells:
            name = f"engine-defaults_{scheme}_{kernel}_h{h:g}_C{courant:g}_{option}" + suffix
            fields = {"scheme": scheme, "setting": f"{kernel}, {option}", "group": kernel, "h_factor": h, "courant": courant,
                      "kernel": kernel, "option": option}
            yield name, "dambreak.toml", fields, list(extra_sets) + [
                f"method.scheme={scheme}", f"method.kernel={kernel}", f"method.h_factor={h}",
                f"time.courant={courant}"] + ISPH_OPTION[option] + common
        return
    for scheme, visc, h, courant, tensile, stabiliser in grid(quick):
        if scheme not in schemes:
            continue
        name = f"{scheme}_{visc}_h{h:g}_C{courant:g}_tensile-{'on' if tensile else 'off'}_{stabiliser}" + suffix
        fields = {"scheme": scheme, "setting": f"{visc}, tensile {'on' if tensile else 'off'}, {stabiliser}", "group": visc,
                  "viscosity": visc, "h_factor": h, "courant": courant, "tensile": tensile, "stabiliser": stabiliser}
        yield name, "dambreak_wet.toml", fields, list(extra_sets) + [
            f"method.scheme={scheme}", f"method.h_factor={h}", f"time.courant={courant}",
            f"time.courant_force={courant}", f"time.courant_viscous={courant}",
            f"corrections.tensile={'true' if tensile else 'false'}"] + VISCOSITY[visc] + STABILISER[scheme][stabiliser] + common


def main():
    parser = arguments(__doc__)
    parser.add_argument("--tolerated", type=float, default=TOLERATED,
                        help="the tolerant criterion's share of the fluid particles (default 0.001)")
    parser.add_argument("--grid", choices=("paper", "defaults"), default="paper",
                        help="the paper's options (480 runs) or today's defaults with issue 35's options and a kernel axis (90)")
    parser.add_argument("--schemes", default="wcsph,isph", help="the schemes to map, comma-separated (default both)")
    parser.add_argument("--options", default=",".join(ISPH_OPTION),
                        help="--grid defaults: ISPH's options to map, comma-separated (default all four)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", type=key_value,
                        help="a case key for every run (repeatable; part of each run's name)")
    parser.add_argument("--dr0", type=float, default=DR0,
                        help="the grid's resolution in m (default 0.01: 820 fluid particles, so 0.1 %% tolerates none; "
                             "0.005: 3,280, three)")
    args = parser.parse_args()
    schemes, options = args.schemes.split(","), args.options.split(",")
    for bad in [s for s in schemes if s not in ("wcsph", "isph")] + [o for o in options if o not in ISPH_OPTION]:
        parser.error(f"unknown scheme or option {bad!r} (schemes: wcsph, isph; options: {', '.join(ISPH_OPTION)})")
    runs = list(planned_runs(args.grid, args.quick, args.set, schemes, options, args.dr0))
    runner = Runner(args, "stability", len(runs))
    rows = []
    for name, case, fields, sets in runs:
        result = runner.run(name, case, sets)
        cls, when, cls_tolerant, when_tolerant, closest, deviation = classify(result, args.tolerated, args.dr0)
        row = {"name": name, **fields, "class": cls, "when": when, "class_tolerant": cls_tolerant,
               "when_tolerant": when_tolerant, "closest_dr0": closest, "max_density_deviation": deviation}
        row.update(run_columns(result))
        row["threads"] = args.threads
        rows.append(row)
    write_csv(os.path.join(args.out, "results.csv"), rows)
    plots = [draw_map(rows, s, args.out, key, args.dr0) for s in schemes for key in ("class", "class_tolerant")]
    report(rows, args.out, args.quick, plots, args.grid, args.tolerated, args.set, args.dr0)
    print(f"stability: {len(rows)} runs; {counts(rows, 'class')}; tolerant: {counts(rows, 'class_tolerant')}; "
          f"{os.path.join(args.out, 'report.md')}")


if __name__ == "__main__":
    main()
