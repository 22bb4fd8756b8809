#!/usr/bin/python3
"""The paper's Table 1: case A (cases/dambreak_wet.toml) to 3.2 s at dr0 = 0.012, 0.01, 0.0075,
0.005 and 0.0025 m, by both schemes with the paper's settings (the case file's; ISPH with
hypre BiCGSTAB, Jacobi, tolerance 0.01, DV's source, Brookshaw's rows and no shifting, which
the paper did not have), plus
ISPH with BoomerAMG and with Eigen's BiCGSTAB, and WCSPH by the engine's defaults
(cases/dambreak.toml: Verlet with dual stepping at Courant 0.6, continuity with fourtakas'
diffusion, extrapolated walls) beside its paper-settings row. The paper's columns (particles, CPU time,
mean dt, the WCSPH / ISPH ratio) with the paper's numbers beside ours (a Core2 Duo T7500),
and the fitted exponent of cost against particle count per scheme (the paper: ISPH 1.7,
WCSPH 1.5). Goals (issue 9): the whole table in under 15 minutes on 2 threads, ISPH with
BoomerAMG growing no faster than n^1.55; (issue 34) every WCSPH row at least 3 times faster
by the engine's defaults than by the paper's settings; the report says whether each is met.

    perf/table1.py --out DIR [--quick] [--wisp build/wisp] [--threads 2]

--quick: dr0 = 0.012 and 0.01 to 0.3 s. Writes DIR/runs/*.h5, DIR/results.csv,
DIR/table1_cost.png (the paper's Fig. 11: CPU time and mean dt against particles) and
DIR/report.md. Resumes: complete result files are read, not rerun.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study import (Runner, arguments, fmt, observed_order, pyplot, run_columns, save_figure, table,  # noqa: E402
                   write_csv)

# dr0: (particles, ISPH s, WCSPH s, ISPH mean dt, WCSPH mean dt); docs/method.md section 10.
PAPER = {
    0.012: (560, 77, 810, 1.3e-3, 8.3e-5),
    0.01: (820, 165, 1422, 9.5e-4, 7.2e-5),
    0.0075: (1461, 418, 3372, 7.3e-4, 5.2e-5),
    0.005: (3280, 1867, 11322, 3.8e-4, 3.4e-5),
    0.0025: (11861, 15520, 77102, 1.8e-4, 1.6e-5),
}
PAPER_EXPONENT = {"isph": 1.7, "wcsph": 1.5}
# The paper's ISPH: DV's source and Brookshaw's rows beside the surface (the engine's
# defaults are DI and the consistent rows), no shifting.
PAPER_ISPH = ["method.scheme=isph", "isph.variant=dv", "isph.surface_laplacian=brookshaw", "isph.shifting=none",
              "isph.preconditioner=jacobi"]
SCHEMES = {
    "isph": PAPER_ISPH,
    "wcsph": ["method.scheme=wcsph"],
    "isph-boomeramg": PAPER_ISPH + ["isph.preconditioner=boomeramg"],
    "isph-eigen": PAPER_ISPH + ["isph.solver=eigen-bicgstab"],
    "wcsph-defaults": [],
}
# Each scheme's case file: the paper's case A, or the same flow by the engine's defaults.
CASE_FILE = {"wcsph-defaults": "dambreak.toml"}


def plot(rows, out):
    plt = pyplot()
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for scheme in SCHEMES:
        mine = sorted((r["particles"], r["wall_s"], r["mean_dt"]) for r in rows if r["scheme"] == scheme)
        if mine:
            n, w, dt = zip(*mine)
            a.loglog(n, w, "o-", label=f"wisp {scheme}")
            b.loglog(n, dt, "o-", label=f"wisp {scheme}")
    n = sorted(PAPER.values())
    a.loglog([p[0] for p in n], [p[1] for p in n], "k--", label="paper ISPH")
    a.loglog([p[0] for p in n], [p[2] for p in n], "k:", label="paper WCSPH")
    b.loglog([p[0] for p in n], [p[3] for p in n], "k--", label="paper ISPH")
    b.loglog([p[0] for p in n], [p[4] for p in n], "k:", label="paper WCSPH")
    a.set(xlabel="fluid particles", ylabel="CPU (wall) time, s", title="cost (paper: Core2 Duo T7500)")
    b.set(xlabel="fluid particles", ylabel="mean dt, s", title="mean time step")
    a.legend(fontsize=7)
    b.legend(fontsize=7)
    return save_figure(fig, out, "table1_cost")


def defaults_gain(by_scheme):
    """The paper-settings WCSPH row's wall time over the engine's defaults' (None unless both completed)."""
    paper, ours = by_scheme.get("wcsph"), by_scheme.get("wcsph-defaults")
    if not paper or not ours or paper["status"] != "completed" or ours["status"] != "completed":
        return None
    return paper["wall_s"] / ours["wall_s"]


