// Each subcommand registers itself on the CLI11 app and fills its own options struct; running
// it is a call into the libraries. No globals: the options live as long as the app.
#pragma once

#include <CLI/CLI.hpp>

namespace lumo::app {

// Subcommands hold their options in objects owned by `app` (via callbacks capturing a
// shared_ptr), so main only wires them up.
// `lumo hdr ...`: each takes the `hdr` group (one line per subcommand, in main.cpp's order).
void addHdrInfoCommand(CLI::App& hdr);      // HdrInfoConvertCommands.cpp
void addHdrConvertCommand(CLI::App& hdr);   // HdrInfoConvertCommands.cpp
void addHdrAssembleCommand(CLI::App& hdr);  // HdrAssembleCommand.cpp
void addHdrProjectCommand(CLI::App& hdr);   // HdrProjectCommand.cpp
void addHdrShCommand(CLI::App& hdr);        // HdrShCommand.cpp
void addHdrConvolveCommand(CLI::App& hdr);  // HdrConvolveCommand.cpp
void addHdrLightsCommand(CLI::App& hdr);    // HdrLightsCommand.cpp
void addHdrSkyCommand(CLI::App& hdr);       // HdrSkyCommand.cpp

void addCompareCommand(CLI::App& app);  // lumo compare
void addParseCommand(CLI::App& app);    // lumo parse (ParseCommand.cpp)
void addConvertCommand(CLI::App& app);  // lumo convert (ConvertCommand.cpp)
void addDemoCommand(CLI::App& app);     // lumo demo
void addTraceCommand(CLI::App& app);    // lumo trace (TraceCommand.cpp)
void addRenderCommand(CLI::App& app);   // lumo render (RenderCommand.cpp)

}  // namespace lumo::app
