#pragma once
/// @file MaterialPng.hpp
/// @brief Categorical rasters (horizontal slices, vertical sections) as report-ready PNG
/// images: material colours, a frame with labelled axes, a title and a legend.

#include "strata/core/MaterialTable.hpp"
#include "strata/field/GridRaster.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace strata::io {

/// How writeMaterialPng() draws a raster.
struct MaterialPngOptions {
    std::uint32_t pixelScale = 0;      ///< image pixels per raster column; 0 = autoPixelScale()
    double verticalExaggeration = 1.0; ///< sections only: height drawn this many times taller
    bool legend = true;                ///< draw title, axes and legend (else the bare raster)
    std::string title;                 ///< title line; empty = describe the slice or section
};

/// Largest width or height of the raster part of the image, pixels.
inline constexpr std::uint32_t kMaxPngSidePx = 16384;

/// Longer side of the raster part an automatic pixel scale reaches at least, pixels: a slice
/// or section of a small model is readable, not a thumbnail of one pixel per cell.
inline constexpr std::uint32_t kMinPngSidePx = 800;

/// The pixel scale writeMaterialPng() uses when none is given: the smallest whole number of
/// pixels per raster column that makes the longer side of the raster part (height =
/// rows * scale * dy / dx, times `verticalExaggeration` for a section) at least kMinPngSidePx,
/// 1 if the raster is already that large (so a side never exceeds 2 * kMinPngSidePx by this
/// rule). Whole numbers keep every column an equal block of pixels, and each pixel
/// still takes the one cell under its centre, so categories stay exact. 1 for an empty raster.
std::uint32_t autoPixelScale(const field::MaterialRaster& raster,
                             double verticalExaggeration = 1.0);

/// Colours in the fixed palette before it repeats.
inline constexpr std::size_t kPaletteSize = 256;

/// Entry `index` mod kPaletteSize of the fixed qualitative palette: the 12 colours of
/// ColorBrewer "Paired" in its order, then colours each as far in CIELAB from all before it
/// (and from white) as a 15-step sRGB lattice of lightness 30..90 allows, so any two of the
/// first 40 differ by Delta E (1976) > 20 and any two of all 256 by > 12. The same on every run.
Rgb paletteColour(std::size_t index);

/// The colour a material is drawn in: its table colour if it has one, else
/// paletteColour(id - 1), so a material keeps its colour across images and the materials of a
/// model with up to 256 of them all differ; unknown (id 0) is white.
Rgb materialDisplayColour(const MaterialTable& materials, MaterialId id);

/// Write `raster` as an 8-bit RGB PNG, north (or the top of a section) up. Each raster column is
/// pixelScale pixels wide (autoPixelScale() if 0); rows are scaled by dy / dx (times the vertical exaggeration for a
/// section) so distances are true to scale, each image pixel taking the cell under its centre.
/// Unknown cells are white. With `legend`, the raster is framed, both axes carry tick labels
/// (x, y in SRS units for a slice; distance along the path and height in metres for a
/// section), a title sits above, and the materials present (id order) are listed with colour
/// swatches on the right. Text is set in DejaVu Sans (Debian package fonts-dejavu-core)
/// through OpenImageIO's render_text. The file appears only complete (temporary file +
/// rename); same input, same bytes. Throws ValueError for an empty raster, a value count that
/// is not nx * ny, an id missing from the table, a non-positive exaggeration or
/// an image side over kMaxPngSidePx; UnsupportedError when no font can be loaded for a legend
/// (install fonts-dejavu-core or set legend = false); IoError if the file cannot be written.
void writeMaterialPng(const field::MaterialRaster& raster, const std::filesystem::path& path,
                      const MaterialPngOptions& options = {});

} // namespace strata::io
