// Shared by the scene-parser fuzz targets (fuzz_vrml_parser, fuzz_x3d_xml): the ParserTarget that
// checks every begin has its end, the limits the targets parse under, and the decoding of the
// raw input into scene text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>

#include "lumo/core/Error.h"
#include "lumo/scene/ParserTarget.h"
#include "lumo/scene/SceneSource.h"
#include "lumo/scene/VrmlParser.h"

namespace lumo::fuzz {

// Checks that every begin has its end (aborts on an unbalanced end), and touches every value.
// With protoNodeDefaults it also asks for the nodes of PROTO interface defaults, as GraphBuilder
// does (both scene-parser targets do; VrmlParser_test.FailedProtoNodeDefaultKeepsCallsBalanced
// holds what it found first).
class BalanceChecker final : public scene::ParserTarget {
public:
    explicit BalanceChecker(bool protoNodeDefaults) : protoNodeDefaults_(protoNodeDefaults) {}
    void beginNode(const scene::NodeType&, std::string_view, const SourceLocation&) override {
        ++depth_;
    }
    void field(const scene::FieldSpec&, const scene::FieldValue& value,
               const SourceLocation&) override {
        volatile std::size_t sink = value.size();
        (void)sink;
    }
    void beginNodeField(const scene::FieldSpec&, const SourceLocation&) override { ++depth_; }
    void endNodeField() override { leave(); }
    void endNode() override { leave(); }
    void use(std::string_view, const SourceLocation&) override {}
    void route(std::string_view, const scene::FieldSpec&, std::string_view, const scene::FieldSpec&,
               const SourceLocation&) override {}
    void beginProtoBody() override { ++depth_; }
    void endProtoBody() override { leave(); }
    bool wantsProtoNodeDefaults() const override { return protoNodeDefaults_; }
    void beginProtoNodeDefault(const scene::FieldSpec&, const SourceLocation&) override {
        ++depth_;
    }
    void endProtoNodeDefault() override { leave(); }
    int depth() const { return depth_; }

private:
    void leave() {
        if (--depth_ < 0) std::abort();
    }
    bool protoNodeDefaults_;
    int depth_ = 0;
};

// Small limits, so that a fuzzer's memory and time limits catch allocations and work sized by a
// number in the input rather than by the input itself.
inline scene::ParserLimits fuzzParserLimits() {
    scene::ParserLimits limits;
    limits.maxDepth = 64;
    limits.maxNodes = 1 << 16;
    limits.field.maxElements = 1 << 20;
    limits.field.maxImagePixels = 1 << 20;
    return limits;
}

// The input as scene text (gzip inflated, BOM dropped, at most 16 MiB); false when it is not.
inline bool fuzzSceneText(const std::uint8_t* data, std::size_t size, const char* name,
                          std::string& text) {
    try {
        text = scene::decodeSceneBytes(std::span<const std::uint8_t>(data, size), name,
                                       std::uint64_t{16} << 20);
        return true;
    } catch (const Error&) {
        return false;
    }
}

// Parses `text` with `parse` into a fresh BalanceChecker and aborts if the calls do not balance.
template <typename Parse>
void parseBalanced(Parse parse, const std::string& text, bool protoNodeDefaults) {
    BalanceChecker checker(protoNodeDefaults);
    parse(text, checker);
    if (checker.depth() != 0) std::abort();
}

}  // namespace lumo::fuzz
