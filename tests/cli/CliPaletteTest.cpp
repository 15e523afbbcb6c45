// A model with more materials than ColorBrewer "Paired" has colours (the real REGIS layer
// model: 20 units) drawn by strata calc and strata render: every unit in its own colour.

#include "CliTestUtil.hpp"
#include "PngRaster.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/io/image/ImageRead.hpp"
#include "strata/io/image/MaterialPng.hpp"
#include "strata/util/CsvReader.hpp"

#include <set>
#include <tuple>

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {
const std::filesystem::path kRegis =
    sourceDir() / "../shared/data/real/regis_layer_model_noord_holland";

using Key = std::tuple<int, int, int>;
Key keyOf(Rgb c) { return {c.r, c.g, c.b}; }

// The model as strata loads it (with the unit names), for its material table.
StackGrid regisModel() {
    EXPECT_TRUE(std::filesystem::exists(kRegis / "small_model.nc"))
        << "the real REGIS layer model is missing: " << kRegis << " (../shared/data/real)";
    io::ModelReadOptions o;
    o.legendCsvs.push_back(kRegis / "regis_ii_unit_names.csv");
    return io::readModel(kRegis / "small_model.nc", o);
}

// The display colours of all units of the model: one per unit, all different.
std::set<Key> unitColours(const StackGrid& m) {
    std::set<Key> colours;
    for (std::size_t id = 1; id < m.materials().size(); ++id)
        colours.insert(keyOf(io::materialDisplayColour(m.materials(), MaterialId(id))));
    EXPECT_GT(m.materials().size(), 13u); // past the 12 of Paired
    EXPECT_EQ(colours.size(), m.materials().size() - 1);
    return colours;
}
} // namespace

// A section across the model: its raster shows exactly as many colours as units it cuts.
TEST(CliPaletteTest, regisSectionShowsEveryUnitInItsOwnColour) {
    TempDir dir("palette-section");
    const auto m = regisModel();
    unitColours(m);
    const std::string script =
        "m = load(\"" + (kRegis / "small_model.nc").string() + "\", legend = \"" +
        (kRegis / "regis_ii_unit_names.csv").string() + "\"); " +
        "s = section(m, from = (98710, 489640), to = (98990, 489560)); save(s, \"" +
        (dir / "s.png").string() + "\", scale = 40, exaggeration = 5); save(s, \"" +
        (dir / "s.csv").string() + "\")";
    auto r = runCommand(shellQuote(STRATA_EXE) + " calc -q --expr " + shellQuote(script));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::set<std::string> units;
    CsvReader csv(dir / "s.csv");
    CsvRecord rec;
    ASSERT_TRUE(csv.next(rec));
    while (csv.next(rec))
        if (rec.fields.at(5) != "unknown") units.insert(rec.fields.at(5));
    const auto png = readFramedPng(dir / "s.png");
    std::set<Key> shown;
    for (int py = 0; py < png.height; ++py)
        for (int px = 0; px < png.width; ++px) {
            const Rgb c = png.at(png.x + px, png.y + py);
            if (!(c == Rgb{255, 255, 255})) shown.insert(keyOf(c));
        }
    EXPECT_GE(units.size(), 13u);
    EXPECT_EQ(shown.size(), units.size());
}

// strata render of the model: the legend's swatches carry every unit's own colour.
TEST(CliPaletteTest, regisRenderLegendShowsEveryUnitInItsOwnColour) {
    TempDir dir("palette-render");
    const auto colours = unitColours(regisModel());
    auto r = runCommand(shellQuote(STRATA_EXE) + " render -q --cpu --no-shading --size 640x480 " +
                        q(kRegis / "small_model.nc") + " --legend " +
                        q(kRegis / "regis_ii_unit_names.csv") + " " + q(dir / "r.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto img = io::readImageRgba(dir / "r.png");
    std::set<Key> seen;
    for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4)
        seen.insert({img.rgba[p], img.rgba[p + 1], img.rgba[p + 2]});
    for (const auto& c : colours)
        EXPECT_TRUE(seen.count(c)) << std::get<0>(c) << "," << std::get<1>(c) << ","
                                   << std::get<2>(c) << " is not in the image";
}
