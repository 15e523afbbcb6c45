#pragma once
// Run a shell command and capture its exit code, stdout and stderr (for CLI tests).

#include <string>

namespace strata::test {

/// What a command did.
struct CommandResult {
    int exitCode = -1; ///< exit status (128 + signal if killed)
    std::string out;   ///< standard output
    std::string err;   ///< standard error
};

/// Run `command` with /bin/sh, stdin from /dev/null.
CommandResult runCommand(const std::string& command);

/// Quote a string for /bin/sh.
std::string shellQuote(const std::string& s);

} // namespace strata::test
