#include "ColumnsOption.hpp"

#include <CLI/CLI.hpp>

#include "strata/util/Text.hpp"

namespace strata::cli {

namespace {

std::string keyList(const std::vector<std::string>& keys) {
    std::string out;
    for (const auto& k : keys)
        out += (out.empty() ? "" : ", ") + k;
    return out;
}

} // namespace

ColumnMap parseColumnsOption(const std::string& text, const std::vector<std::string>& allowedKeys,
                             const std::string& option) {
    const std::string expected =
        "; expected KEY=NAME[,KEY=NAME...] with KEY one of " + keyList(allowedKeys);
    ColumnMap out;
    std::size_t begin = 0;
    for (;;) {
        const std::size_t end = std::min(text.find(',', begin), text.size());
        const std::string pair = trimBlanks(std::string_view(text).substr(begin, end - begin));
        const std::size_t eq = pair.find('=');
        if (eq == std::string::npos)
            throw CLI::ValidationError(option, "'" + pair + "' has no '='" + expected);
        const std::string key = asciiLower(trimBlanks(std::string_view(pair).substr(0, eq)));
        const std::string name = trimBlanks(std::string_view(pair).substr(eq + 1));
        const std::string* allowed = nullptr;
        for (const auto& k : allowedKeys)
            if (asciiLower(k) == key)
                allowed = &k;
        if (!allowed)
            throw CLI::ValidationError(option, "unknown key '" + key + "'" + expected);
        if (name.empty())
            throw CLI::ValidationError(option,
                                       "key '" + key + "' has an empty column name" + expected);
        if (!out.emplace(*allowed, name).second)
            throw CLI::ValidationError(option, "key '" + key + "' is given twice" + expected);
        if (end == text.size())
            return out;
        begin = end + 1;
    }
}

CLI::Option* addColumnsOption(CLI::App& app, ColumnMap& out, std::vector<std::string> allowedKeys,
                              const std::string& help, const std::string& option) {
    const std::string description =
        help + " (KEY=NAME[,KEY=NAME...], KEY one of " + keyList(allowedKeys) + ")";
    return app
        .add_option_function<std::string>(
            option,
            [&out, keys = std::move(allowedKeys), option](const std::string& text) {
                out = parseColumnsOption(text, keys, option);
            },
            description)
        ->type_name("KEY=NAME,...");
}

} // namespace strata::cli
