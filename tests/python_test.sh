#!/usr/bin/env bash
# The Python reader (as a module and as a command), the plots, the XDMF through meshio and the
# study script, on short runs, with Debian's python3. Writes only under SCRATCH.
set -eu
wisp=$1
src=$2
dir=$(mktemp -d -p "$3")
trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3
export PYTHONPATH="$src/io/python"
"$wisp" run "$src/cases/dambreak_wet.toml" --set domain.dr0=0.01 --set time.t_end=0.04 --set output.every=0.02 \
    --out "$dir/short.h5" --quiet > /dev/null
$py - "$dir/short.h5" <<'PY'
import sys
from wisp_reader import Result, FLUID
from wisp_reader.shallow_water import stoker, DamBreak
r = Result(sys.argv[1])
assert r.scheme == "wcsph", r.scheme
assert list(r.times) == [0.0, 0.02, 0.04], r.times
f = r.frame_at(0.04)
assert (f["id"] == range(len(f["id"]))).all()
assert (f["kind"] == FLUID).sum() == 820
t, p = r.probe("floor_x0.4")
assert len(t) == len(r.series["t"]) + 1 and p.max() > 0
assert r.summary["status"] == "completed"
# Stoker's wet-bed state for case A's column (the values of the shallow-water literature).
h_m, u_m, c_m, S = stoker(0.25, 0.02)
assert abs(h_m - 0.091545) < 1e-6 and abs(u_m - 1.236776) < 1e-6 and abs(S - 1.582510) < 1e-6, (h_m, u_m, S)
dam = DamBreak.of(r.case_toml)
assert (dam.a, dam.h0, dam.h1, dam.dry) == (0.28, 0.25, 0.02, False)
print("reader ok")
PY
# The command: a summary, and CSV exports equal to the frame and the probe.
$py -m wisp_reader "$dir/short.h5" | grep -q "^frames:    3 (t = 0 .. 0.04 s)" || { echo "wisp-read summary wrong"; exit 1; }
$py -m wisp_reader "$dir/short.h5" --frame -1 --csv "$dir/frame.csv"
$py -m wisp_reader "$dir/short.h5" --probe front --csv "$dir/front.csv"
$py - "$dir" <<'PY'
import sys
import numpy as np
from wisp_reader import Result
d = sys.argv[1]
r = Result(d + "/short.h5")
frame = np.genfromtxt(d + "/frame.csv", delimiter=",", names=True)
last = r.frame(-1)
assert np.array_equal(frame["x"], last["x"]) and np.array_equal(frame["p"], last["p"]) and np.array_equal(frame["id"], last["id"])
front = np.loadtxt(d + "/front.csv", delimiter=",", skiprows=1)
assert np.array_equal(front[:, 1], r.probe("front")[1])
print("wisp-read exports ok")
PY
# A user's mistake is one line and exit 2, no traceback.
if $py -m wisp_reader "$dir/none.h5" 2> "$dir/err.txt"; then echo "missing file accepted"; exit 1; fi
[ "$(wc -l < "$dir/err.txt")" -eq 1 ] && grep -q "none.h5: no such file" "$dir/err.txt" || { cat "$dir/err.txt"; exit 1; }
# Wet bed: particles at two times, the floor probe, the bore against Stoker (no dry-bed front).
mkdir "$dir/png"
$py "$src/perf/plot_result.py" "$dir/short.h5" --times 0 0.04 --outdir "$dir/png" > "$dir/list.txt"
[ "$(grep -c png "$dir/list.txt")" -eq 4 ] && grep -q "short_bore.png" "$dir/list.txt" && ! grep -q front "$dir/list.txt" \
    || { echo "expected 4 PNGs, the bore's among them:"; cat "$dir/list.txt"; exit 1; }
