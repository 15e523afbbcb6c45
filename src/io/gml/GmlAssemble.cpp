// The end of reading: checks that need the whole document (axes against the SRS, the interval
// total, materials, partitions inside the grid and not overlapping), then the stacks are put
// in cell order and the grid is built.

#include "io/gml/GmlNames.hpp"
#include "io/gml/GmlRead.hpp"
#include "io/gml/NumberText.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace strata::io::gml {

namespace {
void checkAxes(const XmlIn& in, const ReadDoc& doc, const ModelInfo& m) {
    const CrsAxes crs = crsForSrs(m.grid.srs);
    if (!doc.axes)
        in.failAt(m.where, "the coverage has no cis:Envelope");
    const AxisLayout& a = *doc.axes;
    if (a.labels != crs.labels || a.srsName != crs.uri)
        in.failAt(m.where, "the coverage's CRS '" + a.srsName + "' with axes '" + a.labels[0] +
                               " " + a.labels[1] + " " + a.labels[2] + "' does not match the " +
                               "model's SRS '" + m.grid.srs + "' (expected '" + crs.uri +
                               "' with axes '" + crs.labelList() + "')");
}

void checkCounts(const XmlIn& in, const ReadDoc& doc, const ModelInfo& m) {
    const std::uint64_t cells = m.grid.cellCount();
    const std::uint64_t limit = maxCellsFor(in.source().size());
    if (cells > limit)
        in.failAt(m.where, "the grid of " + std::to_string(m.grid.nx) + " x " +
                               std::to_string(m.grid.ny) + " cells is more than this " +
                               std::to_string(in.source().size()) + "-byte file can describe " +
                               "(at most " + std::to_string(limit) + " cells); refusing it");
    if (doc.material.size() != m.intervals)
        in.failAt(m.where, "the partitions hold " + std::to_string(doc.material.size()) +
                               " intervals but sbrt:StackModel declares " +
                               std::to_string(m.intervals) + " (truncated or edited file?)");
    if (doc.emptyDomainValues && (*doc.emptyDomainValues != cells || !doc.partitions.empty()))
        in.failAt(m.where, "the coverage without partitions has " +
                               std::to_string(*doc.emptyDomainValues) + " values for " +
                               std::to_string(cells) + " cells");
    if (doc.nonZeroValue)
        in.failAt(*doc.nonZeroValue, "a coverage without partitions must hold the unknown "
                                     "material 0 in every cell");
    if (doc.tileBase && *doc.tileBase != m.zBase)
        in.failAt(doc.tileBaseWhere, "sbrt:StackAxis base " + numberText(*doc.tileBase) +
                                         " differs from sbrt:StackModel zBase " +
                                         numberText(m.zBase));
    if (doc.anyAbsolute && doc.axes->baseM != m.zBase)
        in.failAt(m.where, "the envelope's lowest height " + numberText(doc.axes->baseM) +
                               " m, the base of the standard stacks' heights, differs from " +
                               "zBase " + numberText(m.zBase) + " m");
}

void checkProperties(const XmlIn& in, const ReadDoc& doc, const ModelInfo& m) {
    const std::size_t n = doc.propertyFields ? doc.propertyFields->size() : m.properties.size();
    if (n != m.properties.size())
        in.failAt(doc.fieldsWhere, std::to_string(n) + " property values per interval, but " +
                                       "sbrt:StackModel describes " +
                                       std::to_string(m.properties.size()) + " properties");
    for (std::size_t p = 0; doc.propertyFields && p < n; ++p) {
        const std::string& f = (*doc.propertyFields)[p];
        if (!f.empty() && f != m.properties[p].field)
            in.failAt(doc.fieldsWhere, "tuple field '" + f + "' where sbrt:IntervalProperty " +
                                           "names '" + m.properties[p].field + "'");
    }
    std::vector<std::string> expected{kMaterialField};
    for (const auto& p : m.properties)
        expected.push_back(p.field);
    if (doc.rangeFields != expected)
        in.failAt(doc.rangeWhere.line ? doc.rangeWhere : m.where,
                  "the range type's fields do not match the material field and the "
                  "sbrt:IntervalProperty fields in order");
}

MaterialTable buildMaterials(const XmlIn& in, const ReadDoc& doc, const ModelInfo& m) {
    std::uint64_t maxId = 0;
    for (const auto& e : m.materials)
        maxId = std::max(maxId, e.id);
    std::vector<const MaterialEntry*> byId(maxId + 1, nullptr);
    for (const auto& e : m.materials) {
        if (byId[e.id])
            in.failAt(e.where, "material id " + std::to_string(e.id) + " appears twice");
        byId[e.id] = &e;
    }
    MaterialTable table;
    if (byId[0])
        table.set(0, byId[0]->material);
    // Ids the writer left out (unused materials) keep their place as empty entries.
    for (std::uint64_t id = 1; id <= maxId; ++id)
        table.add(byId[id] ? byId[id]->material : Material{});
    for (std::size_t id = 1; id < doc.used.size(); ++id)
        if (doc.used[id] && (id > maxId || !byId[id]))
            in.failAt(doc.firstUse[id],
                      "material id " + std::to_string(id) + " is not in the sbrt:MaterialTable");
    return table;
}

/// Stack size of every cell; throws for partitions outside the grid or overlapping.
std::vector<std::uint64_t> placeStacks(const XmlIn& in, const ReadDoc& doc, const Grid2D& g) {
    std::vector<std::uint32_t> owner(g.cellCount(), UINT32_MAX);
    std::vector<std::uint64_t> sizes(g.cellCount(), 0);
    for (std::size_t p = 0; p < doc.partitions.size(); ++p) {
        const PartitionRecord& r = doc.partitions[p];
        const XmlLocation where{r.line, "cis:Partition", -1};
        const CellBlock& b = r.block;
        if (std::uint64_t(b.i0) + b.ni > g.nx || std::uint64_t(b.j0) + b.nj > g.ny)
            in.failAt(where, "partition cells (" + std::to_string(b.i0) + ".." +
                                 std::to_string(b.i0 + b.ni - 1) + ", " + std::to_string(b.j0) +
                                 ".." + std::to_string(b.j0 + b.nj - 1) +
                                 ") lie outside the grid of " + std::to_string(g.nx) + " x " +
                                 std::to_string(g.ny) + " cells");
        const double cx = g.x0 + (double(b.i0) + 0.5) * g.dx,
                     cy = g.y0 + (double(b.j0) + 0.5) * g.dy;
        if (std::abs(r.centre[0] - cx) > 1e-6 * g.dx || std::abs(r.centre[1] - cy) > 1e-6 * g.dy ||
            std::abs(r.step[0] - g.dx) > 1e-9 * g.dx || std::abs(r.step[1] - g.dy) > 1e-9 * g.dy)
            in.failAt(where, "the partition's regular axes do not match its cis:GridLimits "
                             "cells on the sbrt:Grid");
        std::uint64_t k = r.firstStack;
        for (std::uint32_t j = b.j0; j < b.j0 + b.nj; ++j)
            for (std::uint32_t i = b.i0; i < b.i0 + b.ni; ++i, ++k) {
                const std::uint64_t cell = g.cellNumber(CellIndex{i, j});
                if (owner[cell] != UINT32_MAX)
                    in.failAt(where, "the partition overlaps the partition at line " +
                                         std::to_string(doc.partitions[owner[cell]].line) +
                                         " in cell (" + std::to_string(i) + ", " +
                                         std::to_string(j) + ")");
                owner[cell] = std::uint32_t(p);
                sizes[cell] = doc.stackSizes[k];
            }
    }
    return sizes;
}

template <class T>
void moveRange(const std::vector<T>& from, std::uint64_t at, std::uint64_t n, std::vector<T>& to,
               std::uint64_t dest) {
    if (n)
        std::memcpy(to.data() + dest, from.data() + at, n * sizeof(T));
}
} // namespace

