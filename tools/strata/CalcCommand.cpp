// strata calc SCRIPT.sma | --expr 'STATEMENTS' [--set NAME=VALUE ...] [--dry-run]: map algebra.

#include "Command.hpp"
#include "CrashGuard.hpp"
#include "TerminalProgress.hpp"

#include "strata/script/Checker.hpp"
#include "strata/script/Functions.hpp"
#include "strata/script/Interpreter.hpp"
#include "strata/script/Parser.hpp"
#include "strata/util/Error.hpp"

#include <chrono>
#include <fstream>
#include <ostream>
#include <sstream>

namespace strata::cli {

namespace {
struct CalcArgs {
    std::optional<std::string> script;
    std::optional<std::string> expr;
    std::vector<std::string> sets;
    bool dryRun = false;
    unsigned threads = 0;
    bool quiet = false;
};

const char* kGrammar =
    "A script is statements, one per line (or separated by ';'); '#' starts a comment; a "
    "line break inside (), [] or {} continues the statement.\n"
    "  name = expression        assign\n"
    "  call(...)                run for its effect, e.g. save(...)\n"
    "Expressions: numbers (12, -0.5, 1e3), strings (\"zand fijn\", escapes \\n \\t \\\\ \\\" "
    "\\'), true/false, points (x, y) or (x, y, z), lists [a, b], dicts {\"from\": \"to\"}, "
    "variables, calls f(positional..., name = value...), if(condition, then, else), "
    "+ - * / (+ also joins strings), == != < <= > >=, and or not, in, not in.\n"
    "A material is named by a string: its name, or its source code (\"5\") when no material "
    "has that name; \"unknown\" is the unknown material. A new name in a result makes a new "
    "material.\n"
    "Rules (the last argument of overlay) are evaluated per piece of the split stacks: a, b, "
    "c ... are the operands' materials there, a.density a property value, e.g. "
    "if(b == \"water\", b, a).\n"
    "Everything is checked (names, arguments, types) before anything runs; --dry-run stops "
    "there. Full reference: docs/calc.md.\n\nFunctions:\n";

std::string readScript(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path + ": cannot open the script; expected a readable text file");
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad())
        throw IoError(path + ": read error");
    return s.str();
}

bool isName(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
        return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
            return false;
    return s != "and" && s != "or" && s != "not" && s != "in" && s != "true" && s != "false" &&
           s != "if";
}

std::map<std::string, script::Value> predefined(const std::vector<std::string>& sets) {
    std::map<std::string, script::Value> out;
    for (const auto& s : sets) {
        auto eq = s.find('=');
        std::string name = s.substr(0, eq);
        if (eq == std::string::npos || !isName(name))
            throw CLI::ValidationError("--set", "'" + s +
                                                    "' is not NAME=VALUE with NAME a "
                                                    "variable name (letters, digits, _)");
        out[name] = script::parseSetValue(std::string_view(s).substr(eq + 1));
    }
    return out;
}
} // namespace

Runner declareCalc(CLI::App& app) {
    auto a = std::make_shared<CalcArgs>();
    app.footer(kGrammar + script::functionHelp(script::standardFunctions()));
    auto* file = app.add_option("SCRIPT", a->script, "the map-algebra script to run (.sma)")
                     ->check(CLI::ExistingFile);
    auto* expr = app.add_option("--expr", a->expr,
                                "run these statements instead of a file "
                                "(';' or new lines between statements)");
    file->excludes(expr);
    app.add_option("--set", a->sets,
                   "predefine a variable: a number if VALUE reads as one, "
                   "else a string (repeatable), e.g. --set out=results")
        ->type_name("NAME=VALUE");
    app.add_flag("--dry-run", a->dryRun,
                 "check the whole script (names, arguments, types) "
                 "without computing anything");
    app.add_option("--threads", a->threads, "threads for the operators (0 = all cores)");
    app.add_flag("-q,--quiet", a->quiet, "no progress display and no summary");
    app.parse_complete_callback([a] {
        if (!a->script && !a->expr)
            throw CLI::RequiredError("SCRIPT or --expr (give a script file or statements)");
        predefined(a->sets); // NAME=VALUE mistakes are usage errors
    });
    return [a](const Streams& s) {
        auto t0 = std::chrono::steady_clock::now();
        std::string name = a->script ? *a->script : "<expr>";
        std::string text = a->script ? readScript(*a->script) : *a->expr;
        auto program = script::parseScript(text, name);
        auto vars = predefined(a->sets);
        const auto& registry = script::standardFunctions();
        auto types = script::checkProgram(program, registry, script::typesOf(vars));
        if (a->dryRun) {
            s.out << name << ": checked " << program.statements.size() << " statements";
            std::string list;
            for (const auto& [v, t] : types)
                if (!vars.count(v))
                    list += (list.empty() ? "" : ", ") + v + " (" + script::typeSetName(t) + ")";
            s.out << (list.empty() ? "" : "; variables: " + list) << "\n";
            return 0;
        }
        script::RunOptions options;
        options.out = &s.out;
        options.progress = terminalProgress(s.err, a->quiet);
        options.threads = a->threads;
        options.readScope = guardedRead; // a crash inside libhdf5 & co. names the loaded file
        script::runProgram(program, registry, std::move(vars), options);
        endProgress(s.err, a->quiet);
        double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!a->quiet) {
            std::ostringstream t;
            t.setf(std::ios::fixed);
            t.precision(2);
            t << seconds;
            s.err << "strata calc: " << name << ": " << program.statements.size()
                  << " statements in " << t.str() << " s\n";
        }
        return 0;
    };
}

} // namespace strata::cli
