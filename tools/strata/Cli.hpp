#pragma once
// Entry point of the strata command line.

#include <iosfwd>

namespace strata::cli {

/// Exit codes: 0 success, 1 bad input or failed work, 2 bad usage.
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

/// Run `strata <command> ...`; results go to `out`, errors and progress to `err`.
int runStrata(int argc, char** argv, std::ostream& out, std::ostream& err);

} // namespace strata::cli
