#!/usr/bin/env bash
# Build the benchmarks (Release) and run them; JSON results go to out/bench/*.json.
# Pass a Google Benchmark filter as the first argument to run a subset, e.g. 'A|B'.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/setup-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target bench_build bench_sample bench_files bench_gml bench_interpolation bench_algebra bench_calc bench_stack_builder bench_render bench_quadstack
out="$root/out/bench"
mkdir -p "$out"
filter="${1:-.}"
for b in build sample files gml interpolation algebra calc stack_builder render quadstack; do
  echo "== bench_$b"
  "$root/build/release/bench/bench_$b" --benchmark_filter="$filter" \
    --benchmark_out="$out/$b.json" --benchmark_out_format=json
done
echo "JSON results in $out"
