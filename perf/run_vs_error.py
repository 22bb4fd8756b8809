#!/usr/bin/python3
"""Run time against error: WCSPH and ISPH (hypre BiCGSTAB with Jacobi, with BoomerAMG, and
Eigen's BiCGSTAB) at four resolutions each (three with --quick), wall time on --threads
threads against the error of each run, on:

  still   still water started from P = 0 (cases/hydrostatic.toml), 1 s: RMS of
          P - rho0 g (H - z) more than 3 dr0 below the surface, over rho0 g H
  drop    Monaghan's elliptical drop (cases/elliptical_drop.toml) at t = 0.0076 s: the larger
          relative semi-axis error (exact answer by RK4), and the particles' RMS distance
          from their exact positions
  dry     the dry dam break (cases/dambreak_dry.toml): RMS relative front error against
          Martin & Moyce (1952) Table 2 for 0.8 <= T <= 2.5, and against the finest run of
          the same scheme (self-convergence)
  caseA   the paper's case A (cases/dambreak_wet.toml, its own settings), 1 s: the floor
          probe's noise (RMS of the signal minus its 5 ms running mean, 0.3 < t <= 1 s) and
          the largest mean density error; WCSPH also with continuity and Fourtakas' diffusion

and, at one resolution, two more axes: the time step (Courant 0.05, 0.1, 0.2, 0.3, each
scheme, dry and caseA) and the ISPH solver tolerance (isph.tol 1e-2, 1e-4, 1e-6, each
solver, still and dry).

With --combinations it runs instead WCSPH's ways to step and its formulation (issue 34), each
the engine's defaults plus its keys, at three resolutions each: "defaults" (the
predictor-corrector at Courant 0.3, the defaults until issue 34), "verlet" (time.integrator =
verlet, time.stepping = single), "verlet-dual" (time.stepping = dual at Courant 0.6: today's
defaults) and "verlet-dual-riemann" (and wcsph.formulation = riemann, with no
artificial viscosity: the case files name alpha = 0.1), on the elliptical drop, still water
from P = 0 with a 0.5 s gravity ramp, the dry dam break (self-convergence against a fourth,
finer run), case A by the engine's defaults (cases/dambreak.toml: the floor probe's noise and
mean) and Buchner's dam break (cases/dambreak_buchner.toml to 1.3 s, t sqrt(g/H) = 5.3: the
end-wall probe's impact time, 1 ms peak, impulse and plateau against the data).

    perf/run_vs_error.py --out DIR [--quick] [--combinations] [--wisp build/wisp] [--threads 2]

Writes DIR/runs/*.h5, DIR/results.csv (one row per run), DIR/run_vs_error_*.png (error
against wall time per measure, one line per scheme) and DIR/report.md (observed orders, and
for each measure which scheme reaches a common error first and at what cost). Resumes: a
run whose result file is complete is read, not run again.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import buchner  # noqa: E402
from measures import (drop_axes_error, front_at, martin_moyce, probe_noise, rms_relative,  # noqa: E402
                      still_water, worst_mean_density_error)
from study import (Runner, arguments, fmt, observed_order, pyplot, run_columns, save_figure,  # noqa: E402
                   short_status, table, write_csv)

A = 0.146   # the dry dam break's column width, m

SCHEMES = {
    "wcsph": ["method.scheme=wcsph"],
    "isph-jacobi": ["method.scheme=isph", "isph.solver=hypre-bicgstab", "isph.preconditioner=jacobi"],
    "isph-boomeramg": ["method.scheme=isph", "isph.solver=hypre-bicgstab", "isph.preconditioner=boomeramg"],
    "isph-eigen": ["method.scheme=isph", "isph.solver=eigen-bicgstab"],
}
ISPH = [s for s in SCHEMES if s != "wcsph"]
DUAL = ["time.integrator=verlet", "time.stepping=dual", "time.courant=0.6"]
COMBINATIONS = {   # "defaults": the predictor-corrector, the defaults until issue 34 (item 5)
    "defaults": ["time.integrator=predictor_corrector"],
    "verlet": ["time.integrator=verlet", "time.stepping=single"],
    "verlet-dual": DUAL,
    "verlet-dual-riemann": DUAL + ["wcsph.formulation=riemann", "viscosity.alpha=0"],
}


def scheme_sets(scheme):
    """The --set list that makes a scheme or a combination (wcsph-fourtakas otherwise)."""
    if scheme in SCHEMES:
        return list(SCHEMES[scheme])
    if scheme in COMBINATIONS:
        return list(COMBINATIONS[scheme])
    return ["method.scheme=wcsph", "method.density=continuity", "wcsph.density_diffusion=fourtakas"]


def plan(quick):
    """Every run of the study: (case key, scheme, dr0, extra sets, axis, axis value)."""
    res = {
        "still": [0.04, 0.03, 0.02] if quick else [0.02, 0.015, 0.01, 0.0075],
        "drop": [0.1, 0.08, 0.0667] if quick else [0.05, 0.04, 0.0333, 0.025],
        "dry": [A / n for n in ((12, 16, 20) if quick else (24, 40, 60, 80))],
        "caseA": [0.025, 0.02, 0.015] if quick else [0.015, 0.012, 0.01, 0.0075],
    }
    runs = []
    for case, dr0s in res.items():
        schemes = list(SCHEMES) + (["wcsph-fourtakas"] if case == "caseA" else [])
        for scheme in schemes:
            for dr0 in dr0s:
                runs.append((case, scheme, dr0, [], "resolution", dr0))
    courant_cases = ["dry"] if quick else ["dry", "caseA"]
    for case in courant_cases:
        dr0 = res[case][0] if quick else res[case][1]
        for scheme in SCHEMES:
            for c in ((0.1, 0.3) if quick else (0.05, 0.1, 0.2, 0.3)):
                runs.append((case, scheme, dr0, [f"time.courant={c}"], "courant", c))
    for case in (["dry"] if quick else ["still", "dry"]):
        dr0 = res[case][0] if quick else res[case][1]
        for scheme in (["isph-jacobi"] if quick else ISPH):
            for tol in ((1e-2, 1e-6) if quick else (1e-2, 1e-4, 1e-6)):
                runs.append((case, scheme, dr0, [f"isph.tol={tol}"], "tol", tol))
    return runs, quick


def plan_combinations(quick):
    """--combinations: every combination at three resolutions of each case (the dry dam break's
    fourth, finest, is its self-convergence reference)."""
    res = {
        "drop": [0.1, 0.08, 0.0667] if quick else [0.05, 0.0333, 0.025],
        "still": [0.04, 0.03, 0.02] if quick else [0.02, 0.01, 0.005],
        "dry": [A / n for n in ((12, 16, 20, 24) if quick else (20, 40, 60, 120))],
        "caseA": [0.025, 0.02, 0.015] if quick else [0.01, 0.0075, 0.005],
        "buchner": [0.06, 0.05, 0.04] if quick else [0.02, 0.015, 0.01],
    }
    return [(case, combination, dr0, [], "resolution", dr0) for case, dr0s in res.items() for combination in COMBINATIONS
            for dr0 in dr0s], quick


def combination_case_sets(case, sets, quick):
    """The case file and --set list of a --combinations run whose case differs from the main study's."""
    if case == "still":   # from P = 0, gravity ramped up over 0.5 s (0.1 s with --quick)
        return "hydrostatic.toml", sets + ["domain.initial_pressure=zero", f"physics.gravity_ramp={0.1 if quick else 0.5}",
                                           f"time.t_end={0.3 if quick else 1.0}", "output.every=0"]
    if case == "caseA":   # the engine's defaults, not the paper's case file
        return "dambreak.toml", sets + [f"time.t_end={0.5 if quick else 1.0}", "output.every=0"]
    if case == "buchner":
        return "dambreak_buchner.toml", sets + ["time.t_end=1.3", "output.every=0"]
    return None


