#!/usr/bin/env bash
# The main job: set up, build Release, convert the bundled sample and show what came out.
# Outputs go to out/demo/ (override with STRATA_DEMO_OUT).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash tools/setup-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target strata -j"$(nproc)"
strata="$root/build/release/tools/strata/strata"
out="${STRATA_DEMO_OUT:-$root/out/demo}"
mkdir -p "$out"

echo
echo "== strata convert: 40 borehole logs -> layer-cake model (auto: per horizon the interpolator"
echo "   and method with the lowest leave-one-out error; nested_rmse_m is that error with the"
echo "   choice itself cross-validated), against kriging and IDW alone"
"$strata" convert samples/boreholes/collars.csv "$out/boreholes_stacks.nc" \
  --intervals samples/boreholes/intervals.csv --cell 100 --interp auto --interp kriging --interp idw \
  --report --report-json "$out/boreholes_loocv.json"
"$strata" convert "$out/boreholes_stacks.nc" "$out/boreholes.gml"
"$strata" validate "$out/boreholes.gml"
"$strata" info "$out/boreholes_stacks.nc"
echo
echo "== strata convert: GeoTOP-style voxel NetCDF -> SBRT stack NetCDF"
"$strata" convert samples/geotop_sample.nc "$out/sample_stacks.nc" --legend samples/geotop_lithoklasse.csv
echo
echo "== strata info"
"$strata" info "$out/sample_stacks.nc"
"$strata" info "$out/sample_stacks.nc" --json > "$out/sample_info.json"
echo
echo "== strata sample (points of samples/points.csv)"
"$strata" sample "$out/sample_stacks.nc" --points samples/points.csv --out "$out/sample_points.csv"
cat "$out/sample_points.csv"
echo
echo "== strata convert: stacks -> SBRT-GML (compact encoding) and offline validation"
"$strata" convert "$out/sample_stacks.nc" "$out/sample.gml"
"$strata" validate "$out/sample.gml"
echo
echo "== strata convert: stacks -> VTK unstructured grid for ParaView"
"$strata" convert "$out/sample_stacks.nc" "$out/sample.vtu"
echo
echo "== strata convert: stacks -> dense voxel NetCDF (for tools that want voxels)"
"$strata" convert "$out/sample_stacks.nc" "$out/sample_voxels.nc"
echo
echo "== strata quadstack build: the sample as a QuadStack (thesis chapter 5: gstacks in a quadtree,"
echo "   shared intervals stored once, compressed heightfields), lossless; then info on the file"
"$strata" quadstack build "$out/sample_stacks.nc" "$out/sample.qs.nc"
"$strata" info "$out/sample.qs.nc" | tail -n 6
echo
echo "== strata calc: map algebra on the sample (samples/calc/subset.sma: section, slice, clip,"
echo "   horizon maps)"
"$strata" calc samples/calc/subset.sma --set out="$out/calc"
echo
echo "== strata render: preview images of the sample (OpenGL through OSMesa, heights x 30); the"
echo "   second cut by a vertical west-east section through the middle, the anthropogenic"
echo "   layer hidden"
"$strata" render "$out/sample_stacks.nc" "$out/sample_render.png" --z-scale 30
"$strata" render "$out/sample_stacks.nc" "$out/sample_render_section.png" --z-scale 30 \
  --section-line 106000,489000,98000,489000 --hide antropogeen
echo "   and the QuadStack ray cast as it is (thesis 7.3: quadtree, intervals, compressed"
echo "   heightfields decoded in the shader): the same image as the first"
"$strata" render "$out/sample.qs.nc" "$out/sample_qs_render.png" --z-scale 30
echo
echo "Outputs in $out:"
ls -l "$out" "$out/calc"
