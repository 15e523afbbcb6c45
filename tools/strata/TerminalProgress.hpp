#pragma once
// Progress on stderr, only when it is a terminal.

#include "strata/util/Progress.hpp"

#include <iosfwd>

namespace strata::cli {

/// A progress callback drawing "stage NN%" on `err` when stderr is a terminal (and not
/// `quiet`); an empty callback otherwise, so logs and pipes stay clean.
ProgressFn terminalProgress(std::ostream& err, bool quiet);

/// Finish the progress line, if one was drawn.
void endProgress(std::ostream& err, bool quiet);

} // namespace strata::cli
