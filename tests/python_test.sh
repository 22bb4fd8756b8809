#!/usr/bin/env bash
# The Python reader and the plotting script on a short run, with Debian's python3.
set -eu
wisp=$1
src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$wisp" run "$src/cases/dambreak_wet.toml" --set domain.dr0=0.01 --set time.t_end=0.04 --set output.every=0.02 \
    --out "$dir/short.h5" --quiet > /dev/null
/usr/bin/python3 - "$src" "$dir/short.h5" <<'PY'
import sys
sys.path.insert(0, sys.argv[1] + "/io/python")
from wisp_reader import Result, FLUID
r = Result(sys.argv[2])
assert r.scheme == "wcsph", r.scheme
assert list(r.times) == [0.0, 0.02, 0.04], r.times
f = r.frame_at(0.04)
assert (f["id"] == range(len(f["id"]))).all()
assert (f["kind"] == FLUID).sum() == 820
t, p = r.probe("floor_x0.4")
assert len(t) == len(r.series["t"]) + 1 and p.max() > 0
assert r.summary["status"] == "completed"
print("reader ok")
PY
/usr/bin/python3 "$src/perf/plot_result.py" "$dir/short.h5" --times 0 0.04 --outdir "$dir/png" > "$dir/list.txt"
[ "$(grep -c png "$dir/list.txt")" -eq 4 ] || { echo "expected 4 PNGs:"; cat "$dir/list.txt"; exit 1; }
for f in $(cat "$dir/list.txt"); do [ -s "$f" ] || { echo "empty $f"; exit 1; }; done
# The run-time-against-error study on its coarsest setting: one row per scheme.
/usr/bin/python3 "$src/perf/study_front.py" --wisp "$wisp" --n 12 --schemes wcsph,isph-dv > "$dir/study.txt"
[ "$(grep -c '^wcsph \|^isph-dv ' "$dir/study.txt")" -eq 2 ] || { echo "study rows missing:"; cat "$dir/study.txt"; exit 1; }
echo "python: reader, plots and study ok"
