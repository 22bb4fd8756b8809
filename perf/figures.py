#!/usr/bin/python3
"""The paper's figures, from the case files that exist (cases/fig*.toml, and case A for
Figs. 3, 4 and 11), one PNG each, and a report that puts each beside the paper's finding
and says in numbers whether wisp reproduces it:

  Fig. 2   pressure field and surface at t = 0.3 s: WCSPH + artificial viscosity (a), ISPH +
           artificial + surface viscosity (b), ISPH + effective + surface viscosity (c)
  Fig. 3   the floor probe (x = 0.4 m) against time, WCSPH and ISPH (case A, dr0 = 0.005)
  Fig. 4   the mean density error against time, the same runs
  Fig. 5   ISPH, effective viscosity, h = 1.2 and 2.4 dr0, t = 0.3 s
  Fig. 6   WCSPH, effective viscosity, without and with the tensile correction, t = 0.5 s
  Fig. 7   ISPH without viscosity, without and with the surface viscosity, t = 0.5 s
  Fig. 8   ISPH, effective viscosity: kernel correction and surface viscosity, t = 0.3 s
  Fig. 9   case B, dummy walls: ISPH, WCSPH summation, WCSPH continuity, t = 0.3 s
  Fig. 10  case B, repulsive walls, three parameter sets, t = 0.3 s
  Fig. 11  cost and mean dt against particles (case A at three resolutions)

The numbers: diverged or not and when, fluid particles through a wall, the smallest pair
distance (clustering), isolated surface particles (no other fluid particle within 1.5 dr0:
splashes and surface fluctuations), the pressure field's roughness (RMS of each fluid
particle's pressure minus the mean of its neighbours within 2h, over rho0 g H), the probe's
noise (RMS of the signal minus its 5 ms running mean) and the mean density error.

    perf/figures.py --out DIR [--quick] [--wisp build/wisp] [--threads 2]

--quick: dr0 doubled (0.01 m), Figs. 3 and 4 to 0.5 s instead of 3.2 s. Writes DIR/runs/*.h5,
DIR/results.csv, DIR/fig02.png ... fig11.png and DIR/report.md. Resumes as the other studies.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from measures import probe_noise, worst_mean_density_error  # noqa: E402
from study import (Runner, arguments, fmt, observed_order, pyplot, run_columns, save_figure,  # noqa: E402
                   short_status, table, write_csv)
from wisp_reader import FLUID  # noqa: E402

RHO0, G = 1000.0, 9.81
# The paper's ISPH: DV's source, Brookshaw's rows beside the surface, no shifting (the
# engine's defaults: DI, the consistent rows, Lind's shifting).
PAPER_ISPH = ["isph.variant=dv", "isph.surface_laplacian=brookshaw", "isph.shifting=none", "isph.preconditioner=jacobi"]

# Each figure: (name, case file, snapshot time or None, [(panel, --set list)], the paper's finding).
FIGURES = [
    ("fig02", "fig02_wcsph_isph_viscosity.toml", 0.3,
     [("a WCSPH, artificial", []),
      ("b ISPH, artificial + surface", ["method.scheme=isph", "viscosity.surface=true"] + PAPER_ISPH),
      ("c ISPH, effective + surface", ["method.scheme=isph", "viscosity.model=laminar", "viscosity.turbulence=smagorinsky",
                                       "viscosity.surface=true"] + PAPER_ISPH)],
     "similar free surfaces; WCSPH's pressure field noisy, ISPH's smooth (conclusion a)"),
    ("fig05", "fig05_smoothing_length.toml", 0.3,
     [("a h = 1.2 dr0", PAPER_ISPH), ("b h = 2.4 dr0", ["method.h_factor=2.4"] + PAPER_ISPH)],
     "h = 2.4 dr0 clusters particles (tensile instability); the paper's 5b still runs (conclusion e)"),
    ("fig06", "fig06_wcsph_effective_viscosity.toml", 0.5,
     [("a no stabilisation", []), ("b tensile correction", ["corrections.tensile=true"])],
     "WCSPH with effective viscosity alone diverges, clustering first; the tensile correction removes the "
     "clustering but the run stays unstable (conclusion d)"),
    ("fig07", "fig07_surface_viscosity.toml", 0.5,
     [("a non-viscous", PAPER_ISPH), ("b surface viscosity", ["viscosity.surface=true"] + PAPER_ISPH)],
     "without viscosity the surface fluctuates; the surface viscosity removes it (conclusion b)"),
    ("fig08", "fig08_surface_viscosity_kernel_correction.toml", 0.3,
     [("a neither", PAPER_ISPH), ("b kernel correction", ["corrections.kernel_gradient=true"] + PAPER_ISPH),
      ("c surface viscosity", ["viscosity.surface=true"] + PAPER_ISPH),
      ("d both", ["corrections.kernel_gradient=true", "viscosity.surface=true"] + PAPER_ISPH)],
     "the surface viscosity smooths the surface more than the kernel correction does (conclusion b)"),
    ("fig09", "fig09_dummy_walls_density.toml", 0.3,
     [("a ISPH", ["method.scheme=isph"] + PAPER_ISPH), ("b WCSPH summation", []),
      ("c WCSPH continuity", ["method.density=continuity"])],
     "dummy walls let no particle through; WCSPH with summation is more accurate than with continuity "
     "(conclusions b, c)"),
    ("fig10", "fig10_repulsive_walls.toml", 0.3,
     [("a r_b = 1.2 dr0, D = 4e-4", []), ("b r_b = 0.001 m", ["boundary.r_b=0.001"]), ("c D = 4e-6", ["boundary.D=4e-6"])],
     "10a lets no particle through; 10b and 10c let particles penetrate (conclusion c)"),
]


def yes(flag):
    return "yes" if flag else "**no**"


def verdict(name, rows):
    """Whether wisp reproduces the paper's finding for a figure, from its panels' numbers."""
    ran = [r["status"] == "completed" for r in rows]
    if name == "fig02":
        w, i = rows[0]["p_roughness"], min(r["p_roughness"] for r in rows[1:])
        return f"WCSPH's pressure rougher than both ISPH runs': {yes(w > i)} ({fmt(w)} against at most {fmt(i)})."
    if name == "fig05":
        return (f"h = 2.4 dr0 clusters more (closest pair {fmt(rows[1]['closest_dr0'])} against {fmt(rows[0]['closest_dr0'])} "
                f"dr0): {yes(rows[1]['closest_dr0'] < rows[0]['closest_dr0'])}; 5b runs to the end as the paper's: {yes(ran[1])}.")
    if name == "fig06":
        return (f"6a diverges: {yes(not ran[0])}; 6a clusters (closest below 0.3 dr0): {yes(rows[0]['closest_dr0'] < 0.3)}; "
                f"6b clusters less: {yes(rows[1]['closest_dr0'] > rows[0]['closest_dr0'])}; 6b diverges: {yes(not ran[1])}.")
    if name in ("fig07", "fig08"):
        base, visc = (rows[0], rows[1]) if name == "fig07" else (rows[1], rows[2])
        what = "than none" if name == "fig07" else "than the kernel correction"
        return (f"fewer isolated surface particles with the surface viscosity {what} ({visc['isolated']} against "
                f"{base['isolated']}, or the other diverged): {yes(visc['isolated'] < base['isolated'] or base['status'] != 'completed')}.")
    if name == "fig09":
        return (f"no particle through a dummy wall, nor in one: "
                f"{yes(all(r['through_wall'] == 0 and r['in_walls'] == 0 for r in rows))}.")
    if name == "fig10":
        t = [r["through_wall"] for r in rows]
        return f"10a none through: {yes(t[0] == 0)} ({t[0]}); 10b and 10c let particles through: {yes(t[1] > 0 and t[2] > 0)} ({t[1]}, {t[2]})."
    return ""


def neighbours_mean_difference(x, z, p, radius):
    """RMS over particles of p minus the mean p of the others within `radius`."""
    from scipy.spatial import cKDTree
    pts = np.column_stack([x, z])
    tree = cKDTree(pts)
    diffs = []
    for i, near in enumerate(tree.query_ball_point(pts, radius)):
        others = [j for j in near if j != i]
        if others:
            diffs.append(p[i] - p[others].mean())
    return float(np.sqrt(np.mean(np.square(diffs)))) if diffs else float("nan")


def snapshot_numbers(result, t, dr0, h_factor, H):
    """The numbers of one panel's frame nearest to t."""
    from scipy.spatial import cKDTree
    f = result.frame_at(t)
    fluid = f["kind"] == FLUID
    x, z, p = f["x"][fluid], f["z"][fluid], f["p"][fluid]
    d, _ = cKDTree(np.column_stack([x, z])).query(np.column_stack([x, z]), k=2)
    return {"frame_t": f["t"], "closest_dr0": float(d[:, 1].min() / dr0), "isolated": int((d[:, 1] > 1.5 * dr0).sum()),
            "p_roughness": neighbours_mean_difference(x, z, p, 2 * h_factor * dr0) / (RHO0 * G * H),
            "through_wall": int(result.summary["fluid_outside"]), "in_walls": int(result.summary.get("fluid_in_walls", 0))}


