#pragma once
// A deliberately tiny reader for the flattened East India Dock CSVs (collars.csv,
// intervals.csv) used only by the model tests and benchmarks; the real CSV/AGS readers live in
// io/borehole. Handles double-quoted fields with commas and "" escapes; nothing more.

#include "strata/field/BoreholeLog.hpp"

#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace strata::model::test {

/// Split one CSV record (no embedded newlines) into fields.
inline std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
        char c = line[k];
        if (quoted) {
            if (c == '"' && k + 1 < line.size() && line[k + 1] == '"')
                out.back() += '"', ++k;
            else if (c == '"')
                quoted = false;
            else
                out.back() += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.emplace_back();
        } else if (c != '\r') {
            out.back() += c;
        }
    }
    return out;
}

/// Rows of a CSV file as column name -> value maps.
inline std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("cannot open " + path);
    std::string line;
    std::getline(in, line);
    auto header = splitCsv(line);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        auto f = splitCsv(line);
        std::map<std::string, std::string> row;
        for (std::size_t k = 0; k < header.size() && k < f.size(); ++k)
            row[header[k]] = f[k];
        rows.push_back(std::move(row));
    }
    return rows;
}

/// The East India Dock set from `dir`/collars.csv and `dir`/intervals.csv, units by legend
/// code (GEOL_LEG) named by the legend name; empty codes stay empty (unknown).
inline field::BoreholeSet readFlatCsvBoreholes(const std::string& dir) {
    field::BoreholeSet set;
    set.srs = "EPSG:27700";
    std::map<std::string, std::size_t> index;
    std::size_t line = 1;
    for (auto& r : readCsv(dir + "/collars.csv")) {
        field::Borehole h;
        h.id = r["loca_id"];
        h.x = std::stod(r["easting_m"]);
        h.y = std::stod(r["northing_m"]);
        h.collarZ = std::stod(r["ground_level_m"]);
        h.source = "collars.csv:" + std::to_string(++line);
        index[h.id] = set.holes.size();
        set.holes.push_back(std::move(h));
    }
    line = 1;
    for (auto& r : readCsv(dir + "/intervals.csv")) {
        ++line;
        auto it = index.find(r["loca_id"]);
        if (it == index.end())
            continue;
        field::LogInterval iv{std::stod(r["top_depth_m"]), std::stod(r["base_depth_m"]),
                              r["legend_code"], "intervals.csv:" + std::to_string(line)};
        if (!iv.unit.empty())
            set.units[iv.unit] = {r["legend_name"], iv.unit, std::nullopt};
        set.holes[it->second].intervals.push_back(std::move(iv));
    }
    return set;
}

} // namespace strata::model::test