StackGrid assembleGrid(const XmlIn& in, ReadDoc& doc, const GmlReadOptions& options) {
    if (!doc.model)
        in.failAt(doc.rootWhere,
                  "no sbrt:StackModel: a CIS coverage without the SBRT model description "
                  "cannot be read as stacks");
    const ModelInfo& m = *doc.model;
    const Grid2D& g = m.grid;
    checkAxes(in, doc, m);
    checkCounts(in, doc, m);
    checkProperties(in, doc, m);
    MaterialTable table = buildMaterials(in, doc, m);
    const auto sizes = placeStacks(in, doc, g);
    const std::uint64_t total = doc.material.size();
    OffsetArray offsets(g.cellCount() + 1, offsetWidthFor(total, options.narrowOffsetLimit));
    for (std::uint64_t c = 0; c < g.cellCount(); ++c)
        offsets.set(c + 1, offsets[c] + sizes[c]);
    std::vector<MaterialId> material(total);
    std::vector<float> top(total);
    std::vector<std::vector<float>> props(doc.properties.size(), std::vector<float>(total));
    for (const PartitionRecord& r : doc.partitions) {
        std::uint64_t at = r.firstInterval;
        for (std::uint32_t j = r.block.j0; j < r.block.j0 + r.block.nj; ++j)
            for (std::uint32_t i = r.block.i0; i < r.block.i0 + r.block.ni; ++i) {
                const std::uint64_t cell = g.cellNumber(CellIndex{i, j}), n = sizes[cell];
                moveRange(doc.material, at, n, material, offsets[cell]);
                moveRange(doc.tops, at, n, top, offsets[cell]);
                for (std::size_t p = 0; p < props.size(); ++p)
                    moveRange(doc.properties[p], at, n, props[p], offsets[cell]);
                at += n;
            }
    }
    doc.material = {};
    doc.tops = {};
    StackGrid grid(g, m.zBase, std::move(table), std::move(offsets), std::move(material),
                   std::move(top));
    for (std::size_t p = 0; p < props.size(); ++p)
        grid.addProperty({m.properties[p].name, m.properties[p].unit, std::move(props[p])});
    if (m.hasCellFlags || !m.flags.empty()) {
        std::vector<std::uint8_t> flags(g.cellCount(), 0);
        for (auto [cell, value] : m.flags) {
            if (cell >= flags.size())
                in.failAt(m.where, "sbrt:CellFlags names cell " + std::to_string(cell) +
                                       " of a grid of " + std::to_string(flags.size()) + " cells");
            flags[cell] = std::uint8_t(value);
        }
        grid.setCellFlags(std::move(flags));
    }
    grid.setVoxelSource(m.voxelSource);
    try {
        grid.validate();
    } catch (const ValueError& e) {
        in.failAt(m.where, e.what());
    }
    return grid;
}

} // namespace strata::io::gml