def draw_panels(results, panels, t, name, title, out):
    plt = pyplot()
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.2), squeeze=False)
    for ax, (label, _), r in zip(axes[0], panels, results):
        f = r.frame_at(t)
        fluid = f["kind"] == FLUID
        ax.scatter(f["x"][~fluid], f["z"][~fluid], s=0.5, c="0.6", linewidths=0)
        lo, hi = np.percentile(f["p"][fluid], [1, 99])
        sc = ax.scatter(f["x"][fluid], f["z"][fluid], s=1.5, c=f["p"][fluid], vmin=lo, vmax=hi, linewidths=0)
        fig.colorbar(sc, ax=ax, label="p, Pa (1-99 %ile)", shrink=0.8)
        status = r.summary["status"]
        ax.set_title(f"{label}, t = {f['t']:.2f} s" + ("" if status == "completed" else "\n(diverged)"), fontsize=8)
        ax.set_aspect("equal")
    fig.suptitle(title, fontsize=9)
    return save_figure(fig, out, name)


def draw_series(runs, name, out, quantity):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for label, r in runs:
        if quantity == "probe":
            t, v = r.probe("floor_x0.4")
        else:
            t, v = r.series["t"], 100 * r.series["mean_density_error"]
        ax.plot(t, v, lw=0.6, label=label)
    ax.set_xlabel("t, s")
    ax.set_ylabel("floor pressure at x = 0.4 m, Pa" if quantity == "probe" else "mean density error, %")
    ax.legend(fontsize=8)
    return save_figure(fig, out, name)


