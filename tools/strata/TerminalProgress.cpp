#include "TerminalProgress.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <unistd.h>

namespace strata::cli {

namespace {
bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }
} // namespace

ProgressFn terminalProgress(std::ostream& err, bool quiet) {
    if (quiet || !stderrIsTerminal()) return {};
    struct State {
        std::string stage;
        int percent = -1;
    };
    auto state = std::make_shared<State>();
    return [&err, state](std::string_view stage, double fraction) {
        int p = int(std::floor(std::clamp(fraction, 0.0, 1.0) * 100.0));
        if (stage == state->stage && p == state->percent) return;
        state->stage = std::string(stage);
        state->percent = p;
        err << "\r" << stage << " " << p << "%   " << std::flush;
    };
}

void endProgress(std::ostream& err, bool quiet) {
    if (!quiet && stderrIsTerminal()) err << "\r" << std::string(40, ' ') << "\r" << std::flush;
}

} // namespace strata::cli
