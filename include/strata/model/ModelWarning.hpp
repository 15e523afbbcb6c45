#pragma once
/// @file ModelWarning.hpp
/// @brief Structured warnings of the layer-cake builder: the library never prints, the CLI does.

#include <string>
#include <string_view>
#include <vector>

namespace strata::model {

/// What a warning is about.
enum class WarningKind {
    OrderContradiction, ///< a borehole logs two units in the opposite order of the column
    SameCell,           ///< two boreholes share a grid cell (or position); one was dropped
    UnitNotInColumn,    ///< a logged unit is missing from the given column; logged as unknown
    OutsideGrid,        ///< a borehole lies outside an explicit grid (used as data only)
};

/// One warning, with the boreholes and units it names, and a complete sentence for users.
struct ModelWarning {
    WarningKind kind = WarningKind::OrderContradiction; ///< what it is about
    std::vector<std::string> boreholes; ///< ids of the boreholes involved, the kept one first
    std::vector<std::string> units;     ///< unit codes involved, sorted, unique
    std::string message;                ///< user-facing sentence naming boreholes, sources, units
};

/// Short lower-case name of a warning kind, e.g. "order-contradiction" (for JSON and logs).
std::string_view warningKindName(WarningKind kind);

} // namespace strata::model
