#include "lumo/scene/VrmlParser.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lumo/scene/NodeCounter.h"

namespace lumo::scene {
namespace {

// Writes every call as one line, nodes indented by depth, so a test can compare the whole
// sequence.
class Recorder final : public ParserTarget {
public:
    std::string log;

    void beginNode(const NodeType& type, std::string_view defName,
                   const SourceLocation& location) override {
        line("node " + type.name + (defName.empty() ? "" : " DEF " + std::string(defName)) + " @" +
             std::to_string(location.line) + ":" + std::to_string(location.column));
        ++depth_;
    }
    void field(const FieldSpec& spec, const FieldValue& value, const SourceLocation&) override {
        line(spec.name + " " + fieldTypeName(value.type) + " x" + std::to_string(value.size()));
        values.push_back(value);
    }
    void beginNodeField(const FieldSpec& spec, const SourceLocation&) override {
        line(spec.name + ":");
        ++depth_;
    }
    void endNodeField() override { --depth_; }
    void endNode() override { --depth_; }
    void use(std::string_view name, const SourceLocation&) override {
        line("USE " + std::string(name));
    }
    void nullNode(const SourceLocation&) override { line("NULL"); }
    void route(std::string_view from, const FieldSpec& fromField, std::string_view to,
               const FieldSpec& toField, const SourceLocation&) override {
        line("ROUTE " + std::string(from) + "." + fromField.name + " " + std::string(to) + "." +
             toField.name);
    }
    void fieldDeclaration(const FieldSpec& spec, const SourceLocation&) override {
        line(std::string("declare ") + fieldAccessName(spec.access) + " " + spec.name);
    }
    void isConnection(const FieldSpec& spec, const FieldSpec& protoField,
                      const SourceLocation&) override {
        line(spec.name + " IS " + protoField.name);
    }
    void protoDeclaration(const NodeType& proto, const SourceLocation&) override {
        line("PROTO " + proto.name + " fields " + std::to_string(proto.fields.size()));
    }
    void beginProtoBody() override { ++depth_; }
    void endProtoBody() override { --depth_; }
    bool wantsProtoNodeDefaults() const override { return nodeDefaults; }
    void beginProtoNodeDefault(const FieldSpec& spec, const SourceLocation&) override {
        line("default " + spec.name + ":");
        ++depth_;
    }
    void endProtoNodeDefault() override { --depth_; }
    void externProtoDeclaration(const NodeType& proto, const std::vector<std::string>& urls,
                                const SourceLocation&) override {
        line("EXTERNPROTO " + proto.name + " urls " + std::to_string(urls.size()));
    }
    void profile(std::string_view name, const SourceLocation&) override {
        line("PROFILE " + std::string(name));
    }
    void component(std::string_view name, int level, const SourceLocation&) override {
        line("COMPONENT " + std::string(name) + ":" + std::to_string(level));
    }
    void meta(std::string_view key, std::string_view value, const SourceLocation&) override {
        line("META " + std::string(key) + "=" + std::string(value));
    }
    void unit(std::string_view category, std::string_view name, double factor,
              const SourceLocation&) override {
        line("UNIT " + std::string(category) + " " + std::string(name) + " " +
             std::to_string(factor));
    }

