// The JSON sidecar of a raw volume: every key checked with a message naming it.

#include "io/voxel/RawSidecar.hpp"

#include "strata/util/Error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>

namespace strata::io::detail {

namespace {

using nlohmann::json;

const std::set<std::string> kKeys = {"nx",     "ny",     "nz",         "dtype",
                                     "order",  "origin", "spacing",    "srs",
                                     "nodata", "data",   "byte_order", "materials"};

/// Checks the keys of one JSON object, naming the sidecar and the key in every error.
class KeyReader {
  public:
    KeyReader(const json& object, std::string where, std::string prefix = "")
        : m_object(object), m_where(std::move(where)), m_prefix(std::move(prefix)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        throw ParseError(m_where + ": key '" + m_prefix + key + "': " + problem);
    }
    const json* find(const std::string& key) const {
        auto it = m_object.find(key);
        return it == m_object.end() || it->is_null() ? nullptr : &*it;
    }
    const json& need(const std::string& key, const char* expected) const {
        if (auto* v = find(key))
            return *v;
        fail(key, std::string("missing (expected ") + expected + ")");
    }
    std::int64_t integer(const json& v, const std::string& key, std::int64_t lo, std::int64_t hi,
                         const char* expected) const {
        if (!v.is_number_integer())
            fail(key, std::string("expected ") + expected);
        if (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(INT64_MAX))
            fail(key, std::string("expected ") + expected);
        auto n = v.get<std::int64_t>();
        if (n < lo || n > hi)
            fail(key, std::string("expected ") + expected);
        return n;
    }
    std::uint32_t size(const std::string& key) const {
        return std::uint32_t(
            integer(need(key, "a positive integer"), key, 1, UINT32_MAX, "a positive integer"));
    }
    std::optional<std::string> text(const std::string& key) const {
        const json* v = find(key);
        if (!v)
            return std::nullopt;
        if (!v->is_string())
            fail(key, "expected a string");
        return v->get<std::string>();
    }
    std::optional<std::array<double, 3>> triple(const std::string& key, bool positive) const {
        const json* v = find(key);
        if (!v)
            return std::nullopt;
        const char* expected = positive ? "expected an array of 3 positive numbers"
                                        : "expected an array of 3 finite numbers";
        if (!v->is_array() || v->size() != 3)
            fail(key, expected);
        std::array<double, 3> out{};
        for (std::size_t i = 0; i < 3; ++i) {
            const json& e = (*v)[i];
            if (!e.is_number())
                fail(key, expected);
            out[i] = e.get<double>();
            if (!std::isfinite(out[i]) || (positive && !(out[i] > 0)))
                fail(key, expected);
        }
        return out;
    }

  private:
    const json& m_object;
    std::string m_where;
    std::string m_prefix;
};

Rgb colourOf(const KeyReader& r, const json& v, const std::string& key) {
    const char* expected = "[r, g, b] with integers 0-255";
    if (!v.is_array() || v.size() != 3)
        r.fail(key, std::string("expected ") + expected);
    auto c = [&](std::size_t i) { return std::uint8_t(r.integer(v[i], key, 0, 255, expected)); };
    return Rgb{c(0), c(1), c(2)};
}

Legend readMaterials(const json& list, const std::string& where) {
    const json none = json::object();
    const KeyReader top(none, where);
    if (!list.is_array())
        top.fail("materials", "expected an array of {code, name, color}");
    Legend legend;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string prefix = "materials[" + std::to_string(i) + "].";
        if (!list[i].is_object())
            top.fail(prefix.substr(0, prefix.size() - 1), "expected an object");
        KeyReader r(list[i], where, prefix);
        auto code = r.integer(r.need("code", "an integer label"), "code", INT64_MIN, INT64_MAX,
                              "an integer label");
        Material m;
        m.code = std::to_string(code);
        m.name = r.text("name").value_or("");
        const json* c = r.find("color");
        if (!c)
            c = r.find("colour");
        if (c)
            m.colour = colourOf(r, *c, r.find("color") ? "color" : "colour");
        if (!legend.emplace(code, std::move(m)).second)
            r.fail("code", std::to_string(code) + " appears twice");
    }
    return legend;
}

json parseFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path.string() + ": cannot open the raw volume sidecar");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) {
        throw ParseError(path.string() + ": not valid JSON: " + e.what());
    }
    if (!j.is_object())
        throw ParseError(path.string() + ": expected a JSON object at the top");
    for (const auto& [key, value] : j.items())
        if (!kKeys.contains(key))
            throw ParseError(path.string() + ": unknown key '" + key +
                             "' (known: nx, ny, nz, dtype, order, origin, spacing, srs, nodata, "
                             "data, byte_order, materials)");
    return j;
}

} // namespace

