#!/usr/bin/env bash
# Strata's interpolators against gdal_grid (gdal-bin) on the same points and grid: run times,
# errors against a known truth, leave-one-out errors per horizon and crossing horizons, side
# by side. Usage: bench/gdal_grid_compare.sh [BUILD_DIR]  (default build/release; the
# bench_interpolation target is built there if missing). Results go to out/bench/gdal_compare.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
command -v gdal_grid >/dev/null || { echo "gdal_grid not found: install gdal-bin" >&2; exit 1; }
command -v python3 >/dev/null || { echo "python3 not found" >&2; exit 1; }
bin="$build/bench/bench_interpolation"
if [[ ! -x "$bin" ]]; then
  cmake --build "$build" --target bench_interpolation -j"$(nproc)"
fi
out="$root/out/bench/gdal_compare"
rm -rf "$out"
mkdir -p "$out"
"$bin" --export "$out"
python3 "$root/bench/gdal_grid_compare.py" "$out" | tee "$out/report.txt"
