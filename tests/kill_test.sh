#!/usr/bin/env bash
# Kill safety (docs/design.md "Result files"): a run killed with SIGKILL at three moments
# keeps every frame it completed. For each kill:
#  - `wisp info` reads the file, and the Python reader reads every complete frame;
#  - those frames equal the frames of the same index of a clean run, bit for bit;
#  - `wisp run --restart` continues the killed file to the end, equal to the clean run
#    (frames, series and probes).
source "$(dirname "$0")/shell_test_lib.sh" "$@"
export PYTHONPATH=$src/io/python

run=(run "$src/cases/dambreak_wet.toml" --set domain.dr0=0.01 --set time.t_end=0.6 --set output.every=0.01 --threads 1 --quiet)
"$wisp" "${run[@]}" --out clean.h5 >/dev/null || fail "the clean run"

# Three moments: once the XDMF (rewritten after each frame) lists 2, 4 and 7 frames, that is
# somewhere in the step loop after them, a frame being written or not.
for frames in 2 4 7; do
    moment="$frames frames"
    rm -f killed.h5 killed.xdmf
    "$wisp" "${run[@]}" --out killed.h5 >/dev/null 2>&1 &
    pid=$!
    for _ in $(seq 600); do
        listed=$(grep -c '<Grid Name="0' killed.xdmf 2>/dev/null)
        [ "${listed:-0}" -ge "$frames" ] && break
        sleep 0.05
    done
    kill -KILL "$pid" 2>/dev/null || fail "the run ended before the kill after $moment: make it longer"
    wait "$pid" 2>/dev/null
    "$wisp" info killed.h5 >info.txt 2>&1 || fail "wisp info cannot read the file killed after $moment: $(cat info.txt)"
    $py - killed.h5 clean.h5 <<'EOF' || fail "the frames kept after the kill after $moment"
import sys
import numpy as np
import h5py
import wisp_reader
killed = wisp_reader.Result(sys.argv[1])     # the package users read results with
assert killed.summary == {}, "a killed run has no summary"
with h5py.File(sys.argv[1], "r") as k, h5py.File(sys.argv[2], "r") as c:
    complete = [n for n in sorted(k["frames"]) if "t" in k["frames"][n].attrs]
    assert len(complete) >= 2, f"only {len(complete)} complete frames"
    for n in complete:
        for field in k["frames"][n]:
            assert np.array_equal(k["frames"][n][field][()], c["frames"][n][field][()]), (n, field)
    print(f"{len(complete)} complete frames kept, equal to the clean run's", end="; ")
EOF
    "$wisp" run --restart killed.h5 --threads 1 --quiet >/dev/null || fail "the restart after the kill after $moment"
    # Frames, series and probes; on the same thread count, since the series sums are reduced per thread.
    same_results killed.h5 clean.h5
done
finish kill
