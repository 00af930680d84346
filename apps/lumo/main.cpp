// lumo: the command line over the libraries. Errors in the user's input print on stderr and
// exit 1; usage errors exit 2.
#include <cstdio>
#include <exception>

#include "Commands.h"
#include "lumo/core/Error.h"

int main(int argc, char** argv) {
    CLI::App app{"lumo: HDR image-based lighting renderer and VRML/X3D browser"};
    app.require_subcommand(1);
    CLI::App* hdr = app.add_subcommand("hdr", "HDR image tools");
    hdr->require_subcommand(1);
    lumo::app::addHdrInfoCommand(*hdr);
    lumo::app::addHdrConvertCommand(*hdr);
    lumo::app::addHdrAssembleCommand(*hdr);
    lumo::app::addHdrProjectCommand(*hdr);
    lumo::app::addHdrShCommand(*hdr);
    lumo::app::addHdrConvolveCommand(*hdr);
    lumo::app::addHdrLightsCommand(*hdr);
    lumo::app::addHdrSkyCommand(*hdr);
    lumo::app::addCompareCommand(app);
    lumo::app::addParseCommand(app);
    lumo::app::addConvertCommand(app);
    lumo::app::addDemoCommand(app);
    lumo::app::addTraceCommand(app);
    lumo::app::addRenderCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    } catch (const lumo::Error& e) {
        std::fprintf(stderr, "lumo: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lumo: internal error: %s\n", e.what());
        return 1;
    }
    return 0;
}
