#include "support/RunCommand.hpp"

#include "support/TempDir.hpp"

#include <cstdio>
#include <stdexcept>
#include <sys/wait.h>

namespace strata::test {

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

CommandResult runCommand(const std::string& command) {
    TempDir dir("cmd");
    auto errPath = dir / "stderr";
    std::string full = "(" + command + ") </dev/null 2>" + shellQuote(errPath.string());
    FILE* p = ::popen(full.c_str(), "r");
    if (!p) throw std::runtime_error("cannot run: " + command);
    CommandResult r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    int status = ::pclose(p);
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
    r.err = readFile(errPath);
    return r;
}

} // namespace strata::test
