// libFuzzer target for the VRML97 / X3D classic parser (lumo::scene::parseVrml). Any input must
// parse to diagnostics: never a crash, a hang, a sanitizer report, unbalanced target calls, or
// an allocation sized by a number in the input rather than by the input itself.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ParserFuzzSupport.h"
#include "lumo/scene/VrmlParser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text;
    if (!lumo::fuzz::fuzzSceneText(data, size, "fuzz.wrl", text)) return 0;
    const lumo::scene::ParserLimits limits = lumo::fuzz::fuzzParserLimits();
    const auto parse = [&](const std::string& t, lumo::scene::ParserTarget& target) {
        lumo::scene::parseVrml(t, "fuzz.wrl", target, limits);
    };
    lumo::fuzz::parseBalanced(parse, text, true);
    // Without a header the parser stops at once; try the body as VRML97 and X3D too.
    for (const char* header : {"#VRML V2.0 utf8\n", "#X3D V3.3 utf8\n"})
        lumo::fuzz::parseBalanced(parse, header + text, true);
    return 0;
}