for f in $(cat "$dir/list.txt"); do [ -s "$f" ] || { echo "empty $f"; exit 1; }; done
if $py "$src/perf/plot_result.py" "$dir/short.h5" --outdir "$dir/nowhere" 2> "$dir/err.txt"; then exit 1; fi
[ "$(wc -l < "$dir/err.txt")" -eq 1 ] || { cat "$dir/err.txt"; exit 1; }
# One frame, and every frame as a movie: a GIF of the run's 3 frames (an MP4 where ffmpeg is
# installed), each picture showing particles (not one colour), and the errors one line.
$py "$src/perf/plot_result.py" "$dir/short.h5" --frame -1 "$dir/last.png" | grep -q "last.png" || { echo "no --frame PNG"; exit 1; }
$py "$src/perf/plot_result.py" --movie "$dir/short.h5" "$dir/run.gif" --field speed 2> "$dir/progress.txt" > /dev/null
grep -q "run.gif: frame 3 of 3" "$dir/progress.txt" || { echo "no progress line:"; cat "$dir/progress.txt"; exit 1; }
if command -v ffmpeg > /dev/null; then
    $py "$src/perf/plot_result.py" --movie "$dir/short.h5" "$dir/run.mp4" 2> /dev/null | grep -q run.mp4 || { echo "no MP4"; exit 1; }
    [ -s "$dir/run.mp4" ] || { echo "empty MP4"; exit 1; }
else
    echo "python: ffmpeg is not installed: the MP4 movie is not tried (apt-get install ffmpeg)"
fi
$py - "$dir/last.png" "$dir/run.gif" <<'PY'
import sys
import numpy as np
from PIL import Image
png = np.asarray(Image.open(sys.argv[1]).convert("RGB")).reshape(-1, 3)
gif = Image.open(sys.argv[2])
assert gif.n_frames == 3, gif.n_frames
colours = len(np.unique(png, axis=0))
assert colours > 50, f"the frame has {colours} colours: no particles drawn"
print(f"frame and movie ok: {colours} colours, {gif.n_frames} movie frames")
PY
if $py "$src/perf/plot_result.py" --movie "$dir/short.h5" "$dir/run.avi" 2> "$dir/err.txt"; then exit 1; fi
[ "$(wc -l < "$dir/err.txt")" -eq 1 ] && grep -q "a movie is .gif or .mp4" "$dir/err.txt" || { cat "$dir/err.txt"; exit 1; }
# The slabs of the halo design on the run's frames (perf/imbalance.py): one row a rank count.
$py "$src/perf/imbalance.py" "$dir/short.h5" --ranks 2,4 > "$dir/slabs.txt"
[ "$(grep -cE '^ +[24] +[0-9.]+ +[0-9.]+ ' "$dir/slabs.txt")" -eq 2 ] || { echo "imbalance rows missing:"; cat "$dir/slabs.txt"; exit 1; }
# Dry bed: the front against Ritter and the experiments.
"$wisp" run "$src/cases/dambreak_box.toml" --set domain.dr0=0.01 --set time.t_end=0.02 --out "$dir/dry.h5" --quiet > /dev/null
$py "$src/perf/plot_result.py" "$dir/dry.h5" --times 0.02 --outdir "$dir/png" | grep -q "dry_front_front.png" \
    || { echo "no front plot for the dry bed"; exit 1; }
# ParaView's file, through an independent reader.
$py "$src/tests/xdmf_check.py" "$dir/short.xdmf" "$dir/short.h5"
# The run-time-against-error study on its coarsest setting: one row per scheme.
$py "$src/perf/study_front.py" --wisp "$wisp" --n 12 --schemes wcsph,isph-dv --keep "$dir/study" > "$dir/study.txt"
[ "$(grep -c '^wcsph \|^isph-dv ' "$dir/study.txt")" -eq 2 ] || { echo "study rows missing:"; cat "$dir/study.txt"; exit 1; }
# Its --compare: the same run again with one key more, the fronts' difference a row.
$py "$src/perf/study_front.py" --wisp "$wisp" --n 12 --schemes wcsph --compare time.courant=0.3 --keep "$dir/study" > "$dir/compare.txt"
[ "$(grep -c '^wcsph ' "$dir/compare.txt")" -eq 2 ] && grep -q "^# with --set time.courant=0.3" "$dir/compare.txt" \
    || { echo "study --compare rows missing:"; cat "$dir/compare.txt"; exit 1; }
echo "python: reader, command, plots, xdmf and study ok"