def case_sets(case, scheme, dr0, quick):
    """The case file and the --set list of one run."""
    sets = scheme_sets(scheme) + [f"domain.dr0={dr0!r}"]
    if scheme in COMBINATIONS and (special := combination_case_sets(case, sets, quick)):
        return special
    if case == "still":
        return "hydrostatic.toml", sets + ["domain.initial_pressure=zero", f"time.t_end={0.3 if quick else 1.0}",
                                           "output.every=0"]
    if case == "drop":
        return "elliptical_drop.toml", sets + (["isph.variant=di"] if scheme in ISPH else []) + ["output.every=0"]
    if case == "dry":
        return "dambreak_dry.toml", sets + ["time.t_end=0.22", "output.every=0"]
    return "dambreak_wet.toml", sets + [f"time.t_end={0.5 if quick else 1.0}", "output.every=0"]


def measure(case, result, quick):
    """The error columns of one run (None where a run did not reach the time measured)."""
    ok = result.summary["status"] == "completed"
    if case == "still":
        err, speed = still_water(result) if ok else (None, None)
        return {"still_p_rms": err, "still_max_speed": speed}
    if case == "drop":
        if not ok:
            return {"drop_axes": None, "drop_position": None}
        fx, fz, pos = drop_axes_error(result)
        return {"drop_axes": max(abs(fx), abs(fz)), "drop_position": pos}
    if case == "dry":
        T, Z = martin_moyce()
        return {"dry_front_mm": rms_relative(front_at(result, T), Z) if ok else None}
    if case == "buchner":
        return buchner_errors(result) if ok else dict.fromkeys(BUCHNER_KEYS)
    noise, mean = probe_noise(result, t_to=0.5 if quick else 1.0) if ok else (None, None)
    return {"caseA_noise_pa": noise, "caseA_probe_mean_pa": mean, "caseA_density_error": worst_mean_density_error(result)}


