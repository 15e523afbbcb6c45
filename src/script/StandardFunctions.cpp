// The one explicit table of script functions (no self-registration): files, then operators.

#include "Builtins.hpp"

namespace strata::script {

const FunctionRegistry& standardFunctions() {
    static const FunctionRegistry registry = [] {
        FunctionRegistry r;
        detail::addIoFunctions(r);
        for (const auto& f : operatorFunctions().functions())
            r.add(f);
        return r;
    }();
    return registry;
}

} // namespace strata::script
