#!/usr/bin/env bash
# Where generation time goes (docs/figures-ga.md, profile): 100,000 accepted, GA and direct,
# one thread. A sampling profile (perf, dwarf call chains) of rust/core/examples/generate_loop
# sorted into phases by bench/profile.py, scaled by the median CPU time of RUNS plain runs.
# BASELINE=path/to/an/older/generate_loop prints its column beside (build it the same way).
# Needs Linux perf; without it, says so and prints the plain timings only.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-7}
MODEL=public/models/gait.egm
CARGO_PROFILE_RELEASE_DEBUG=line-tables-only CARGO_TARGET_DIR=rust/target/profile \
  cargo build --quiet --release --manifest-path rust/Cargo.toml -p eigengait-core --example generate_loop
NEW=rust/target/profile/release/examples/generate_loop
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median_cpu() { "$1" "$MODEL" "$2" 100000 "$RUNS" | awk '{print $2}' | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
spread_cpu() { "$1" "$MODEL" "$2" 100000 "$RUNS" | awk '{print $2}' | sort -n | awk '{a[NR]=$1} END {printf "%s-%s", a[1], a[NR]}'; }
profile() { # binary method ms -> phase lines
  if command -v perf >/dev/null && perf record -q -F 4000 --call-graph dwarf,8192 -o "$tmp/p.data" \
    "$1" "$MODEL" "$2" 100000 4 >/dev/null 2>&1; then
    perf script -i "$tmp/p.data" -F ip,sym 2>/dev/null | python3 bench/profile.py "$3"
  else
    echo "perf: not available here, phases skipped"
  fi
}
echo "Generation profile: 100,000 accepted, one thread, CPU ms per run (median of $RUNS; load average $(cut -d' ' -f1 /proc/loadavg))"
for method in ga direct; do
  ms=$(median_cpu "$NEW" "$method")
  echo "== $method: now $ms ms (range $(spread_cpu "$NEW" "$method"))"
  profile "$NEW" "$method" "$ms" > "$tmp/new"
  if [ -n "${BASELINE:-}" ]; then
    bms=$(median_cpu "$BASELINE" "$method")
    echo "   baseline $bms ms (range $(spread_cpu "$BASELINE" "$method"))"
    profile "$BASELINE" "$method" "$bms" > "$tmp/old"
    printf '%-16s %18s %18s\n' phase "baseline ms (share)" "now ms (share)"
    paste "$tmp/old" "$tmp/new" | awk -F'\t' '$1 != "samples" {printf "%-16s %10.2f (%4.1f%%) %10.2f (%4.1f%%)\n", $1, $3, 100*$2, $6, 100*$5}'
  else
    awk -F'\t' '$1 != "samples" {printf "%-16s %8.2f ms (%4.1f%%)\n", $1, $3, 100*$2}' "$tmp/new"
  fi
done
