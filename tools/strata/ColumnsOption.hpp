#pragma once
// `--columns KEY=NAME[,KEY=NAME...]`: which input column plays which role, for any command
// whose input is a table (keys given by the caller, e.g. x, y, z for `strata sample`).


#include <map>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
} // namespace CLI

namespace strata::cli {

/// Column names by key (key as the caller spelled it, name as the user wrote it, trimmed).
using ColumnMap = std::map<std::string, std::string>;

/// Parse `text` ("x=E,y=N") against `allowedKeys` (keys matched ignoring ASCII case).
/// Throws CLI::ValidationError (a usage error, exit code 2) naming `option` and listing the
/// allowed keys for an unknown key, a pair without '=', an empty name or a repeated key.
ColumnMap parseColumnsOption(const std::string& text, const std::vector<std::string>& allowedKeys,
                             const std::string& option = "--columns");

/// Declare `option` on `app`, parsed with parseColumnsOption into `out` while the command
/// line is parsed (so mistakes are usage errors); `help` is prefixed to the list of keys.
CLI::Option* addColumnsOption(CLI::App& app, ColumnMap& out, std::vector<std::string> allowedKeys,
                              const std::string& help, const std::string& option = "--columns");

} // namespace strata::cli
