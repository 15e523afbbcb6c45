// strata info FILE [--json]: what a model holds and what it costs in memory.

#include "Command.hpp"
#include "ModelInput.hpp"
#include "QuadStackSummary.hpp"

#include "strata/io/netcdf/QuadStackNetcdf.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <ostream>

namespace strata::cli {

namespace {
struct InfoArgs {
    ModelInputArgs model;
    bool json = false;
};

std::string hexColour(const std::optional<Rgb>& c) {
    if (!c) return "";
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c->r, c->g, c->b);
    return buf;
}

nlohmann::ordered_json describe(const StackGrid& g, const std::string& file, FileFormat format) {
    using nlohmann::ordered_json;
    const auto& grid = g.grid();
    std::vector<std::uint64_t> counts(g.materials().size(), 0);
    for (auto id : g.materialIds()) ++counts[id];
    std::uint64_t nonEmpty = 0;
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) nonEmpty += g.offsets()[c + 1] > g.offsets()[c];
    ordered_json j;
    j["file"] = file;
    j["format"] = formatName(format);
    j["grid"] = {{"nx", grid.nx}, {"ny", grid.ny}, {"x0", grid.x0}, {"y0", grid.y0},
                 {"dx", grid.dx}, {"dy", grid.dy}, {"x1", grid.x0 + grid.nx * grid.dx},
                 {"y1", grid.y0 + grid.ny * grid.dy}};
    j["srs"] = grid.srs.empty() ? ordered_json(nullptr) : ordered_json(grid.srs);
    j["z_base"] = g.zBase();
    j["z_top"] = g.zBase() + double(g.maxTop());
    j["stacks"] = g.cellCount();
    j["non_empty_stacks"] = nonEmpty;
    j["intervals"] = g.intervalCount();
    j["max_stack_size"] = g.maxStackSize();
    j["mean_stack_size"] = g.cellCount() ? double(g.intervalCount()) / double(g.cellCount()) : 0.0;
    ordered_json mats = ordered_json::array();
    for (std::size_t id = 0; id < g.materials().size(); ++id) {
        const auto& m = g.materials().entries()[id];
        ordered_json e = {{"id", id}, {"code", m.code}, {"name", m.name}, {"intervals", counts[id]}};
        if (m.colour) e["color"] = hexColour(m.colour);
        mats.push_back(e);
    }
    j["materials"] = mats;
    const auto mem = g.memoryUsage();
    j["memory"] = {{"offset_bytes", mem.offsetBytes}, {"material_bytes", mem.materialBytes},
                   {"top_bytes", mem.topBytes}, {"property_bytes", mem.propertyBytes},
                   {"flag_bytes", mem.flagBytes},
                   {"offset_width", g.offsets().width() == OffsetWidth::Narrow32 ? 32 : 64}};
    j["total_bytes"] = mem.totalBytes();
    if (const auto& src = g.voxelSource()) {
        std::uint64_t voxels = g.cellCount() * src->nz;
        j["voxels"] = {{"dz", src->dz}, {"nz", src->nz}, {"type", std::string(voxelTypeName(src->type))},
                       {"count", voxels}, {"dense_bytes", voxels * voxelTypeSize(src->type)}};
        j["bits_per_voxel"] = bitsPerVoxel(mem.totalBytes(), g.cellCount(), src);
    } else {
        j["voxels"] = nullptr;
        j["bits_per_voxel"] = nullptr;
    }
    j["properties"] = ordered_json::array();
    for (const auto& p : g.properties()) j["properties"].push_back({{"name", p.name}, {"unit", p.unit}});
    j["has_cell_flags"] = !g.cellFlags().empty();
    return j;
}

