"""What the four study commands (run_vs_error, table1, figures, stability) share: their
options, a resumable run of wisp with a progress line, the CSV of results, observed orders
and the Markdown report. Each command writes into --out DIR: runs/*.h5 (every result file it
ran), results.csv, *.png and report.md. A run whose result file is complete (it has its
/summary) is not run again, so a study that was stopped resumes where it was."""
import argparse
import csv
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "io", "python"))
from wisp_reader import ReadError, Result  # noqa: E402


def arguments(description):
    """--out DIR (required), --quick, --wisp, --threads."""
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="folder for the runs, the CSV, the plots and the report (created)")
    ap.add_argument("--quick", action="store_true", help="a small, coarse corner of the study (a few minutes)")
    ap.add_argument("--wisp", default=os.path.join(ROOT, "build", "wisp"), help="the wisp executable")
    ap.add_argument("--threads", type=int, default=2)
    return ap


class Runner:
    """Runs wisp cases into DIR/runs, skipping those already complete, with a progress line."""

    def __init__(self, args, command, total):
        if not os.access(args.wisp, os.X_OK):
            raise SystemExit(f"{command}: {args.wisp}: no wisp executable there (build it, or pass --wisp)")
        self.wisp, self.threads, self.command, self.total = args.wisp, args.threads, command, total
        self.runs = os.path.join(args.out, "runs")
        os.makedirs(self.runs, exist_ok=True)
        self.started, self.count = time.time(), 0

    def run(self, name, case, sets):
        """The Result of cases/CASE with --set SETS, as DIR/runs/NAME.h5. A run that fails (exit 1:
        diverged) is a result too: its summary says when and why. Bad input (exit 2) stops the study."""
        self.count += 1
        path = os.path.join(self.runs, name + ".h5")
        if complete(path):
            self.progress(name, "done before, kept")
            return Result(path)
        self.progress(name, "running")
        cmd = [self.wisp, "run", os.path.join(ROOT, "cases", case), "--out", path, "--threads", str(self.threads), "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode not in (0, 1) or not complete(path):
            raise SystemExit(f"{self.command}: {' '.join(cmd)} failed (exit {done.returncode}):\n{done.stderr.strip()}")
        return Result(path)

    def progress(self, name, what):
        elapsed = time.time() - self.started
        print(f"{self.command}: [{self.count}/{self.total}] {name}: {what} ({elapsed / 60:.1f} min elapsed)",
              file=sys.stderr, flush=True)


def complete(path):
    try:
        return os.path.isfile(path) and "status" in Result(path).summary
    except (ReadError, OSError, KeyError):
        return False


def run_columns(result):
    """The columns every study row has, from the run's /summary."""
    s = result.summary
    return {"status": s["status"], "t_reached": s["t"], "particles": int(s["particles"]), "steps": int(s["steps"]),
            "mean_dt": s["mean_dt"], "wall_s": s["wall_s"], "ppe_iters_mean": s["ppe_iters_mean"]}


def short_status(row):
    """'completed', or 'diverged at t = T s' (the full message is in the CSV and the run's /summary)."""
    return "completed" if row["status"] == "completed" else f"stopped at t = {fmt(row['t_reached'])} s"


def write_csv(path, rows):
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})


def observed_order(h, err):
    """Least-squares slope of log(err) against log(h) over the finite, positive errors; None
    with fewer than two."""
    pts = [(math.log(a), math.log(b)) for a, b in zip(h, err) if b is not None and b > 0 and math.isfinite(b)]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else None


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}g}" if isinstance(v, float) else str(v)


def table(header, rows):
    """A Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(fmt(v) for v in row) + " |" for row in rows]
    return "\n".join(lines)


def save_figure(fig, out, name):
    """Writes fig as DIR/NAME.png, closes it, returns the path."""
    path = os.path.join(out, f"{name}.png")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    pyplot().close(fig)
    return path


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
