#!/bin/bash
# The benchmark runs and prints the tables perf/README.md reads, on a few steps of case A at
# dr0 = 0.01: the phase table, and the option tables of both schemes (the variants in turns,
# each row a step time and a ratio, the variants' result files removed at the end). Timings
# are not checked: this machine's are noise at this size.
#   bench_smoke_test.sh BENCH SOURCE_DIR SCRATCH_DIR
# (shell_test_lib.sh's `wisp` is the benchmark here.)
source "$(dirname "$0")/shell_test_lib.sh" "$@"
bench=$wisp
export TMPDIR=$dir/tmp   # where the benchmark writes its result files
mkdir -p "$TMPDIR"

out=$("$bench" --dr0 0.01 --threads 1 --steps 5 2>&1) || fail "wisp_bench exited $?: $out"
echo "$out" | grep -qE '^0\.01 +1 +[0-9]+ +[0-9]+ +5 \|' || fail "wisp_bench: no row for dr0 = 0.01: $out"

# option_rows OUTPUT: the variant rows, each ending in a step time, a ratio and the iterations.
option_rows() { echo "$1" | grep -cE '^[a-z].* [0-9]+\.[0-9]{3} +[0-9]+\.[0-9]{3} +[0-9]+\.[0-9]$'; }
for mode in options:18 isph-options:18; do
    flag=${mode%%:*} want=${mode##*:}
    out=$("$bench" --$flag --dr0 0.01 --threads 1 --steps 10 2>&1) || fail "wisp_bench --$flag exited $?: $out"
    echo "$out" | grep -q "20 steps each in 10 turns of 2" || fail "wisp_bench --$flag: not run in turns: $out"
    got=$(option_rows "$out")
    [ "$got" -eq "$want" ] || fail "wisp_bench --$flag: $got variant rows, expected $want: $out"
    echo "$out" | grep -qE '^case as it is +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +1\.000 ' || fail "wisp_bench --$flag: the baseline's ratio is not 1: $out"
    left=$(ls -A "$TMPDIR")
    [ -z "$left" ] || fail "wisp_bench --$flag left files behind: $left"
done

# perf/ranks.py --quick: one small case as 1 rank x 2 threads and 2 ranks x 1 thread, its table.
[ -x "${WISP_EXECUTABLE:-}" ] || fail "WISP_EXECUTABLE (set by CTest) is not the wisp executable"
out=$(/usr/bin/python3 "$src/perf/ranks.py" --quick --wisp "$WISP_EXECUTABLE" 2>&1) || fail "perf/ranks.py --quick exited $?: $out"
[ "$(echo "$out" | grep -cE '^\| WCSPH, dr0 = 0.01 \| [0-9]+ \| (1 x 2|2 x 1) \|')" -eq 2 ] || fail "perf/ranks.py --quick: not two layout rows: $out"

finish "bench smoke"
