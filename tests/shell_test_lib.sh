# Shared by the shell tests (cli, restart, kill, soak, bench_smoke), which source it as
#   source "$(dirname "$0")/shell_test_lib.sh" "$@"     # WISP SOURCE_DIR SCRATCH_DIR
# It sets wisp, src and py, works in a fresh folder under SCRATCH_DIR (removed at exit),
# and gives fail, expect, same_results and finish.
set -u
wisp=$1
src=$2
dir=$(mktemp -d -p "$3")
trap 'rm -rf "$dir"' EXIT
cd "$dir"
py=/usr/bin/python3
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect() {   # expect STATUS PATTERN-IN-OUTPUT -- ARGS...
    local want=$1 pattern=$2; shift 3
    "$wisp" "$@" >out.txt 2>err.txt
    local got=$?
    [ "$got" -eq "$want" ] || fail "wisp $* exited $got, expected $want: $(cat err.txt)"
    grep -q -- "$pattern" out.txt err.txt || fail "wisp $*: output lacks '$pattern': $(cat out.txt err.txt)"
    # Bad input (exit 2) is one line, "wisp: error: ...", beside any notes about the case's keys.
    if [ "$want" -eq 2 ]; then
        [ "$(grep -vc '^wisp: note: ' err.txt)" -eq 1 ] && grep -q '^wisp: error: ' err.txt ||
            fail "wisp $*: a bad-input error should be one line 'wisp: error: ...': $(cat err.txt)"
    fi
}

# same_results A.h5 B.h5: every frame, series column (but wall time) and probe equal bit for bit.
same_results() {
    $py - "$1" "$2" <<'PY' || fail "$1 and $2 differ"
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
assert list(a["frames"]) == list(b["frames"]), (list(a["frames"]), list(b["frames"]))
for k in a["frames"]:
    fa, fb = a["frames"][k], b["frames"][k]
    assert fa.attrs["t"] == fb.attrs["t"] and fa.attrs["step"] == fb.attrs["step"], k
    for f in fa:
        assert np.array_equal(fa[f][()], fb[f][()]), (k, f)
for c in a["series"]:
    if c != "step_wall_s":
        assert np.array_equal(a["series"][c][()], b["series"][c][()]), c
for p in a["probes"]:
    for c in ("t", "value"):
        assert np.array_equal(a["probes"][p][c][()], b["probes"][p][c][()]), (p, c)
print(sys.argv[1], "==", sys.argv[2], ":", len(a["frames"]), "frames,", len(a["series/t"]), "steps")
PY
}

finish() {   # finish NAME: the verdict, and the number of failures as the exit status
    [ "$failures" -eq 0 ] && echo "$1: all checks passed"
    exit "$failures"
}