def draw_cost(rows, out):
    plt = pyplot()
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.5))
    for scheme in ("wcsph", "isph"):
        mine = sorted((r["particles"], r["wall_s"], r["mean_dt"]) for r in rows if r["scheme"] == scheme)
        n, w, dt = zip(*mine)
        a.loglog(n, w, "o-", label=scheme)
        b.loglog(n, dt, "o-", label=scheme)
    a.set(xlabel="fluid particles", ylabel="wall time, s")
    b.set(xlabel="fluid particles", ylabel="mean dt, s")
    a.legend()
    return save_figure(fig, out, "fig11")


def main():
    args = arguments(__doc__).parse_args()
    dr0 = 0.01 if args.quick else 0.005
    series_end = 0.5 if args.quick else 3.2
    cost_dr0s = [0.02, 0.015, 0.012] if args.quick else [0.012, 0.01, 0.0075]
    total = sum(len(p) for _, _, _, p, _ in FIGURES) + 2 + 2 * len(cost_dr0s)
    runner = Runner(args, "figures", total)
    rows, lines = [], ["# The paper's figures" + (" (--quick: dr0 = 0.01 m, Figs. 3-4 to 0.5 s)" if args.quick else ""), "",
                       "Every number comes from the runs in `runs/` made or read by this invocation of "
                       "`perf/figures.py` (`results.csv` has one row per run). Roughness: RMS of each fluid particle's "
                       "pressure minus its neighbours' mean within 2h, over rho0 g H (H the column height); isolated: "
                       "fluid particles with no other within 1.5 dr0; closest: the smallest pair distance over dr0.", ""]
    for name, case, t, panels, finding in FIGURES:
        results = []
        for label, sets in panels:
            tag = label.split()[0]
            # Fig. 10's r_b is 1.2 dr0 in the case file, in metres: keep it 1.2 dr0 at the --quick spacing.
            scale = [f"boundary.r_b={1.2 * dr0:g}"] if name == "fig10" and not any("r_b" in s for s in sets) else []
            r = runner.run(f"{name}{tag}", case, sets + scale + [f"domain.dr0={dr0}"])
            h_factor = 2.4 if "method.h_factor=2.4" in sets else 1.2
            H = 0.25 if "fig0" in case and "fig09" not in case else 0.2
            row = {"figure": name, "panel": label, "options": " ".join(sets), "threads": args.threads}
            row.update(run_columns(r))
            row.update(snapshot_numbers(r, t, dr0, h_factor, H))
            rows.append(row)
            results.append(r)
        draw_panels(results, panels, t, name, f"{name}: {case}", args.out)
        mine = [r for r in rows if r["figure"] == name]
        lines += [f"## {name} ({case})", "", f"The paper: {finding}.", "", f"![{name}]({name}.png)", "",
                  table(["panel", "status", "frame t", "through a wall", "in a wall", "closest / dr0", "isolated", "roughness",
                         "wall s"],
                        [[r["panel"], short_status(r), r["frame_t"], r["through_wall"], r["in_walls"], r["closest_dr0"], r["isolated"],
                          r["p_roughness"], r["wall_s"]] for r in mine]), "", "Reproduced? " + verdict(name, mine), ""]
    # Figs. 3 and 4: case A by both schemes.
    pair = []
    for scheme, sets in (("wcsph", ["method.scheme=wcsph"]), ("isph", ["method.scheme=isph"] + PAPER_ISPH)):
        r = runner.run(f"fig03_{scheme}", "dambreak_wet.toml",
                       sets + [f"domain.dr0={dr0}", f"time.t_end={series_end}", "output.every=0"])
        noise, mean = probe_noise(r, t_to=min(1.0, series_end))
        row = {"figure": "fig03-04", "panel": scheme, "options": " ".join(sets), "threads": args.threads,
               "probe_noise_pa": noise, "probe_mean_pa": mean, "worst_mean_density_error": worst_mean_density_error(r),
               "final_mean_density_error": float(r.series["mean_density_error"][-1])}
        row.update(run_columns(r))
        rows.append(row)
        pair.append((scheme, r))
    draw_series(pair, "fig03", args.out, "probe")
    draw_series(pair, "fig04", args.out, "density")
    mine = [r for r in rows if r["figure"] == "fig03-04"]
    ratio = mine[0]["probe_noise_pa"] / mine[1]["probe_noise_pa"] if mine[1]["probe_noise_pa"] else None
    lines += ["## fig03 and fig04 (case A, dambreak_wet.toml)", "",
              "The paper: the WCSPH probe is noisy and ISPH's smooth, with the same mean (Fig. 3); the mean density "
              "error reaches about +2 % for WCSPH and about -3 % for ISPH (Fig. 4).", "",
              "![fig03](fig03.png)", "", "![fig04](fig04.png)", "",
              table(["scheme", "status", "probe noise, Pa (0.3-1 s)", "probe mean, Pa", "largest mean density error",
                     "final mean density error", "wall s"],
                    [[r["panel"], short_status(r), r["probe_noise_pa"], r["probe_mean_pa"], r["worst_mean_density_error"],
                      r["final_mean_density_error"], r["wall_s"]] for r in mine]), "",
              f"Reproduced? WCSPH's probe noisier than ISPH's: {yes(ratio is not None and ratio > 1)} ({fmt(ratio, 3)} times); "
              f"means within 10 %: {yes(abs(mine[0]['probe_mean_pa'] - mine[1]['probe_mean_pa']) < 0.1 * abs(mine[1]['probe_mean_pa']))}; "
              f"WCSPH's density error positive and ISPH's negative at their extremes: "
              f"{yes(mine[0]['worst_mean_density_error'] > 0 and mine[1]['worst_mean_density_error'] < 0)}.", ""]
    # Fig. 11: cost against particles.
    cost = []
    for d in cost_dr0s:
        for scheme, sets in (("wcsph", ["method.scheme=wcsph"]), ("isph", ["method.scheme=isph"] + PAPER_ISPH)):
            r = runner.run(f"fig11_{scheme}_{d:g}", "dambreak_wet.toml",
                           sets + [f"domain.dr0={d}", "time.t_end=0.5", "output.every=0"])
            row = {"figure": "fig11", "panel": scheme, "scheme": scheme, "dr0": d, "threads": args.threads}
            row.update(run_columns(r))
            rows.append(row)
            cost.append(row)
    draw_cost(cost, args.out)
    exps = {s: observed_order([r["particles"] for r in cost if r["scheme"] == s],
                              [r["wall_s"] for r in cost if r["scheme"] == s]) for s in ("wcsph", "isph")}
    lines += ["## fig11 (case A, 0.5 s; the full Table 1 is perf/table1.py)", "",
              "The paper: cost grows as n^1.7 (ISPH) and n^1.5 (WCSPH); ISPH about 5 times faster.", "",
              "![fig11](fig11.png)", "",
              table(["scheme", "dr0", "particles", "wall s", "mean dt"],
                    [[r["scheme"], r["dr0"], r["particles"], r["wall_s"], r["mean_dt"]] for r in cost]), "",
              f"Fitted exponents: WCSPH {fmt(exps['wcsph'], 3)}, ISPH {fmt(exps['isph'], 3)}. WCSPH / ISPH wall time: " +
              ", ".join(fmt(w["wall_s"] / i["wall_s"], 3) for w, i in
                        zip([r for r in cost if r["scheme"] == "wcsph"], [r for r in cost if r["scheme"] == "isph"])) + "."]
    write_csv(os.path.join(args.out, "results.csv"), rows)
    with open(os.path.join(args.out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"figures: {len(rows)} runs; {os.path.join(args.out, 'report.md')}")


if __name__ == "__main__":
    main()
