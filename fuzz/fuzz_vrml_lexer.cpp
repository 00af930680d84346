// libFuzzer target for the VRML97 / X3D classic lexer and field-value reader (lumo::scene).
// Any input must tokenise or raise lumo::Error: never a crash, a hang, a sanitizer report, or an
// allocation sized by a number in the input rather than by the input itself.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "lumo/core/Error.h"
#include "lumo/scene/FieldValue.h"
#include "lumo/scene/Lexer.h"
#include "lumo/scene/SceneSource.h"

namespace {

using lumo::scene::FieldType;
using lumo::scene::Lexer;
using lumo::scene::TokenKind;

void tokeniseAll(const std::string& text) {
    Lexer lexer(text, "fuzz.wrl");
    try {
        lexer.readHeader();
    } catch (const lumo::Error&) {
    }
    // A lexical error leaves the lexer past the bad text, so this loop always ends.
    while (true) {
        try {
            if (lexer.next().kind == TokenKind::End) break;
        } catch (const lumo::Error&) {
        }
    }
}

void readValues(const std::string& text) {
    constexpr FieldType kTypes[] = {FieldType::MFFloat, FieldType::MFString, FieldType::SFImage,
                                    FieldType::SFRotation};
    lumo::scene::FieldLimits limits;
    limits.maxElements = 1 << 20;
    limits.maxImagePixels = 1 << 20;
    Lexer lexer(text, "fuzz.wrl");
    try {
        lexer.readHeader();
    } catch (const lumo::Error&) {
    }
    for (std::size_t i = 0;; ++i) {
        try {
            if (lexer.peek().kind == TokenKind::End) break;
            const lumo::scene::FieldValue v =
                lumo::scene::readFieldValue(lexer, kTypes[i % 4], "Fuzz.field", limits);
            volatile std::size_t sink = v.size();
            (void)sink;
        } catch (const lumo::Error&) {
            // Skip one token (or the bad text) so that every failure makes progress.
            try {
                lexer.next();
            } catch (const lumo::Error&) {
            }
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text;
    try {
        text = lumo::scene::decodeSceneBytes(std::span<const std::uint8_t>(data, size), "fuzz.wrl",
                                             std::uint64_t{16} << 20);
    } catch (const lumo::Error&) {
        return 0;
    }
    tokeniseAll(text);
    readValues(text);
    return 0;
}
