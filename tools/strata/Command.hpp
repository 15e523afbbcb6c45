#pragma once
// One subcommand: name, one-line summary, how it declares its options and how it runs.

#include "Streams.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

namespace strata::cli {


/// A subcommand's runner, made when its options are declared.
using Runner = std::function<int(const Streams&)>;

/// One row of the command table.
struct Command {
    const char* name;                           ///< e.g. "convert"
    const char* summary;                        ///< one line for `strata --help`
    std::function<Runner(CLI::App&)> declare;   ///< add options to the subcommand, return runner
};

/// `strata calc`.
Runner declareCalc(CLI::App& app);
/// `strata convert`.
Runner declareConvert(CLI::App& app);
/// `strata info`.
Runner declareInfo(CLI::App& app);
/// `strata quadstack`.
Runner declareQuadStack(CLI::App& app);
/// `strata render`.
Runner declareRender(CLI::App& app);
/// `strata sample`.
Runner declareSample(CLI::App& app);
/// `strata validate`.
Runner declareValidate(CLI::App& app);

} // namespace strata::cli
