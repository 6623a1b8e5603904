#!/bin/sh
# Whole-process figures for BENCHMARKS.md: wall time and peak RSS of `resonance solve
# --json` and `resonance lesson 9 --print`, against `true` as a baseline, in the same run.
# Wall time from date +%s%N around each run; peak RSS from /usr/bin/time -v (GNU time). Not run by CI or by `cargo test`.
#
#   sh benches/process.sh            # builds --release first, 20 runs each
#   RUNS=50 sh benches/process.sh
set -eu
RUNS=${RUNS:-20}
TARGET=${CARGO_TARGET_DIR:-target}
cargo build --release --quiet
BIN="$TARGET/release/resonance"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
[ -x "$BIN" ] || { echo "no binary at $BIN" >&2; exit 1; }

# measure NAME CMD...: median wall ms and median max RSS kB over $RUNS runs.
measure() {
    name=$1; shift
    walls=""; rsss=""
    i=0
    while [ "$i" -lt "$RUNS" ]; do
        t0=$(date +%s%N)
        "$@" >/dev/null 2>&1 || true
        t1=$(date +%s%N)
        wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", (b - a) / 1e6}')
        # GNU time's wall clock has 10 ms steps; it is used for the peak RSS only.
        /usr/bin/time -v -o "$tmp" "$@" >/dev/null 2>&1 || true
        rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$tmp")
        walls="$walls $wall"; rsss="$rsss $rss"
        i=$((i + 1))
    done
    med() { printf '%s\n' $1 | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
    printf '%-34s wall %8s ms   peak RSS %7s kB   (median of %s)\n' \
        "$name" "$(med "$walls")" "$(med "$rsss")" "$RUNS"
}

measure "/bin/true (baseline)" /bin/true
measure "resonance solve --json" "$BIN" solve --json
measure "resonance lesson 9 --print" "$BIN" lesson 9 --print
