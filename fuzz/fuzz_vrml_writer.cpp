// libFuzzer target for the VRML97 / X3D classic writer (lumo::scene::writeVrml): any input that
// parses without error must go parse -> write -> parse to the same graph (GraphCompare.h, the
// writer's round-trip test), and writing that graph again must give the same text. A writer
// error (lumo::Error: what VRML cannot spell, such as a USE hidden by a later DEF) is allowed;
// a crash, a sanitizer report or a graph that does not come back is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../libs/scene/tests/GraphCompare.h"
#include "ParserFuzzSupport.h"
#include "lumo/core/Error.h"
#include "lumo/scene/SceneGraph.h"
#include "lumo/scene/VrmlWriter.h"

namespace {

void roundTrip(const std::string& text, lumo::scene::WriteEncoding encoding) {
    using namespace lumo::scene;
    SceneGraphOptions options;
    options.parser = lumo::fuzz::fuzzParserLimits();
    options.expandProtos = false;  // as the corpus round trip: the writer writes the instances
    const LoadedSceneGraph first = loadSceneGraphFromText(text, "fuzz.wrl", options);
    if (first.parse.fatal || !first.parse.ok()) return;
    VrmlWriteOptions write;
    write.encoding = encoding;
    write.extensionProtos = false;
    std::string written;
    try {
        written = writeVrml(first.graph, write);
    } catch (const lumo::Error&) {
        return;
    }
    const LoadedSceneGraph second = loadSceneGraphFromText(written, "fuzz.written", options);
    const std::string difference = test::GraphComparison(first.graph, second.graph).compare();
    if (second.parse.errors != 0 || !difference.empty()) {
        std::fprintf(stderr, "round trip differs: %s\n--- written ---\n%s\n", difference.c_str(),
                     written.c_str());
        std::abort();
    }
    if (writeVrml(second.graph, write) != written) {
        std::fprintf(stderr, "writing the re-parsed graph gives other text\n");
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text;
    if (!lumo::fuzz::fuzzSceneText(data, size, "fuzz.wrl", text)) return 0;
    if (!text.starts_with("#")) text = "#VRML V2.0 utf8\n" + text;
    roundTrip(text, lumo::scene::WriteEncoding::Vrml97);
    roundTrip(text, lumo::scene::WriteEncoding::X3dClassic);
    return 0;
}
