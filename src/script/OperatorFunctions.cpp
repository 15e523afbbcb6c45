// The script functions that need no file format, in documentation order.

#include "Builtins.hpp"

namespace strata::script {

const FunctionRegistry& operatorFunctions() {
    static const FunctionRegistry registry = [] {
        FunctionRegistry r;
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
