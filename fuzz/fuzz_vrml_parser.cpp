// libFuzzer target for the VRML97 / X3D classic parser (lumo::scene::parseVrml). Any input must
// parse to diagnostics: never a crash, a hang, a sanitizer report, unbalanced target calls, or
// an allocation sized by a number in the input rather than by the input itself.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>

#include "lumo/core/Error.h"
#include "lumo/scene/NodeCounter.h"
#include "lumo/scene/SceneSource.h"
#include "lumo/scene/VrmlParser.h"

namespace {

// Counts and checks that every begin has its end.
class BalanceChecker final : public lumo::scene::ParserTarget {
public:
    void beginNode(const lumo::scene::NodeType&, std::string_view,
                   const lumo::SourceLocation&) override {
        ++depth_;
    }
    void field(const lumo::scene::FieldSpec&, const lumo::scene::FieldValue& value,
               const lumo::SourceLocation&) override {
        volatile std::size_t sink = value.size();
        (void)sink;
    }
    void beginNodeField(const lumo::scene::FieldSpec&, const lumo::SourceLocation&) override {
        ++depth_;
    }
    void endNodeField() override { leave(); }
    void endNode() override { leave(); }
    void use(std::string_view, const lumo::SourceLocation&) override {}
    void route(std::string_view, const lumo::scene::FieldSpec&, std::string_view,
               const lumo::scene::FieldSpec&, const lumo::SourceLocation&) override {}
    void beginProtoBody() override { ++depth_; }
    void endProtoBody() override { leave(); }
    int depth() const { return depth_; }

private:
    void leave() {
        if (--depth_ < 0) std::abort();
    }
    int depth_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text;
    try {
        text = lumo::scene::decodeSceneBytes(std::span<const std::uint8_t>(data, size), "fuzz.wrl",
                                             std::uint64_t{16} << 20);
    } catch (const lumo::Error&) {
        return 0;
    }
    lumo::scene::ParserLimits limits;
    limits.maxDepth = 64;
    limits.maxNodes = 1 << 16;
    limits.field.maxElements = 1 << 20;
    limits.field.maxImagePixels = 1 << 20;
    BalanceChecker checker;
    lumo::scene::parseVrml(text, "fuzz.wrl", checker, limits);
    if (checker.depth() != 0) std::abort();
    // Without a header the parser stops at once; try the body as VRML97 and X3D too.
    for (const char* header : {"#VRML V2.0 utf8\n", "#X3D V3.3 utf8\n"}) {
        BalanceChecker again;
        lumo::scene::parseVrml(header + text, "fuzz.wrl", again, limits);
        if (again.depth() != 0) std::abort();
    }
    return 0;
}
