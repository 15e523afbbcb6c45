#!/usr/bin/env bash
# Fuzz one reader for long and keep what it learns: tools/fuzz.sh TARGET MINUTES
#   TARGET: gml, ags, csv, bro, script, stacknc, voxelnc, qsnc, sidecar, stacknc-classic or
#   voxelnc-classic (the *_reader_fuzz / script_parser_fuzz binaries of the fuzz preset, built
#   here if needed; the -classic ones read only classic NetCDF, see tests/fuzz/KNOWN.md).
# Runs from the checked-in seed corpus plus the build tree's working corpus, then merges the
# inputs that add coverage into the checked-in corpus (a set cover of their features,
# -set_cover_merge=1: about half the files -merge=1 keeps), so the short runs of
# tools/test.sh start from them. Crashes are written to build/fuzz/crashes/TARGET/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ $# -ne 2 || ! "$2" =~ ^[0-9]+$ ]]; then
  echo "usage: tools/fuzz.sh TARGET MINUTES (TARGET: gml ags csv bro script stacknc voxelnc qsnc sidecar stacknc-classic voxelnc-classic)" >&2
  exit 2
fi
target="$1" minutes="$2"
case "$target" in
  gml) binary=gml_reader_fuzz seeds=tests/fuzz/corpus dict=tests/fuzz/gml.dict ;;
  script) binary=script_parser_fuzz seeds=tests/fuzz/corpus-script dict=tests/fuzz/script.dict ;;
  bro) binary=bro_reader_fuzz seeds=tests/fuzz/corpus-bro dict=tests/fuzz/bro.dict ;;
  ags|csv|stacknc|voxelnc|qsnc|sidecar|stacknc-classic|voxelnc-classic)
    binary=${target/-/_}_reader_fuzz seeds=tests/fuzz/corpus-$target dict= ;;
  *) echo "tools/fuzz.sh: unknown target '$target'" >&2; exit 2 ;;
esac
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j"$(nproc)" --target "$binary"
exe="build/fuzz/tests/fuzz/$binary"
work="build/fuzz/tests/fuzz/corpus-long-$target"
crashes="build/fuzz/crashes/$target"
mkdir -p "$work" "$crashes"
args=(-max_total_time=$((minutes * 60)) -timeout=10 -rss_limit_mb=2048 -max_len=65536
      -artifact_prefix="$crashes/" -print_final_stats=1)
[[ -n "$dict" ]] && args+=(-dict="$dict")
# libhdf5 / libnetcdf crash on damaged NetCDF-4 files within seconds (tests/fuzz/KNOWN.md):
# for the NetCDF readers keep fuzzing past them (-fork) and keep every crash input in
# $crashes; triage by stack: a Strata frame on top is a bug to fix, a libhdf5/libnetcdf
# frame goes to KNOWN.md.
case "$target" in
  stacknc|voxelnc|qsnc) args+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1) ;;
esac
status=0
"$exe" "${args[@]}" "$work" "$seeds" || status=$?
# A job that crashed left its input file (MemoryFile.hpp: /dev/shm/strata-fuzz-PID.*) behind:
# remove those whose process is gone.
for f in /dev/shm/strata-fuzz-* /tmp/strata-fuzz-*; do
  [[ -e "$f" ]] || continue
  pid="${f##*strata-fuzz-}" pid="${pid%%.*}"
  if [[ "$pid" =~ ^[0-9]+$ ]] && ! kill -0 "$pid" 2>/dev/null; then rm -f "$f"; fi
done
# Keep a minimal set that covers everything seen: merge the new inputs into the seeds.
"$exe" -set_cover_merge=1 -max_len=65536 -timeout=10 -rss_limit_mb=2048 "$seeds" "$work"
echo "tools/fuzz.sh: $target: corpus $(ls "$seeds" | wc -l) files in $seeds; crashes in $crashes"
exit "$status"
