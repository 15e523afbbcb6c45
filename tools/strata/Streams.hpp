#pragma once
// The output streams a command writes to. Apart from Command.hpp so that the helpers that only
// print do not pull in CLI11, whose header-only build costs 10-20 s of compile per file.

#include <iosfwd>

namespace strata::cli {

/// Streams a command writes to.
struct Streams {
    std::ostream& out; ///< results
    std::ostream& err; ///< progress, warnings
};

} // namespace strata::cli
