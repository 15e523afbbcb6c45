#pragma once
// Helpers of the CLI tests: run strata, write inputs.

#include "support/RunCommand.hpp"
#include "support/TempDir.hpp"

#include <filesystem>
#include <string>

namespace strata::test {

/// Run the strata executable under test with a shell-quoted argument string appended.
inline CommandResult strataCli(const std::string& args) {
    return runCommand(shellQuote(STRATA_EXE) + " " + args);
}

/// Quote a path for the shell.
inline std::string q(const std::filesystem::path& p) { return shellQuote(p.string()); }

/// The source tree (for samples/).
inline std::filesystem::path sourceDir() { return STRATA_SOURCE_DIR; }

} // namespace strata::test
