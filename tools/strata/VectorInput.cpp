#include "VectorInput.hpp"

#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <ostream>

namespace strata::cli {

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                      [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

std::size_t column(const CsvRecord& header, const std::string& name) {
    for (std::size_t k = 0; k < header.fields.size(); ++k) {
        std::string f = header.fields[k];
        for (auto& c : f) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (f == name) return k;
    }
    return header.fields.size();
}

render::VectorLayer readCsv(const std::string& path, Rgb colour, const Streams& s) {
    CsvReader in(path);
    CsvRecord header, row;
    if (!in.next(header)) throw ParseError(path + ": empty file; expected a header x,y,z[,id]");
    const std::size_t cx = column(header, "x"), cy = column(header, "y"), cz = column(header, "z");
    const std::size_t cid = column(header, "id");
    if (cx == header.fields.size() || cy == header.fields.size() || cz == header.fields.size())
        throw ParseError(path + ":" + std::to_string(header.line) +
                         ": the header needs columns x, y and z (and id for polylines)");
    render::VectorLayer layer;
    layer.colour = colour;
    std::map<std::string, std::size_t> lineOf; // id -> index in layer.lines, in file order
    std::size_t skipped = 0;
    while (in.next(row)) {
        const auto get = [&](std::size_t c) -> std::optional<double> {
            if (c >= row.fields.size()) return std::nullopt;
            auto v = parseCsvNumber(row.fields[c], in.decimalComma());
            return v && std::isfinite(*v) ? v : std::nullopt;
        };
        const auto x = get(cx), y = get(cy), z = get(cz);
        if (!x || !y || !z) {
            if (skipped++ < 5)
                s.err << "strata render: warning: " << path << ":" << row.line
                      << ": no position (x, y, z), row skipped\n";
            continue;
        }
        const Point3 p{*x, *y, *z};
        if (cid == header.fields.size() || cid >= row.fields.size()) {
            layer.points.push_back(p);
            continue;
        }
        auto [it, added] = lineOf.emplace(row.fields[cid], layer.lines.size());
        if (added) layer.lines.emplace_back();
        layer.lines[it->second].push_back(p);
    }
    if (skipped > 5) s.err << "strata render: warning: " << path << ": " << skipped << " rows skipped in all\n";
    // An id with a single row is a point.
    std::erase_if(layer.lines, [&](const std::vector<Point3>& l) {
        if (l.size() == 1) layer.points.push_back(l[0]);
        return l.size() < 2;
    });
    return layer;
}

// A GeoJSON position: [x, y] or [x, y, z]; 2-D ones go on the model's top.
std::optional<Point3> position(const nlohmann::json& c, const TopSurfaceFn& top) {
    if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number()) return std::nullopt;
    Point3 p{c[0].get<double>(), c[1].get<double>(), 0.0};
    if (c.size() >= 3 && c[2].is_number()) {
        p.z = c[2].get<double>();
    } else {
        const auto z = top(p.x, p.y);
        if (!z) return std::nullopt;
        p.z = *z;
    }
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return std::nullopt;
    return p;
}

void addGeometry(const nlohmann::json& geom, const TopSurfaceFn& top, render::VectorLayer& layer,
                 std::size_t& skipped) {
    if (!geom.is_object() || !geom.contains("type")) return;
    const auto type = geom.value("type", std::string());
    if (type == "GeometryCollection") {
        for (const auto& g : geom.value("geometries", nlohmann::json::array()))
            addGeometry(g, top, layer, skipped);
        return;
    }
    const auto& c = geom.contains("coordinates") ? geom["coordinates"] : nlohmann::json();
    const auto line = [&](const nlohmann::json& coords) {
        std::vector<Point3> pts;
        for (const auto& q : coords.is_array() ? coords : nlohmann::json::array()) {
            if (auto p = position(q, top)) pts.push_back(*p);
            else ++skipped;
        }
        if (pts.size() >= 2) layer.lines.push_back(std::move(pts));
    };
    if (type == "Point") {
        if (auto p = position(c, top)) layer.points.push_back(*p);
        else ++skipped;
    } else if (type == "MultiPoint") {
        for (const auto& q : c.is_array() ? c : nlohmann::json::array()) {
            if (auto p = position(q, top)) layer.points.push_back(*p);
            else ++skipped;
        }
    } else if (type == "LineString") {
        line(c);
    } else if (type == "MultiLineString") {
        for (const auto& l : c.is_array() ? c : nlohmann::json::array()) line(l);
    }
}

render::VectorLayer readGeoJson(const std::string& path, const TopSurfaceFn& top, Rgb colour,
                                const Streams& s) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot open the file");
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw ParseError(path + ": not JSON (" + e.what() + ")");
    }
    render::VectorLayer layer;
    layer.colour = colour;
    std::size_t skipped = 0;
    if (doc.value("type", std::string()) == "FeatureCollection") {
        for (const auto& f : doc.value("features", nlohmann::json::array()))
            if (f.is_object() && f.contains("geometry")) addGeometry(f["geometry"], top, layer, skipped);
    } else if (doc.value("type", std::string()) == "Feature" && doc.contains("geometry")) {
        addGeometry(doc["geometry"], top, layer, skipped);
    } else {
        addGeometry(doc, top, layer, skipped);
    }
    if (skipped)
        s.err << "strata render: warning: " << path << ": " << skipped
              << " positions without usable coordinates (or 2-D ones outside the model) skipped\n";
    return layer;
}
} // namespace

TopSurfaceFn topSurfaceOf(const StackGrid& grid) {
    return [&grid](double x, double y) -> std::optional<double> {
        const auto st = grid.stackAt(x, y);
        if (!st || st->size() == 0) return std::nullopt;
        return grid.zBase() + double(st->top.back());
    };
}

render::VectorLayer readVectorLayer(const std::string& path, const TopSurfaceFn& top, Rgb colour,
                                    const Streams& s) {
    auto layer = endsWith(path, ".geojson") || endsWith(path, ".json")
                     ? readGeoJson(path, top, colour, s)
                     : readCsv(path, colour, s);
    if (layer.points.empty() && layer.lines.empty())
        throw ParseError(path + ": no point or polyline with a usable position");
    return layer;
}

} // namespace strata::cli
