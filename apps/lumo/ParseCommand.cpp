// lumo parse FILE: checks a VRML97 / X3D classic file and prints its statistics. Warnings and
// errors go to stderr as file:line:col: message; any error makes the exit status 1.
#include <cstdio>
#include <memory>
#include <string>

#include "Commands.h"
#include "lumo/core/Error.h"
#include "lumo/scene/NodeCounter.h"
#include "lumo/scene/VrmlParser.h"

namespace lumo::app {
namespace {

struct ParseCliOptions {
    std::string file;
    bool json = false;
};

void runParse(const ParseCliOptions& options) {
    scene::NodeCounter counter;
    const scene::ParseResult result = scene::parseVrmlFile(options.file, counter);
    for (const scene::Diagnostic& diagnostic : result.diagnostics)
        std::fprintf(stderr, "%s\n", diagnostic.str().c_str());
    const int shown = static_cast<int>(result.diagnostics.size());
    if (shown < result.warnings + result.errors)
        std::fprintf(stderr, "(%d more diagnostics not shown)\n",
                     result.warnings + result.errors - shown);
    if (options.json)
        std::printf("%s\n", counter.statistics().json().c_str());
    else
        std::fputs(counter.statistics().text().c_str(), stdout);
    std::fflush(stdout);
    if (!result.ok())
        throw Error(options.file + ": " + std::to_string(result.errors) + " error(s), " +
                    std::to_string(result.warnings) + " warning(s)" +
                    (result.fatal ? ", parse stopped" : ""));
}

}  // namespace

void addParseCommand(CLI::App& app) {
    auto options = std::make_shared<ParseCliOptions>();
    CLI::App* cmd = app.add_subcommand(
        "parse",
        "Check a VRML97 / X3D classic scene (.wrl, .wrl.gz, .x3dv): diagnostics on stderr, "
        "node statistics on stdout");
    cmd->add_option("file", options->file, "Scene file")->required()->check(CLI::ExistingFile);
    cmd->add_flag("--json", options->json, "Print the statistics as JSON");
    cmd->callback([options] { runParse(*options); });
}

}  // namespace lumo::app
