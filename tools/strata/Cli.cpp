#include "Cli.hpp"

#include "Command.hpp"
#include "CrashGuard.hpp"
#include "strata/io/ModelFormats.hpp"
#include "strata/util/Error.hpp"

#include <iostream>
#include <vector>

namespace strata::cli {

namespace {
// The one explicit table of subcommands (no self-registration).
const std::vector<Command>& commandTable() {
    static const std::vector<Command> table = {
        {"calc", "Run a map-algebra script over models (reclass, overlay, zonal, sections, ...)",
         declareCalc},
        {"convert", "Convert between voxel models (NetCDF, raw), SBRT stacks (NetCDF, GML), "
                    "QuadStacks and VTK",
         declareConvert},
        {"info", "Describe a model: grid, SRS, materials, stack statistics, memory", declareInfo},
        {"quadstack", "Build a QuadStack (quadtree-compressed stacks) from a model",
         declareQuadStack},
        {"render", "Render a preview image (PNG) of a model: OpenGL off screen (OSMesa) or CPU",
         declareRender},
        {"sample", "Look up the material at points read from a CSV file", declareSample},
        {"validate", "Validate a GML file offline against the ADE, CIS 1.1 and GML 3.2.1 "
                     "schemas, then check its consistency", declareValidate},
    };
    return table;
}

// The parsed subcommand of a command with subcommands of its own (quadstack build), if any.
CLI::App* nextParsed(CLI::App* app) {
    for (CLI::App* sub : app->get_subcommands())
        if (sub->parsed()) return sub;
    return nullptr;
}

CLI::App* deepestParsed(CLI::App* app) {
    while (CLI::App* next = nextParsed(app)) app = next;
    return app;
}
} // namespace

int runStrata(int argc, char** argv, std::ostream& out, std::ostream& err) {
    CLI::App app{"strata: layered geological volumes as Stack-Based Representations of Terrains "
                 "(SBRT).\nFormats follow from file extensions; every command has --help.",
                 "strata"};
    app.footer("Model formats (--format names, extensions, use):\n" + io::modelFormatsHelp());
    app.require_subcommand(1);
    app.set_version_flag("--version", "strata 0.1.0");
    std::vector<std::pair<CLI::App*, Runner>> runners;
    for (const auto& c : commandTable()) {
        auto* sub = app.add_subcommand(c.name, c.summary);
        runners.emplace_back(sub, c.declare(*sub));
    }
    if (argc <= 1) {
        err << app.help();
        return kExitUsage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        for (auto& [sub, run] : runners)
            if (sub->parsed()) {
                out << deepestParsed(sub)->help();
                return kExitOk;
            }
        out << app.help();
        return kExitOk;
    } catch (const CLI::CallForVersion&) {
        out << "strata 0.1.0\n";
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        std::string prefix = "strata";
        for (auto& [sub, run] : runners)
            if (sub->parsed())
                for (CLI::App* a = sub; a; a = nextParsed(a)) prefix += " " + a->get_name();
        err << prefix << ": error: " << e.what() << "\n"
            << "Run '" << prefix << " --help' for usage.\n";
        return kExitUsage;
    }
    for (auto& [sub, run] : runners) {
        if (!sub->parsed()) continue;
        setCrashCommand(sub->get_name());
        try {
            return run(Streams{out, err});
        } catch (const Error& e) {
            err << "strata " << sub->get_name() << ": error: " << e.what() << "\n";
            return kExitFailure;
        } catch (const std::bad_alloc&) {
            err << "strata " << sub->get_name() << ": error: out of memory\n";
            return kExitFailure;
        } catch (const std::exception& e) {
            err << "strata " << sub->get_name() << ": error: " << e.what() << "\n";
            return kExitFailure;
        }
    }
    return kExitUsage;
}

} // namespace strata::cli
