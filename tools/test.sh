#!/usr/bin/env bash
# Set up, build and run every test: Release (the tool and its CLI tests), then every test under
# AddressSanitizer + UBSan (build/asan), then
# the libFuzzer targets for a bounded time (clang, build/fuzz): the SBRT-GML reader 60 s, the
# AGS, borehole CSV and BRO XML readers, the map-algebra script parser, the raw-voxel JSON
# sidecar and the stack and voxel NetCDF readers on classic NetCDF 10 s each. (On NetCDF-4 input
# the NetCDF targets find crashes inside libhdf5 within seconds, tests/fuzz/KNOWN.md, so those
# run only through tools/fuzz.sh.)
# Exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/setup-deps.sh
jobs="$(nproc)"
# Release: the library and the tool as users build them (-O2, -Werror), checked end to end by
# the CLI tests; every test runs under the sanitizers below, which catch more than -O2 would,
# and compiling the unit tests twice did not fit CI's time.
echo "== Release build of the library and the tool, CLI tests"
cmake --preset release
cmake --build --preset release -j"$jobs" --target strata cli_tests
ctest --preset release -j"$jobs" -R "^Cli"
echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
cmake --preset asan
cmake --build --preset asan -j"$jobs"
ctest --preset asan -j"$jobs"
echo "== libFuzzer on the SBRT-GML reader (60 s), the AGS, CSV and BRO XML readers, the script parser, the raw sidecar and the classic NetCDF stack and voxel readers (10 s each) (clang, ASan + UBSan)"
cmake --preset fuzz
cmake --build --preset fuzz -j"$jobs" --target gml_reader_fuzz ags_reader_fuzz csv_reader_fuzz \
  bro_reader_fuzz script_parser_fuzz sidecar_reader_fuzz stacknc_classic_reader_fuzz \
  voxelnc_classic_reader_fuzz
ctest --preset fuzz -j"$jobs" -R "^(gml|ags|csv|bro|script|sidecar|stacknc_classic|voxelnc_classic)_fuzz_[0-9]+s$"
