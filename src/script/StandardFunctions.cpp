// The one explicit table of script functions (no self-registration).

#include "Builtins.hpp"

namespace strata::script {

const FunctionRegistry& standardFunctions() {
    static const FunctionRegistry registry = [] {
        FunctionRegistry r;
        detail::addIoFunctions(r);
        detail::addCoreFunctions(r);
        detail::addLocalFunctions(r);
        detail::addZonalFunctions(r);
        detail::addTransformFunctions(r);
        detail::addFocalFunctions(r);
        detail::addSubsetFunctions(r);
        return r;
    }();
    return registry;
}

} // namespace strata::script
