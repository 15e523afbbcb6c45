#include "strata/model/ModelWarning.hpp"

namespace strata::model {

std::string_view warningKindName(WarningKind kind) {
    switch (kind) {
    case WarningKind::OrderContradiction:
        return "order-contradiction";
    case WarningKind::SameCell:
        return "same-cell";
    case WarningKind::UnitNotInColumn:
        return "unit-not-in-column";
    case WarningKind::OutsideGrid:
        return "outside-grid";
    }
    return "?";
}

} // namespace strata::model
