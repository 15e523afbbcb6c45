#include "strata/algebra/MaterialRef.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <optional>
#include <string>
#include <vector>

namespace strata::algebra {

namespace {
std::optional<MaterialId> find(const MaterialTable& table, std::string_view ref) {
    if (ref == "unknown") return kUnknownMaterial;
    const auto& e = table.entries();
    for (std::size_t k = 0; k < e.size(); ++k)
        if (e[k].name == ref) return MaterialId(k);
    for (std::size_t k = 1; k < e.size(); ++k)
        if (e[k].code == ref) return MaterialId(k);
    return std::nullopt;
}
} // namespace

MaterialId resolveMaterial(const MaterialTable& table, std::string_view ref) {
    if (auto id = find(table, ref)) return *id;
    std::vector<std::string> names;
    for (const auto& m : table.entries()) {
        names.push_back(m.name);
        if (!m.code.empty()) names.push_back(m.code);
    }
    std::string message = "no material is called \"" + std::string(ref) + "\"";
    if (auto near = closestMatch(ref, names))
        message += "; did you mean \"" + *near + "\"?";
    else {
        message += "; the model has";
        for (std::size_t k = 1; k < table.size() && k <= 12; ++k)
            message += std::string(k == 1 ? " " : ", ") + "\"" + table.at(MaterialId(k)).name + "\"";
        if (table.size() > 13) message += ", ...";
        if (table.size() == 1) message += " no materials but unknown";
    }
    throw ValueError(message);
}

MaterialId findOrAddMaterial(MaterialTable& table, std::string_view ref) {
    if (auto id = find(table, ref)) return *id;
    return table.add({std::string(ref), "", std::nullopt});
}

} // namespace strata::algebra