void printText(const nlohmann::ordered_json& j, std::ostream& out) {
    const auto& g = j["grid"];
    out << "file:        " << j["file"].get<std::string>() << " (" << j["format"].get<std::string>() << ")\n";
    out << "grid:        " << g["nx"] << " x " << g["ny"] << " cells of " << g["dx"] << " x "
        << g["dy"] << "\n";
    out << "extent:      x " << g["x0"] << " .. " << g["x1"] << ", y " << g["y0"] << " .. "
        << g["y1"] << "\n";
    out << "srs:         " << (j["srs"].is_null() ? "(none)" : j["srs"].get<std::string>()) << "\n";
    char heights[128];
    std::snprintf(heights, sizeof heights, "heights:     z_base %.3f m, highest top %.3f m\n",
                  j["z_base"].get<double>(), j["z_top"].get<double>());
    out << heights;
    out << "stacks:      " << j["stacks"] << " (" << j["non_empty_stacks"] << " not empty)\n";
    out << "intervals:   " << j["intervals"] << " (max " << j["max_stack_size"] << ", mean "
        << j["mean_stack_size"].get<double>() << " per stack)\n";
    if (j.contains("quadstack"))
        out << "memory:      " << j["total_bytes"] << " bytes as a QuadStack, "
            << j["sbr_total_bytes"] << " as stacks\n";
    else
        out << "memory:      " << j["total_bytes"] << " bytes (offsets "
            << j["memory"]["offset_bytes"] << " as " << j["memory"]["offset_width"]
            << "-bit, materials " << j["memory"]["material_bytes"] << ", tops "
            << j["memory"]["top_bytes"] << ")\n";
    if (!j["voxels"].is_null()) {
        const auto& v = j["voxels"];
        out << "voxels:      " << v["count"] << " of " << v["dz"] << " m (" << v["nz"]
            << " layers, " << v["type"].get<std::string>() << ", " << v["dense_bytes"]
            << " bytes dense)\n";
        out << "bits/voxel:  " << j["bits_per_voxel"].get<double>() << "\n";
    }
    out << "materials:   " << j["materials"].size() << "\n";
    out << "     id  code        intervals  colour   name\n";
    for (const auto& m : j["materials"]) {
        char line[256];
        std::snprintf(line, sizeof line, "  %5d  %-10s %10llu  %-7s  ", m["id"].get<int>(),
                      m["code"].get<std::string>().c_str(),
                      static_cast<unsigned long long>(m["intervals"].get<std::uint64_t>()),
                      m.contains("color") ? m["color"].get<std::string>().c_str() : "");
        out << line << m["name"].get<std::string>() << "\n";
    }
    for (const auto& p : j["properties"])
        out << "property:    " << p["name"].get<std::string>() << " [" << p["unit"].get<std::string>() << "]\n";
}
} // namespace

Runner declareInfo(CLI::App& app) {
    auto a = std::make_shared<InfoArgs>();
    app.footer("Describe a model: grid, SRS, materials with interval counts, number of "
                    "stacks and intervals, stack sizes, bytes and bits per voxel.");
    declareModelInput(app, a->model);
    app.add_flag("--json", a->json, "machine-readable output (keys stacks, intervals, "
                                    "materials, total_bytes, bits_per_voxel, ...)");
    return [a](const Streams& s) {
        if (detectInputFormat(a->model.input, a->model.inputFormat) == FileFormat::QuadStack) {
            // The stack statistics from the stacks it holds, the memory from the QuadStack.
            std::optional<quadstack::QuadStack> qs;
            {
                ReadCrashGuard guard(a->model.input);
                qs = io::readQuadStackNetcdf(a->model.input);
            }
            auto j = describe(qs->toStackGrid(), a->model.input, FileFormat::QuadStack);
            j["sbr_total_bytes"] = j["total_bytes"];
            j["sbr_memory"] = j["memory"];
            j["quadstack"] = quadStackSummary(*qs);
            j["total_bytes"] = j["quadstack"]["total_bytes"];
            const auto& q = j["quadstack"];
            j["memory"] = {{"tree_and_attribute_bytes", q["tree_and_attributes"]["bytes"]},
                           {"heightfield_bytes", q["heightfields_bytes"]["bytes"]},
                           {"mipmap_bytes", q["mipmaps"]["bytes"]},
                           {"flag_bytes", q["flag_bytes"]}};
            j["bits_per_voxel"] = bitsPerVoxel(j["total_bytes"].get<std::uint64_t>(),
                                               qs->cellCount(), qs->voxelSource());
            j["bits_per_voxel_with_mipmaps"] =
                bitsPerVoxel(j["quadstack"]["total_with_mipmaps_bytes"].get<std::uint64_t>(),
                             qs->cellCount(), qs->voxelSource());
            if (a->json) {
                s.out << j.dump(2) << "\n";
            } else {
                printText(j, s.out);
                printQuadStackSummary(j["quadstack"], s.out);
            }
            return 0;
        }
        FileFormat format;
        auto grid = loadModelInput(a->model, s, format);
        auto j = describe(grid, a->model.input, format);
        if (a->json)
            s.out << j.dump(2) << "\n";
        else
            printText(j, s.out);
        return 0;
    };
}

} // namespace strata::cli