BUCHNER_KEYS = ("buchner_impact", "buchner_peak", "buchner_impulse", "buchner_plateau")


def buchner_data():
    data = np.loadtxt(buchner.DATA, delimiter=",", comments="#", skiprows=4)
    order = np.argsort(data[:, 0])
    return buchner.measures(data[order, 0], data[order, 1])


def buchner_errors(result):
    """The end-wall probe P1 against Buchner's data (perf/buchner.py's measures): the impact's
    difference in t sqrt(g/H), and the 1 ms peak's, the impulse's and the plateau's relative errors."""
    t_scale = np.sqrt(buchner.G / buchner.H)
    t, v = result.probes["P1"]
    run = buchner.measures(t * t_scale, v / (buchner.RHO0 * buchner.G * buchner.H), 1e-3 * t_scale)
    data = buchner_data()
    return {"buchner_impact": run[0] - data[0], "buchner_peak": run[2] / data[1] - 1,
            "buchner_impulse": run[3] / data[3] - 1, "buchner_plateau": run[4] / data[4] - 1}


def self_convergence(rows, results):
    """dry_front_self: RMS relative front difference from the finest run of the same scheme
    (resolution axis) or from the axis's most careful run (smallest Courant, tightest tol)."""
    T, _ = martin_moyce()
    groups = {}
    for k, r in enumerate(rows):
        if r["case"] == "dry":
            groups.setdefault((r["scheme"], r["axis"], r["dr0"] if r["axis"] != "resolution" else None), []).append(k)
    for members in groups.values():
        ok = [k for k in members if rows[k]["status"] == "completed"]
        if not ok:
            continue
        ref = min(ok, key=lambda k: rows[k]["axis_value"])
        ref_front = front_at(results[ref], T)
        for k in ok:
            if k != ref:
                rows[k]["dry_front_self"] = rms_relative(front_at(results[k], T), ref_front)


# (column, title, converges): True for an error that should fall with dr0 (observed orders
# and the first to reach it), False for one that need not (the first to reach it only).
MEASURES = [("still_p_rms", "still water: RMS pressure error / rho0 g H", True),
            ("drop_axes", "elliptical drop: semi-axis error", True),
            ("drop_position", "elliptical drop: RMS position error / R", True),
            ("dry_front_mm", "dry dam break: front error against Martin & Moyce", True),
            ("dry_front_self", "dry dam break: front difference from the finest run", True),
            ("caseA_noise_pa", "case A: floor probe noise, Pa", False),
            ("caseA_density_error", "case A: largest |mean density error|", False)]
# --combinations: case A's probe by the engine's defaults (its mean has no exact answer), and Buchner's probe.
COMBINATION_MEASURES = [m for m in MEASURES if m[0] != "caseA_density_error"] + [
    ("caseA_probe_mean_pa", "case A: floor probe mean, Pa", None),   # a value, not an error: the table only
    ("buchner_impact", "Buchner: impact time - the data's, in t sqrt(g/H)", False),
    ("buchner_peak", "Buchner: 1 ms peak, relative to the data's", False),
    ("buchner_impulse", "Buchner: impulse, relative to the data's", False),
    ("buchner_plateau", "Buchner: plateau, relative to the data's", False)]


def plot(rows, out, key, title):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    drawn = False
    for scheme in sorted({r["scheme"] for r in rows}):
        pts = sorted((r["wall_s"], abs(r[key])) for r in rows if r["scheme"] == scheme and r["axis"] == "resolution"
                     and r.get(key) not in (None, "") and abs(r[key]) > 0)
        if pts:
            ax.loglog(*zip(*pts), "o-", label=scheme)
            drawn = True
    ax.set_xlabel("wall time, s")
    ax.set_ylabel(title)
    ax.set_title(title, fontsize=10)
    if drawn:
        ax.legend(fontsize=8)
    return save_figure(fig, out, f"run_vs_error_{key}")


def first_to_reach(rows, key):
    """The largest of the schemes' smallest errors (an error every scheme reaches), and for each
    scheme its cheapest run at or below it."""
    best = {}
    for r in rows:
        if r["axis"] == "resolution" and r.get(key) not in (None, ""):
            best.setdefault(r["scheme"], []).append((abs(r[key]), r["wall_s"], r["dr0"]))
    if len(best) < 2:
        return None, []
    target = max(min(e for e, _, _ in runs) for runs in best.values())
    reach = sorted(min((w, d, e) for e, w, d in runs if e <= target) + (s,) for s, runs in best.items())
    return target, reach


