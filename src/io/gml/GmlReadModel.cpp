// sbrt:StackModel and the root range type: the model description that follows the partitions.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlRead.hpp"
#include "io/gml/NumberText.hpp"
#include "strata/util/Error.hpp"

#include <cmath>

namespace strata::io::gml {

namespace {
std::uint32_t countAttr(const XmlIn& in, const char* name) {
    const std::uint64_t v = integerAttr(in, name);
    if (v == 0 || v > UINT32_MAX)
        in.fail(std::string(name) + " must be in 1-4294967295");
    return std::uint32_t(v);
}

bool boolAttr(const XmlIn& in, const char* name) {
    auto v = in.attr(name);
    if (!v)
        return false;
    if (*v == "true" || *v == "1")
        return true;
    if (*v == "false" || *v == "0")
        return false;
    in.fail(std::string(name) + " = '" + *v + "' is not a boolean");
}

std::optional<Rgb> colourAttr(const XmlIn& in) {
    auto v = in.attr("colour");
    if (!v)
        return std::nullopt;
    auto hex = [&](std::size_t k) -> std::uint8_t {
        unsigned value = 0;
        for (std::size_t d = k; d < k + 2; ++d) {
            const char c = (*v)[d];
            const int digit = c >= '0' && c <= '9'   ? c - '0'
                              : c >= 'a' && c <= 'f' ? c - 'a' + 10
                              : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                     : -1;
            if (digit < 0)
                in.fail("colour '" + *v + "' is not #RRGGBB");
            value = value * 16 + unsigned(digit);
        }
        return std::uint8_t(value);
    };
    if (v->size() != 7 || (*v)[0] != '#')
        in.fail("colour '" + *v + "' is not #RRGGBB");
    return Rgb{hex(1), hex(3), hex(5)};
}

Grid2D readGrid(const XmlIn& in) {
    Grid2D g;
    g.srs = in.attr("srs").value_or("");
    g.x0 = doubleAttr(in, "x0");
    g.y0 = doubleAttr(in, "y0");
    g.dx = doubleAttr(in, "dx");
    g.dy = doubleAttr(in, "dy");
    g.nx = countAttr(in, "nx");
    g.ny = countAttr(in, "ny");
    if (!(g.dx > 0.0) || !(g.dy > 0.0))
        in.fail("cell sizes dx and dy must be > 0");
    return g;
}

void readMaterials(XmlIn& in, ModelInfo& model) {
    if (in.isEmpty())
        return;
    while (nextChild(in)) {
        if (!in.is(kNsSbrt, "Material"))
            in.fail("expected sbrt:Material");
        MaterialEntry e;
        e.id = integerAttr(in, "id");
        if (e.id > 65535)
            in.fail("material id " + std::to_string(e.id) + " is not in 0-65535");
        e.material.name = in.requireAttr("name");
        e.material.code = in.requireAttr("code");
        e.material.colour = colourAttr(in);
        e.where = in.here();
        model.materials.push_back(std::move(e));
        in.skip();
    }
}

void readFlags(XmlIn& in, ModelInfo& model) {
    const std::string& text = in.readText();
    TokenCursor tokens(text);
    std::uint64_t pair[2] = {0, 0};
    std::size_t n = 0;
    for (std::string_view t; tokens.next(t); ++n) {
        if (!parseNumber(t, pair[n % 2]))
            in.fail("'" + std::string(t) + "' is not a cell number or flag value",
                    long(tokens.offset() - t.size()));
        if (n % 2 == 1) {
            if (pair[1] > 255)
                in.fail("cell flags " + std::to_string(pair[1]) + " exceed 8 bits");
            model.flags.emplace_back(pair[0], pair[1]);
        }
    }
    if (n % 2)
        in.fail("sbrt:CellFlags must hold pairs 'cell flags'");
}

VoxelSource readVoxelSource(const XmlIn& in) {
    VoxelSource v;
    v.dz = doubleAttr(in, "dz");
    const std::uint64_t nz = integerAttr(in, "nz");
    if (!(v.dz > 0.0) || nz > UINT32_MAX)
        in.fail("voxel source dz must be > 0, nz 32-bit");
    v.nz = std::uint32_t(nz);
    try {
        v.type = parseVoxelType(in.requireAttr("type"));
    } catch (const ValueError& e) {
        in.fail(e.what());
    }
    if (auto nodata = in.attr("nodata")) {
        long long value = 0;
        try {
            std::size_t used = 0;
            value = std::stoll(*nodata, &used);
            if (used != nodata->size())
                throw std::invalid_argument("trailing text");
        } catch (const std::exception&) {
            in.fail("nodata '" + *nodata + "' is not an integer");
        }
        v.nodata = value;
    }
    return v;
}
} // namespace

void readStackModel(XmlIn& in, ReadDoc& doc) {
    if (doc.model)
        in.fail("a second sbrt:StackModel");
    ModelInfo model;
    model.where = in.here();
    model.zBase = doubleAttr(in, "zBase");
    model.intervals = integerAttr(in, "intervals");
    model.hasCellFlags = boolAttr(in, "hasCellFlags");
    bool haveGrid = false;
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (in.is(kNsSbrt, "Grid")) {
                model.grid = readGrid(in);
                haveGrid = true;
                in.skip();
            } else if (in.is(kNsSbrt, "MaterialTable")) {
                readMaterials(in, model);
            } else if (in.is(kNsSbrt, "IntervalProperty")) {
                model.properties.push_back(
                    {in.requireAttr("name"), in.requireAttr("field"), in.requireAttr("uom")});
                in.skip();
            } else if (in.is(kNsSbrt, "CellFlags")) {
                readFlags(in, model);
            } else if (in.is(kNsSbrt, "VoxelSource")) {
                model.voxelSource = readVoxelSource(in);
                in.skip();
            } else {
                in.skip();
            }
        }
    if (!haveGrid)
        in.failAt(model.where, "sbrt:StackModel has no sbrt:Grid");
    doc.model = std::move(model);
}

void readRangeType(XmlIn& in, ReadDoc& doc) {
    if (in.isEmpty() || !nextChild(in) || !in.is(kNsSwe, "DataRecord"))
        in.fail("the coverage's range type must be a swe:DataRecord");
    doc.rangeWhere = in.here();
    if (!in.isEmpty())
        while (nextChild(in)) {
            if (in.is(kNsSwe, "field"))
                doc.rangeFields.push_back(in.requireAttr("name"));
            in.skip();
        }
    while (nextChild(in))
        in.skip();
}

} // namespace strata::io::gml
