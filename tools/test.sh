#!/usr/bin/env bash
# Set up, build and run every test: Release, then AddressSanitizer + UBSan (build/asan), then
# the libFuzzer targets for a bounded time (clang, build/fuzz): the SBRT-GML reader 60 s, the
# AGS, borehole CSV and BRO XML readers and the map-algebra script parser 10 s each.
# Exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/setup-deps.sh
jobs="$(nproc)"
echo "== Release build and tests"
cmake --preset release
cmake --build --preset release -j"$jobs"
ctest --preset release -j"$jobs"
echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
cmake --preset asan
cmake --build --preset asan -j"$jobs"
ctest --preset asan -j"$jobs"
echo "== libFuzzer on the SBRT-GML (60 s), AGS, CSV and BRO XML (10 s each) readers (clang, ASan + UBSan)"
cmake --preset fuzz
cmake --build --preset fuzz -j"$jobs" --target gml_reader_fuzz ags_reader_fuzz csv_reader_fuzz \
  bro_reader_fuzz script_parser_fuzz
ctest --preset fuzz -R "_fuzz_[0-9]+s$"