RawSidecar readRawSidecar(const std::filesystem::path& path) {
    const json j = parseFile(path);
    const KeyReader r(j, path.string());
    RawSidecar s;
    s.path = path;
    auto& g = s.geometry;
    g.grid.nx = r.size("nx");
    g.grid.ny = r.size("ny");
    g.nz = r.size("nz");
    const json& dtype = r.need("dtype", "one of int8, uint8, int16, uint16, int32");
    if (!dtype.is_string())
        r.fail("dtype", "expected one of int8, uint8, int16, uint16, int32");
    try {
        s.type = parseVoxelType(dtype.get<std::string>());
    } catch (const ValueError& e) {
        r.fail("dtype", e.what());
    }
    auto order = r.text("order").value_or("x-fastest");
    if (order != "x-fastest" && order != "z-fastest")
        r.fail("order", "expected \"x-fastest\" or \"z-fastest\", found \"" + order + "\"");
    s.order = order == "x-fastest" ? VoxelOrder::XFastest : VoxelOrder::ZFastest;
    auto origin = r.triple("origin", false).value_or(std::array<double, 3>{0, 0, 0});
    auto spacing = r.triple("spacing", true).value_or(std::array<double, 3>{1, 1, 1});
    g.grid.x0 = origin[0], g.grid.y0 = origin[1], g.zBase = origin[2];
    g.grid.dx = spacing[0], g.grid.dy = spacing[1], g.dz = spacing[2];
    g.grid.srs = r.text("srs").value_or("");
    if (const json* n = r.find("nodata")) {
        auto [lo, hi] = voxelTypeRange(s.type);
        s.nodata =
            r.integer(*n, "nodata", lo, hi,
                      ("an integer label that fits " + std::string(voxelTypeName(s.type))).c_str());
    }
    auto byteOrder = r.text("byte_order").value_or("little");
    if (byteOrder != "little" && byteOrder != "big")
        r.fail("byte_order", "expected \"little\" or \"big\", found \"" + byteOrder + "\"");
    s.bigEndian = byteOrder == "big";
    auto data = r.text("data").value_or(path.stem().string() + ".raw");
    if (data.empty())
        r.fail("data", "expected a file name, found an empty string");
    s.data = path.parent_path() / data;
    if (const json* m = r.find("materials"))
        s.legend = readMaterials(*m, path.string());
    return s;
}

std::string rawSidecarText(const VoxelVolume& volume, const std::string& dataName) {
    const auto& g = volume.geometry;
    nlohmann::ordered_json j;
    j["nx"] = g.grid.nx;
    j["ny"] = g.grid.ny;
    j["nz"] = g.nz;
    j["dtype"] = std::string(voxelTypeName(volume.type));
    j["order"] = volume.order == VoxelOrder::XFastest ? "x-fastest" : "z-fastest";
    j["origin"] = {g.grid.x0, g.grid.y0, g.zBase};
    j["spacing"] = {g.grid.dx, g.grid.dy, g.dz};
    if (!g.grid.srs.empty())
        j["srs"] = g.grid.srs;
    if (volume.nodata)
        j["nodata"] = *volume.nodata;
    j["byte_order"] = "little";
    j["data"] = dataName;
    auto materials = nlohmann::ordered_json::array();
    for (const auto& [code, m] : volume.legend) {
        nlohmann::ordered_json e;
        e["code"] = code;
        if (!m.name.empty())
            e["name"] = m.name;
        if (m.colour)
            e["color"] = {m.colour->r, m.colour->g, m.colour->b};
        materials.push_back(std::move(e));
    }
    if (!materials.empty())
        j["materials"] = std::move(materials);
    return j.dump(2) + "\n";
}

} // namespace strata::io::detail
