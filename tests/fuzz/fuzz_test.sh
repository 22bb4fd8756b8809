#!/usr/bin/env bash
# Fuzzes the case-file reader for a bounded time, from the project's case files and the
# kept regression inputs. A crash fails the test and leaves its input as crash-* in
# BUILD/fuzz-artifacts/ (copy it into tests/fuzz/regressions/ once fixed).
set -eu
fuzzer=$1 root=$2 build=$3 seconds=$4
corpus=$build/fuzz-corpus artifacts=$build/fuzz-artifacts
mkdir -p "$corpus" "$artifacts"
cp "$root"/cases/*.toml "$root"/tests/fuzz/regressions/* "$corpus"/
exec "$fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
     -artifact_prefix="$artifacts"/ -print_final_stats=1 "$corpus"
