#include "strata/model/CrossValidation.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace strata::model {

namespace {
std::string number(double v) {
    if (!std::isfinite(v))
        return "null"; // JSON has no NaN; never produced for real records
    return shortestDecimal(v);
}

std::string fixed(double v, int decimals) {
    char buf[48];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    return std::string(buf, r.ptr);
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
        auto c = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

// An auto record: the kind (and method) it chose are shown.
bool isChoice(const CrossValidationRecord& r) {
    return !r.chosen.empty() && r.chosen != r.interpolator;
}

std::string pad(std::string s, std::size_t width, bool right) {
    if (s.size() >= width)
        return s;
    return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}
} // namespace

std::string formatCrossValidationTable(std::span<const CrossValidationRecord> records) {
    bool nested = std::any_of(records.begin(), records.end(),
                              [](const auto& r) { return std::isfinite(r.nestedRmseM); });
    std::vector<std::vector<std::string>> rows{
        {"interpolator", "horizon", "n", "rmse_m", "max_m", "seconds"}};
    if (nested)
        rows.front().push_back("nested_rmse_m");
    for (const auto& r : records) {
        rows.push_back({!isChoice(r) ? r.interpolator
                                     : r.interpolator + ":" + r.chosen +
                                           (r.method.empty() ? "" : "/" + r.method),
                        r.horizon, std::to_string(r.count), fixed(r.rmseM, 3), fixed(r.maxM, 3),
                        fixed(r.seconds, 4)});
        if (nested)
            rows.back().push_back(std::isfinite(r.nestedRmseM) ? fixed(r.nestedRmseM, 3) : "-");
    }
    std::vector<std::size_t> width(rows.front().size(), 0);
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size(); ++c)
            width[c] = std::max(width[c], row[c].size());
    std::string out;
    for (const auto& row : rows) {
        for (std::size_t c = 0; c < row.size(); ++c)
            out += (c ? "  " : "") + pad(row[c], width[c], c >= 2);
        out += '\n';
    }
    return out;
}

std::string formatCrossValidationJson(std::span<const CrossValidationRecord> records) {
    std::string out = "[";
    for (std::size_t k = 0; k < records.size(); ++k) {
        const auto& r = records[k];
        out +=
            std::string(k ? ",\n " : "\n ") + "{\"interpolator\": " + jsonString(r.interpolator) +
            ", \"horizon\": " + jsonString(r.horizon) + ", \"count\": " + std::to_string(r.count) +
            ", \"rmse_m\": " + number(r.rmseM) + ", \"max_m\": " + number(r.maxM) +
            ", \"seconds\": " + number(r.seconds) +
            (!isChoice(r) ? ""
                          : ", \"chosen\": " + jsonString(r.chosen) +
                                (r.method.empty() ? "" : ", \"method\": " + jsonString(r.method))) +
            (!std::isfinite(r.nestedRmseM) ? ""
                                           : ", \"nested_rmse_m\": " + number(r.nestedRmseM) +
                                                 ", \"nested_max_m\": " + number(r.nestedMaxM)) +
            "}";
    }
    return out + (records.empty() ? "]\n" : "\n]\n");
}

} // namespace strata::model