def report(rows, out, quick, plots, measures):
    lines = ["# Run time against error" + (" (--quick: coarse, short)" if quick else ""), "",
             "Every number below comes from the runs in `runs/` of this folder, made or read by this "
             "invocation of `perf/run_vs_error.py`; `results.csv` has one row per run. Wall times are "
             "whole runs, on the number of threads in the CSV's `threads` column.", ""]
    failed = [r for r in rows if r["status"] != "completed"]
    if failed:
        lines += ["Runs that did not complete (their error columns are empty):", ""]
        lines += [f"- {r['name']}: {r['status']}" for r in failed]
        lines.append("")
    if any(r["scheme"] in COMBINATIONS for r in rows):
        lines += ["WCSPH's combinations, each the engine's defaults plus: " +
                  "; ".join(f"**{c}** {' '.join(sets) or '(nothing)'}" for c, sets in COMBINATIONS.items()) + ".", ""]
    for key, title, converges in measures:
        case = key.split("_")[0]
        res = [r for r in rows if r["case"] == case and r["axis"] == "resolution"]
        lines += [f"## {title}", "", f"![{key}](run_vs_error_{key}.png)", ""]
        header = ["scheme", "dr0 (m)", "particles", "steps", "wall s", key]
        lines.append(table(header, [[r["scheme"], r["dr0"], r["particles"], r["steps"], r["wall_s"], r.get(key)]
                                    for r in res]))
        lines.append("")
        if converges is None:
            continue
        if converges:
            orders = []
            for scheme in sorted({r["scheme"] for r in res}):
                mine = [r for r in res if r["scheme"] == scheme and r.get(key) not in (None, "")]
                o = observed_order([r["dr0"] for r in mine], [abs(r[key]) for r in mine])
                orders.append(f"{scheme} {fmt(o, 2)}")
            lines += ["Observed order (least-squares slope of log error against log dr0): " + ", ".join(orders) + ".", ""]
        target, reach = first_to_reach(res, key)
        if reach:
            lines.append(f"Smallest error every scheme reaches: {fmt(target)}. Cheapest run at or below it: " +
                         "; ".join(f"{s} {fmt(w)} s (dr0 {fmt(d)})" for w, d, e, s in reach) +
                         f". First: **{reach[0][3]}**, {fmt(reach[-1][0] / reach[0][0], 2)} times faster than the slowest.")
            lines.append("")
    for axis, label in (("courant", "time step (Courant number)"), ("tol", "ISPH solver tolerance")):
        ax_rows = [r for r in rows if r["axis"] == axis]
        if not ax_rows:
            continue
        keys = [k for k, _, _ in measures if any(r.get(k) not in (None, "") for r in ax_rows)]
        lines += [f"## The {label} axis", "",
                  table(["case", "scheme", "dr0", axis, "status", "steps", "wall s"] + keys,
                        [[r["case"], r["scheme"], r["dr0"], r["axis_value"], short_status(r), r["steps"], r["wall_s"]] +
                         [r.get(k) for k in keys] for r in ax_rows]), ""]
    lines += ["Plots: " + ", ".join(os.path.basename(p) for p in plots) + "."]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = arguments(__doc__)
    ap.add_argument("--combinations", action="store_true",
                    help="WCSPH's ways to step and its formulation against the defaults, instead of the schemes")
    args = ap.parse_args()
    runs, quick = plan_combinations(args.quick) if args.combinations else plan(args.quick)
    measures = COMBINATION_MEASURES if args.combinations else MEASURES
    runner = Runner(args, "run_vs_error", len(runs))
    rows, results = [], []
    for case, scheme, dr0, extra, axis, value in runs:
        name = f"{case}_{scheme}_{axis}_{value:g}" + ("" if axis == "resolution" else f"_dr0_{dr0:.4g}")
        case_file, sets = case_sets(case, scheme, dr0, quick)
        result = runner.run(name, case_file, sets + extra)
        row = {"name": name, "case": case, "scheme": scheme, "options": " ".join(sets[len(scheme_sets(scheme)):] + extra),
               "dr0": dr0, "axis": axis, "axis_value": value}
        row.update(run_columns(result))
        row["threads"] = args.threads
        row.update(measure(case, result, quick))
        rows.append(row)
        results.append(result)
    self_convergence(rows, results)
    write_csv(os.path.join(args.out, "results.csv"), rows)
    plots = [plot(rows, args.out, key, title) for key, title, _ in measures]
    report(rows, args.out, quick, plots, measures)
    print(f"run_vs_error: {len(rows)} runs; {os.path.join(args.out, 'report.md')}, results.csv and {len(plots)} plots")


if __name__ == "__main__":
    main()