def report(rows, out, t_end, quick):
    total = sum(r["wall_s"] for r in rows)
    lines = ["# The paper's Table 1" + (" (--quick: two resolutions, 0.3 s)" if quick else ""), "",
             f"Case A, {t_end:g} s of flow; every number comes from the runs in `runs/` made or read by this "
             "invocation of `perf/table1.py` (`results.csv`), beside the paper's (3.2 s on a Core2 Duo T7500). "
             "Wall times on the threads of the CSV's `threads` column.", ""]
    incomplete = [r for r in rows if r["status"] != "completed"]
    for r in incomplete:
        lines.append(f"- **{r['scheme']} at dr0 = {r['dr0']} did not complete**: {r['status']} at t = {fmt(r['t_reached'])} s "
                     "(its row times a shorter run).")
    if incomplete:
        lines.append("")
    body = []
    for dr0 in sorted({r["dr0"] for r in rows}, reverse=True):
        by = {r["scheme"]: r for r in rows if r["dr0"] == dr0}
        p = PAPER.get(dr0, (None,) * 5)
        isph, wcsph = by.get("isph"), by.get("wcsph")
        ratio = wcsph["wall_s"] / isph["wall_s"] if isph and wcsph else None
        body.append([dr0, (isph or wcsph)["particles"], p[0], isph and isph["wall_s"], wcsph and wcsph["wall_s"], ratio,
                     p[1], p[2], p[2] / p[1] if p[1] else None, isph and isph["mean_dt"], wcsph and wcsph["mean_dt"],
                     p[3], p[4], by.get("isph-boomeramg", {}).get("wall_s"), by.get("isph-eigen", {}).get("wall_s"),
                     by.get("wcsph-defaults", {}).get("wall_s"), defaults_gain(by)])
    lines.append(table(["dr0 (m)", "particles", "paper", "ISPH s", "WCSPH s", "WCSPH / ISPH", "paper ISPH s",
                        "paper WCSPH s", "paper ratio", "ISPH mean dt", "WCSPH mean dt", "paper ISPH dt",
                        "paper WCSPH dt", "ISPH BoomerAMG s", "ISPH Eigen s", "WCSPH defaults s",
                        "WCSPH paper / defaults"], body))
    lines += ["", "Fitted exponent of cost against particles (least squares, log-log):", ""]
    exps = {}
    for scheme in SCHEMES:
        mine = [r for r in rows if r["scheme"] == scheme and r["status"] == "completed"]
        exps[scheme] = observed_order([r["particles"] for r in mine], [r["wall_s"] for r in mine])
        paper = PAPER_EXPONENT.get(scheme)
        lines.append(f"- {scheme}: {fmt(exps[scheme], 3)}" + (f" (paper {paper})" if paper else ""))
    amg = exps.get("isph-boomeramg")
    gains = [g for g in (defaults_gain({r["scheme"]: r for r in rows if r["dr0"] == d}) for d in {r["dr0"] for r in rows})
             if g is not None]
    lines += ["", "Goals:", "",
              f"- whole table under 15 minutes: {total / 60:.1f} minutes, " + ("met" if total < 900 else "**missed**"),
              "- ISPH with BoomerAMG no faster than n^1.55: " +
              (f"{amg:.2f}, " + ("met" if amg <= 1.55 else "**missed**") if amg is not None else "not measured"),
              "- every WCSPH row at least 3 times faster by the engine's defaults: " +
              (f"{min(gains):.2f} to {max(gains):.2f} times, " + ("met" if min(gains) >= 3 else "**missed**")
               if gains else "not measured"),
              "", "![cost](table1_cost.png)"]
    if quick:
        lines += ["", "(--quick runs are too short and too coarse for the goals to mean anything.)"]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    args = arguments(__doc__).parse_args()
    t_end = 0.3 if args.quick else 3.2
    dr0s = [0.012, 0.01] if args.quick else sorted(PAPER, reverse=True)
    runner = Runner(args, "table1", len(dr0s) * len(SCHEMES))
    rows = []
    for dr0 in dr0s:
        for scheme, sets in SCHEMES.items():
            result = runner.run(f"caseA_{scheme}_{dr0:g}", CASE_FILE.get(scheme, "dambreak_wet.toml"),
                                sets + [f"domain.dr0={dr0!r}", f"time.t_end={t_end}", "output.every=0"])
            row = {"scheme": scheme, "dr0": dr0, "options": " ".join(sets), "threads": args.threads}
            row.update(run_columns(result))
            rows.append(row)
    write_csv(os.path.join(args.out, "results.csv"), rows)
    plot(rows, args.out)
    report(rows, args.out, t_end, args.quick)
    print(f"table1: {len(rows)} runs, {sum(r['wall_s'] for r in rows) / 60:.1f} min of runs; "
          f"{os.path.join(args.out, 'report.md')}")


if __name__ == "__main__":
    main()
