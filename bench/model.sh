#!/usr/bin/env bash
# Benchmark of the model pipeline: `eigengait model build` over the whole data set (the bar is
# under 10 s on the project's 2-core machine), beside a baseline that only reads the raw files,
# and the native load time of the model (Model::from_bytes).
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data/cmu}
if [ ! -d "$data" ]; then
  echo "SKIPPED: $data is absent, nothing to build from"
  exit 0
fi
cargo build --quiet --release --manifest-path rust/Cargo.toml --bin eigengait
cargo build --quiet --release --manifest-path rust/Cargo.toml -p eigengait-core --example model_load
bin=rust/target/release/eigengait
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
# Seconds between two `now` stamps (awk, not bc: bc is not on every machine).
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
t0=$(now); cat "$data"/*.bvh "$data"/asfamc/*.amc "$data"/asfamc/*.asf > /dev/null; t1=$(now)
"$bin" model build --data "$data" --out "$tmp/model.egm" > "$tmp/build.log" 2>&1; t2=$(now)
"$bin" model build --data "$data" --out "$tmp/model2.egm" > /dev/null 2>&1; t3=$(now)
echo "baseline, reading every raw file once: $(secs "$t0" "$t1") s"
echo "eigengait model build (run 1): $(secs "$t1" "$t2") s"
echo "eigengait model build (run 2): $(secs "$t2" "$t3") s"
tail -n 2 "$tmp/build.log"
# The frequency-domain kinds the app ships, timed the same way (docs/figures-model.md).
t4=$(now); "$bin" model build --data "$data" --out "$tmp/f.egm" --features fourier --harmonics 8 > /dev/null 2>&1; t5=$(now)
"$bin" model build --data "$data" --out "$tmp/w.egm" --features wavelet --levels 5 > /dev/null 2>&1; t6=$(now)
echo "eigengait model build --features fourier --harmonics 8: $(secs "$t4" "$t5") s, $(wc -c < "$tmp/f.egm") bytes"
echo "eigengait model build --features wavelet --levels 5: $(secs "$t5" "$t6") s, $(wc -c < "$tmp/w.egm") bytes"
cmp -s "$tmp/model.egm" "$tmp/model2.egm" && echo "both builds byte-identical" || echo "WARNING: the two builds differ"
rust/target/release/examples/model_load "$tmp/model.egm"