    std::vector<FieldValue> values;
    // Ask for the nodes of PROTO interface defaults (as GraphBuilder does).
    bool nodeDefaults = false;
    int depth() const { return depth_; }

private:
    void line(const std::string& text) { log += std::string(2 * depth_, ' ') + text + "\n"; }
    int depth_ = 0;
};

struct Parsed {
    ParseResult result;
    std::string log;
    std::vector<FieldValue> values;
    // All diagnostics, one per line, as lumo parse prints them.
    std::string diagnostics() const {
        std::string out;
        for (const Diagnostic& d : result.diagnostics) out += d.str() + "\n";
        return out;
    }
};

Parsed parse(const std::string& body, const char* header = "#VRML V2.0 utf8\n",
             bool nodeDefaults = false) {
    const std::string text = header + body;
    Recorder recorder;
    recorder.nodeDefaults = nodeDefaults;
    Parsed parsed;
    parsed.result = parseVrml(text, "room.wrl", recorder);
    parsed.log = recorder.log;
    parsed.values = recorder.values;
    EXPECT_EQ(recorder.depth(), 0) << "unbalanced calls";
    return parsed;
}

TEST(VrmlParser, ParsesNodesAndFields) {
    const Parsed p = parse("Transform { translation 1 2 3 scale 2 2 2 }\nSphere { radius 2.5 }\n");
    EXPECT_EQ(p.diagnostics(), "");
    EXPECT_EQ(p.log,
              "node Transform @2:1\n"
              "  translation SFVec3f x1\n"
              "  scale SFVec3f x1\n"
              "node Sphere @3:1\n"
              "  radius SFFloat x1\n");
    EXPECT_EQ(p.values[0].as<glm::vec3>(), glm::vec3(1, 2, 3));
    EXPECT_FLOAT_EQ(p.values[2].as<float>(), 2.5f);
    EXPECT_TRUE(p.result.ok());
}

TEST(VrmlParser, ParsesNestedNodesNullAndUse) {
    const Parsed p = parse(
        "DEF G Group { children [\n"
        "  Shape { appearance DEF A Appearance { material Material {} } geometry Box {} }\n"
        "  Shape { appearance USE A geometry NULL }\n"
        "] }\n"
        "USE G\n");
    EXPECT_EQ(p.diagnostics(), "");
    EXPECT_EQ(p.log,
              "node Group DEF G @2:7\n"
              "  children:\n"
              "    node Shape @3:3\n"
              "      appearance:\n"
              "        node Appearance DEF A @3:28\n"
              "          material:\n"
              "            node Material @3:50\n"
              "      geometry:\n"
              "        node Box @3:73\n"
              "    node Shape @4:3\n"
              "      appearance:\n"
              "        USE A\n"
              "      geometry:\n"
              "        NULL\n"
              "USE G\n");
}

TEST(VrmlParser, MfFieldsWithAndWithoutBrackets) {
    const Parsed p = parse(
        "Group { children Shape {} }\n"
        "Coordinate { point [ 0 0 0, 1 0 0 1 1 0 ] }\n"
        "Coordinate { point 4 5 6 }\n"
        "WorldInfo { info \"one\" }\n");
    EXPECT_EQ(p.diagnostics(), "");
    EXPECT_EQ(p.log,
              "node Group @2:1\n"
              "  children:\n"
              "    node Shape @2:18\n"
              "node Coordinate @3:1\n"
              "  point MFVec3f x3\n"
              "node Coordinate @4:1\n"
              "  point MFVec3f x1\n"
              "node WorldInfo @5:1\n"
              "  info MFString x1\n");
}

TEST(VrmlParser, ChecksRoutes) {
    const Parsed p = parse(
        "DEF T TimeSensor { loop TRUE }\n"
        "DEF I PositionInterpolator {}\n"
        "DEF X Transform {}\n"
        "ROUTE T.fraction_changed TO I.set_fraction\n"
        "ROUTE I.value_changed TO X.set_translation\n"
        "ROUTE X.translation_changed TO I.keyValue\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:7:1: ROUTE type mismatch: X.translation_changed is "
              "SFVec3f but I.keyValue is MFVec3f\n");
    EXPECT_NE(p.log.find("ROUTE T.fraction_changed I.set_fraction\n"), std::string::npos);
    EXPECT_NE(p.log.find("ROUTE I.value_changed X.translation\n"), std::string::npos);
}

TEST(VrmlParser, ReportsRouteToUndefinedOrMissingEvent) {
    const Parsed p = parse(
        "DEF T TimeSensor {}\n"
        "ROUTE T.time TO Nowhere.set_x\n"
        "ROUTE T.timex TO T.set_startTime\n"
        "ROUTE T.time TO T.cycleTime\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:3:17: ROUTE to undefined node name \"Nowhere\"\n"
              "room.wrl:4:9: TimeSensor T has no eventOut \"timex\"\n"
              "room.wrl:5:19: TimeSensor T has no eventIn \"cycleTime\"\n");
    EXPECT_EQ(p.result.errors, 3);
}

TEST(VrmlParser, WarnsOnUnknownNodeAndContinues) {
    const Parsed p = parse(
        "Group { children [ FancyNode { a [ 1 2 ] b Box { } } Shape { } ] }\n"
        "DEF F Fancy2 { }\n"
        "Sphere { }\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:2:20: warning: unknown node type \"FancyNode\", skipped\n"
              "room.wrl:3:7: warning: unknown node type \"Fancy2\", skipped\n");
    EXPECT_TRUE(p.result.ok());
    EXPECT_EQ(p.result.warnings, 2);
    EXPECT_EQ(p.log,
              "node Group @2:1\n"
              "  children:\n"
              "    node Shape @2:54\n"
              "node Sphere @4:1\n");
}

TEST(VrmlParser, WarnsOnUnknownFieldAndSkipsItsValue) {
    const Parsed p = parse(
        "Transform { foo 1 2 3 translation 1 0 0 bar [ 1, 2 ] baz \"s\" qux Box { size 1 1 1 }\n"
        "  metadata NULL children [] }\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:2:13: warning: unknown field Transform.foo, skipped\n"
              "room.wrl:2:41: warning: unknown field Transform.bar, skipped\n"
              "room.wrl:2:54: warning: unknown field Transform.baz, skipped\n"
              "room.wrl:2:62: warning: unknown field Transform.qux, skipped\n"
              "room.wrl:3:3: warning: unknown field Transform.metadata, skipped\n");
    EXPECT_EQ(p.log,
              "node Transform @2:1\n"
              "  translation SFVec3f x1\n"
              "  children:\n");
}

TEST(VrmlParser, WrongFieldTypeIsAnErrorAndTheNodeIsSkipped) {
    const Parsed p = parse(
        "Transform { translation 0 0 children [ Shape {} ] }\n"
        "Sphere { radius TRUE }\n"
        "Box { }\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:2:29: Transform.translation: expected a number, got \"children\"\n"
              "room.wrl:3:17: Sphere.radius: expected a number, got \"TRUE\"\n");
    EXPECT_EQ(p.result.errors, 2);
    EXPECT_FALSE(p.result.fatal);
    EXPECT_EQ(p.log, "node Transform @2:1\nnode Sphere @3:1\nnode Box @4:1\n");
}

TEST(VrmlParser, ErrorAtTheClosingBraceKeepsTheNextNode) {
    const Parsed p = parse("Transform { children [ Box { size 1 1 } ] }\nCone {}\n");
    EXPECT_EQ(p.diagnostics(), "room.wrl:2:39: Box.size: expected a number, got \"}\"\n");
    EXPECT_NE(p.log.find("node Cone @3:1"), std::string::npos);
}

TEST(VrmlParser, ReportsLineAndColumnOnUnterminatedNode) {
    const Parsed p = parse("Group {\n  children [ Transform { translation 1 2 3 ]\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:3:44: Transform: expected a field name or \"}\", got "
              "\"]\"\n"
              "room.wrl:4:1: Transform: expected \"}\" to close the \"{\" at 3:24, got end of "
              "file\n");
}

TEST(VrmlParser, ReportsUnterminatedNodeOnce) {
    const Parsed p = parse("Group { children [ Group { children [ Shape {\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:3:1: Shape: expected \"}\" to close the \"{\" at 2:45, got end of file\n");
}

TEST(VrmlParser, UseOfUndefinedName) {
    const Parsed p = parse("DEF A Box {}\nShape { geometry USE B }\nUSE A\n");
    EXPECT_EQ(p.diagnostics(), "room.wrl:3:22: USE of undefined node name \"B\"\n");
    EXPECT_NE(p.log.find("USE A"), std::string::npos);
}

TEST(VrmlParser, EventsCannotHaveValues) {
    const Parsed p = parse("Group { addChildren [] }\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:2:9: Group.addChildren is an eventIn and cannot have a value\n");
}

TEST(VrmlParser, ExtensionNodes) {
    const Parsed p = parse(
        "Shape {\n"
        "  appearance Appearance {\n"
        "    texture HDRICubeMapTexture { urlRight \"r.hdr\" urlleft \"l.hdr\" exposure 1.5 }\n"
        "    texgen TexGen { mode \"SPHERE_MAP\" }\n"
        "  }\n"
        "  geometry Teapot {}\n"
        "}\n"
        "HDRImageTexture { url \"sky.hdr\" }\n");
    EXPECT_EQ(p.diagnostics(), "");
    EXPECT_EQ(p.log,
              "node Shape @2:1\n"
              "  appearance:\n"
              "    node Appearance @3:14\n"
              "      texture:\n"
              "        node HDRICubeMapTexture @4:13\n"
              "          urlright MFString x1\n"
              "          urlleft MFString x1\n"
              "          exposure SFFloat x1\n"
              "      texgen:\n"
              "        node TexGen @5:12\n"
              "          mode SFString x1\n"
              "  geometry:\n"
              "    node Teapot @7:12\n"
              "node HDRImageTexture @9:1\n"
              "  url MFString x1\n");
}

TEST(VrmlParser, ProtoDeclarationAndInstance) {
    const Parsed p = parse(
        "PROTO Ball [ field SFFloat r 1 exposedField SFColor c 1 0 0 eventIn SFBool go\n"
        "            field SFNode extra NULL ] {\n"
        "  DEF S Shape { appearance Appearance { material Material { diffuseColor IS c } }\n"
        "                geometry Sphere { radius IS r } }\n"
        "}\n"
        "DEF B Ball { r 2 c 0 1 0 }\n"
        "Ball { }\n"
        "Ball { nope 1 }\n");
    EXPECT_EQ(p.diagnostics(), "room.wrl:9:8: warning: unknown field Ball.nope, skipped\n");
    EXPECT_EQ(p.log,
              "PROTO Ball fields 4\n"
              "  node Shape DEF S @4:9\n"
              "    appearance:\n"
              "      node Appearance @4:28\n"
              "        material:\n"
              "          node Material @4:50\n"
              "            diffuseColor IS c\n"
              "    geometry:\n"
              "      node Sphere @5:26\n"
              "        radius IS r\n"
              "node Ball DEF B @7:7\n"
              "  r SFFloat x1\n"
              "  c SFColor x1\n"
              "node Ball @8:1\n"
              "node Ball @9:1\n");
    EXPECT_EQ(p.result.declaredTypes.size(), 1u);
}

// Found by fuzz_vrml_parser: a node default that fails part-way (here the "node" go, then a
// "]" where its "{" belongs) must still close the node field it opened.
TEST(VrmlParser, FailedProtoNodeDefaultKeepsCallsBalanced) {
    const Parsed p = parse(
        "PROTO Ball [ field SFFloat r 1 field SFNode SFBool go ] \"e.wrl#E\"\n"
        "DEF B Ball { r 2 }\n"
        "Shape { }\n",
        "#VRML V2.0 utf8\n", true);
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:2:52: warning: unknown node type \"go\", skipped\n"
              "room.wrl:2:55: expected \"{\", got \"]\"\n"
              "room.wrl:3:7: warning: unknown node type \"Ball\", skipped\n");
    EXPECT_EQ(p.log,
              "default SFBool:\n"
              "  SFBool:\n"
              "node Shape @4:1\n");
}

TEST(VrmlParser, ProtoBodyHasItsOwnScopeAndChecksIs) {
    const Parsed p = parse(
        "DEF Outer Group {}\n"
        "PROTO P [ field SFInt32 n 0 ] { Group { children USE Outer }\n"
        "  Sphere { radius IS n } Box { size IS missing } }\n"
        "Transform { translation IS n }\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:3:54: USE of undefined node name \"Outer\"\n"
              "room.wrl:4:22: Sphere.radius is SFFloat but P.n is SFInt32\n"
              "room.wrl:4:40: PROTO P has no field \"missing\"\n"
              "room.wrl:5:25: IS outside a PROTO body\n");
}

TEST(VrmlParser, ExternProtoAndRouteToProtoInstance) {
    const Parsed p = parse(
        "EXTERNPROTO Lamp [ exposedField SFBool on eventOut SFTime t ] [\"lamp.wrl#Lamp\", "
        "\"urn:x\"]\n"
        "DEF L Lamp { on FALSE }\n"
        "DEF T TimeSensor {}\n"
        "ROUTE L.t TO T.set_startTime\n");
    EXPECT_EQ(p.diagnostics(), "");
    EXPECT_EQ(p.log,
              "EXTERNPROTO Lamp urls 2\n"
              "node Lamp DEF L @3:7\n"
              "  on SFBool x1\n"
              "node TimeSensor DEF T @4:7\n"
              "ROUTE L.t T.startTime\n");
}

TEST(VrmlParser, ScriptKeepsItsFieldsAndUrl) {
    const Parsed p = parse(
        "DEF S Script {\n"
        "  eventIn SFFloat set_f field SFNode target USE M eventOut SFVec3f out\n"
        "  field MFInt32 n [1 2] url \"javascript: function set_f(v) {}\" }\n"
        "DEF M Material {}\n",
        "#VRML V2.0 utf8\nDEF M Material {}\n");
    EXPECT_EQ(p.diagnostics(), "");
    EXPECT_EQ(p.log,
              "node Material DEF M @2:7\n"
              "node Script DEF S @3:7\n"
              "  declare eventIn set_f\n"
              "  declare field target\n"
              "  target:\n"
              "    USE M\n"
              "  declare eventOut out\n"
              "  declare field n\n"
              "  n MFInt32 x2\n"
              "  url MFString x1\n"
              "node Material DEF M @6:7\n");
}

TEST(VrmlParser, X3dHeaderStatements) {
    const Parsed p = parse(
        "PROFILE Interchange\nCOMPONENT Lighting:3\nMETA \"author\" \"me\"\n"
        "UNIT length centimeter 0.01\nShape { geometry Box { size 1 1 1 } }\n"
        "DEF T TimeSensor { loop true }\n",
        "#X3D V3.3 utf8\n");
    EXPECT_EQ(p.diagnostics(), "");
    EXPECT_EQ(p.log,
              "PROFILE Interchange\nCOMPONENT Lighting:3\nMETA author=me\n"
              "UNIT length centimeter 0.010000\n"
              "node Shape @6:1\n  geometry:\n    node Box @6:18\n      size SFVec3f x1\n"
              "node TimeSensor DEF T @7:7\n  loop SFBool x1\n");
    EXPECT_EQ(p.result.variant, Variant::X3d33);
}

TEST(VrmlParser, DefInsideSkippedNodeStillNamesANode) {
    const Parsed p = parse(
        "Group { children Fancy { inner DEF Hidden Transform {} } }\n"
        "DEF T TimeSensor {}\n"
        "ROUTE T.fraction_changed TO Hidden.set_x\n"
        "Shape { geometry USE Hidden }\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:2:18: warning: unknown node type \"Fancy\", skipped\n"
              "room.wrl:4:1: warning: ROUTE T.fraction_changed TO Hidden.set_x involves a node "
              "of unknown type, not checked\n");
    EXPECT_TRUE(p.result.ok());
}

TEST(VrmlParser, X3dNamesAndUnsupportedTypes) {
    const Parsed p = parse(
        "Switch { whichChoice 0 children [ Box {} ] }\n"
        "DEF S Script { inputOnly SFMatrix4f m initializeOnly SFVec4f v 0 0 0 1 "
        "inputOutput SFFloat f 1 }\n"
        "DEF V Viewpoint {}\n"
        "ROUTE V.matrix_changed TO S.m\n",
        "#X3D V3.2 utf8\n");
    EXPECT_EQ(p.diagnostics(),
              "room.wrl:3:26: warning: field type SFMatrix4f is not supported yet, field \"m\" "
              "skipped\n"
              "room.wrl:3:54: warning: field type SFVec4f is not supported yet, field \"v\" "
              "skipped\n"
              "room.wrl:5:9: warning: Viewpoint V has no eventOut \"matrix_changed\" that lumo "
              "knows, ROUTE not checked\n");
    EXPECT_NE(p.log.find("  choice:\n    node Box"), std::string::npos);
    EXPECT_NE(p.log.find("  f SFFloat x1\n"), std::string::npos);
}

TEST(VrmlParser, BadHeaderIsFatal) {
    const Parsed p = parse("Box {}\n", "#VRML V1.0 ascii\n");
    EXPECT_TRUE(p.result.fatal);
    EXPECT_EQ(p.result.errors, 1);
    EXPECT_EQ(p.log, "");
}

TEST(VrmlParser, DepthLimitStopsHostileNesting) {
    std::string deep;
    for (int i = 0; i < 100000; ++i) deep += "Group { children ";
    ParserLimits limits;
    limits.maxDepth = 64;
    NodeCounter counter;
    const std::string text = "#VRML V2.0 utf8\n" + deep;
    const ParseResult result = parseVrml(text, "deep.wrl", counter, limits);
    EXPECT_TRUE(result.fatal);
    ASSERT_FALSE(result.diagnostics.empty());
    EXPECT_EQ(result.diagnostics.back().str(), "deep.wrl:2:1089: nodes nested deeper than 64");
    EXPECT_EQ(counter.statistics().nodes, 64);
}

TEST(VrmlParser, CountsStatistics) {
    NodeCounter counter;
    const std::string text =
        "#VRML V2.0 utf8\nPROTO P [ field SFFloat r 1 ] { Sphere { radius IS r } }\n"
        "DEF A Transform { children [ P {} P {} DEF B Shape {} USE B ] }\n"
        "DEF T TimeSensor {} ROUTE T.time TO T.set_startTime\n";
    const ParseResult result = parseVrml(text, "c.wrl", counter);
    EXPECT_TRUE(result.ok());
    const NodeStatistics& s = counter.statistics();
    EXPECT_EQ(s.nodes, 6);
    EXPECT_EQ(s.defs, 3);
    EXPECT_EQ(s.uses, 1);
    EXPECT_EQ(s.protos, 1);
    EXPECT_EQ(s.routes, 1);
    EXPECT_EQ(s.isConnections, 1);
    EXPECT_EQ(s.nodesByType.at("proto:P"), 2);
    EXPECT_EQ(s.json(),
              "{\"nodes\":6,\"def\":3,\"use\":1,\"proto\":1,\"externproto\":0,\"route\":1,"
              "\"is\":1,\"depth\":2,\"types\":{\"proto:P\":2,\"Shape\":1,\"Sphere\":1,"
              "\"TimeSensor\":1,\"Transform\":1}}");
}

}  // namespace
}  // namespace lumo::scene
