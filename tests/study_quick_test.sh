#!/usr/bin/env bash
# The study commands' --quick runs (the stability map's two grids): each writes its runs, a complete CSV with finite
# numbers, its plots and its report; a second invocation resumes (runs nothing again).
set -eu
wisp=$1
src=$2
dir=$(mktemp -d -p "$3")
trap 'rm -rf "$dir"' EXIT
for spec in run_vs_error "run_vs_error --combinations" stability "stability --grid defaults"; do
  read -r study extra <<< "$spec"
  out="$dir/${spec// /_}"
  # shellcheck disable=SC2086
  "$src/perf/$study.py" --out "$out" --quick --wisp "$wisp" $extra > "$out.log" 2> "$out.progress"
  grep -q "running" "$out.progress" || { echo "$study: no progress line"; exit 1; }
  [ -s "$out/report.md" ] && [ -s "$out/results.csv" ] || { echo "$study: report or CSV missing"; exit 1; }
  /usr/bin/python3 - "$out" "$study" <<'PY'
import csv, glob, math, os, sys
out, study = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
runs = glob.glob(os.path.join(out, "runs", "*.h5"))
assert rows and len(rows) == len(runs), (len(rows), len(runs))
for r in rows:
    assert r["status"], r
    for k in ("wall_s", "mean_dt", "steps", "particles"):
        assert math.isfinite(float(r[k])), (r["name"], k, r[k])
    if r["status"] == "completed":   # every error of a completed run is a finite number
        for k, v in r.items():
            if k not in ("name", "case", "scheme", "options", "axis", "status", "viscosity", "stabiliser", "class",
                         "tensile", "when", "setting", "group", "class_tolerant", "when_tolerant", "kernel",
                         "option") and v != "":
                assert math.isfinite(float(v)), (r["name"], k, v)
pngs = glob.glob(os.path.join(out, "*.png"))
report = open(os.path.join(out, "report.md")).read()
for p in pngs:
    assert os.path.getsize(p) > 0 and os.path.basename(p) in report, p
assert len(pngs) >= 2, pngs
print(f"{study}: {len(rows)} runs, {len(pngs)} plots, report ok")
PY
  # Resume: a second invocation finds every run complete and runs none.
  # shellcheck disable=SC2086
  "$src/perf/$study.py" --out "$out" --quick --wisp "$wisp" $extra > /dev/null 2> "$out.again"
  if grep -q ": running" "$out.again"; then echo "$study: resume ran again"; exit 1; fi
done
echo "study --quick ok"
