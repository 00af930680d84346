#include "lumo/scene/VrmlWriter.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "GraphCompare.h"
#include "TestSupport.h"
#include "lumo/core/Error.h"

namespace lumo::scene {
namespace {

SceneGraphOptions unexpanded() {
    SceneGraphOptions options;
    options.expandProtos = false;
    return options;
}

std::string diagnosticsOf(const SceneGraph& graph) {
    std::string text;
    for (const Diagnostic& d : graph.diagnostics) text += d.str() + "\n";
    return text;
}

// Parses `text` (no expansion), failing the test on any diagnostic.
LoadedSceneGraph parsed(const std::string& text, const std::string& name = "w.wrl",
                        const SceneGraphOptions& options = unexpanded()) {
    LoadedSceneGraph loaded = loadSceneGraphFromText(text, name, options);
    EXPECT_EQ(diagnosticsOf(loaded.graph), "") << text;
    return loaded;
}

// parse -> write -> parse: the graphs must be identical and the second write textually equal.
std::string expectRoundTrip(const std::string& text, const VrmlWriteOptions& options = {}) {
    const LoadedSceneGraph first = parsed(text);
    const std::string written = writeVrml(first.graph, options);
    const LoadedSceneGraph second = parsed(written, "w2.wrl");
    EXPECT_EQ(test::GraphComparison(first.graph, second.graph).compare(), "") << written;
    EXPECT_EQ(writeVrml(second.graph, options), written);
    return written;
}

const Node& root(const SceneGraph& graph, std::size_t i) {
    return graph.node(graph.roots.at(i));
}

// One PROTO field per non-node field type; the instance's values are set in code, so the test
// controls every bit, then written, parsed back and compared bit for bit.
TEST(VrmlWriter, EveryFieldTypeRoundTripsBitExactly) {
    std::string interface;
    std::string instance;
    // SF values need a default in the interface; these are replaced below.
    const char* sfDefaults[] = {"FALSE", "0",       "0",     "0",       "0",    "0 0",  "0 0 0",
                                "0 0 0", "0 0 1 0", "0 0 0", "0 0 0 0", "\"\"", "0 0 0"};
    int sf = 0;
    for (int t = 0; t <= static_cast<int>(FieldType::MFImage); ++t) {
        const FieldType type = static_cast<FieldType>(t);
        interface += std::string("  exposedField ") + fieldTypeName(type) + " f" +
                     std::to_string(t) + " " +
                     (isMultiple(type) ? std::string("[]") : sfDefaults[sf++]) + "\n";
        instance += " f" + std::to_string(t) + " " +
                    (isMultiple(type) ? std::string("[]") : sfDefaults[sf - 1]);
    }
    LoadedSceneGraph source = parsed("#X3D V3.2 utf8\nPROFILE Immersive\nPROTO P [\n" + interface +
                                         "] { Group { } }\nP {" + instance + " }\n",
                                     "w.x3dv");
    Node& node = source.graph.nodes[source.graph.roots.at(0).index];
    const float minusZero = -0.0f;
    const float denormal = std::numeric_limits<float>::denorm_min();
    const float floatMax = std::numeric_limits<float>::max();
    const std::vector<float> floats = {0.1f,      1e-30f,      minusZero, denormal,    floatMax,
                                       -floatMax, 16777217.0f, 0.3f,      1.0f / 3.0f, 123456.789f};
    const std::vector<double> doubles = {0.1, 1e-30, -0.0, 1e300, 4.9e-324, 1.0 / 3.0, 1e22};
    const PixelImage image{2, 2, 4, {0xFF0000FFu, 0x00000000u, 0x12345678u, 0xFFFFFFFFu}};
    const PixelImage grey{3, 1, 1, {0x00u, 0x7Fu, 0xFFu}};
    const auto set = [&](FieldType type, FieldStorage value) {
        node.fields[static_cast<std::size_t>(type)] = FieldValue{type, std::move(value)};
    };
    set(FieldType::SFBool, true);
    set(FieldType::MFBool, std::vector<bool>{true, false, true});
    set(FieldType::SFInt32, std::numeric_limits<std::int32_t>::min());
    set(FieldType::MFInt32, std::vector<std::int32_t>{std::numeric_limits<std::int32_t>::max(), -1,
                                                      0, 0x7FFFFFFF, -2147483647});
    set(FieldType::SFFloat, minusZero);
    set(FieldType::MFFloat, floats);
    set(FieldType::SFDouble, 1e-30);
    set(FieldType::MFDouble, doubles);
    set(FieldType::SFTime, 1234567890.123456);
    set(FieldType::MFTime, doubles);
    set(FieldType::SFVec2f, glm::vec2(0.1f, -0.0f));
    set(FieldType::MFVec2f, std::vector<glm::vec2>{{1e-30f, 2}, {floatMax, denormal}});
    set(FieldType::SFVec3f, glm::vec3(0.1f, 0.2f, 0.3f));
    set(FieldType::MFVec3f, std::vector<glm::vec3>(40, glm::vec3(0.7f, -1e-30f, 3e38f)));
    set(FieldType::SFVec3d, glm::dvec3(0.1, -0.0, 1e300));
    set(FieldType::MFVec3d, std::vector<glm::dvec3>{{1, 2, 3}, {0.1, 0.2, 0.3}});
    set(FieldType::SFRotation, glm::vec4(0, 1, 0, 3.14159265f));
    set(FieldType::MFRotation, std::vector<glm::vec4>{{1, 0, 0, -0.0f}, {0.6f, 0.8f, 0, 1.5f}});
    set(FieldType::SFColor, glm::vec3(0.1f, 0.5f, 1));
    set(FieldType::MFColor, std::vector<glm::vec3>{{0, 0, 0}, {0.333f, 0.666f, 0.999f}});
    set(FieldType::SFColorRGBA, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    set(FieldType::MFColorRGBA, std::vector<glm::vec4>{{1, 1, 1, 0.5f}});
    set(FieldType::SFString, std::string("say \"hi\" \\ back\\slash\\\" and\nnewline"));
    set(FieldType::MFString,
        std::vector<std::string>{"", "\\", "\"", "a\\\"b", "plain", "trailing\\"});
    set(FieldType::SFImage, image);
    set(FieldType::MFImage, std::vector<PixelImage>{grey, image, PixelImage{0, 0, 0, {}}});
    for (std::size_t i = 0; i < node.given.size(); ++i) node.given[i] = true;

    VrmlWriteOptions options;
    options.encoding = WriteEncoding::X3dClassic;
    const std::string written = writeVrml(source.graph, options);
    const LoadedSceneGraph back = parsed(written, "w2.x3dv");
    ASSERT_EQ(back.graph.roots.size(), 1u);
    const Node& read = root(back.graph, 0);
    ASSERT_EQ(read.fields.size(), node.fields.size());
    for (std::size_t i = 0; i < node.fields.size(); ++i)
        EXPECT_TRUE(identicalFieldValues(read.fields[i], node.fields[i]))
            << fieldTypeName(node.fields[i].type) << ": wrote " << formatFieldValue(node.fields[i])
            << ", read " << formatFieldValue(read.fields[i]) << "\n"
            << written;
    EXPECT_EQ(writeVrml(back.graph, options), written);
}

TEST(VrmlWriter, FloatsUseTheShortestFormThatReadsBack) {
    const auto sf = [](float v) { return formatFieldValue(FieldValue{FieldType::SFFloat, v}); };
    EXPECT_EQ(sf(0.1f), "0.1");
    EXPECT_EQ(sf(1e-30f), "1e-30");
    EXPECT_EQ(sf(-0.0f), "-0");
    EXPECT_EQ(sf(1.0f), "1");
    EXPECT_EQ(sf(1.5e10f), "1.5e+10");
    // FLT_MAX's shortest float form, 3.4028235e+38, exceeds FLT_MAX as a double, so the reader
    // (double, range check, then float) rejects it; the writer falls back to the double's form.
    EXPECT_EQ(sf(std::numeric_limits<float>::max()), "3.4028234663852886e+38");
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::SFDouble, 0.1}), "0.1");
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::SFInt32, std::int32_t{-2147483647 - 1}}),
              "-2147483648");
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::MFFloat, std::vector<float>{0.5f, 2}}),
              "[ 0.5, 2 ]");
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::MFFloat, std::vector<float>{}}), "[ ]");
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::SFRotation, glm::vec4(0, 0, 1, 0)}),
              "0 0 1 0");
}

TEST(VrmlWriter, HexIntegersReadBackAsTheirValue) {
    const std::string written = expectRoundTrip(
        "#VRML V2.0 utf8\nIndexedFaceSet { coordIndex [ 0x10, 0xFFFFFFFF, -0x1 ] }\n");
    EXPECT_NE(written.find("coordIndex [ 16, -1, -1 ]"), std::string::npos) << written;
}

TEST(VrmlWriter, StringsEscapeQuotesAndBackslashesOnly) {
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::SFString, std::string("a\"b\\c\td")}),
              "\"a\\\"b\\\\c\td\"");
    EXPECT_EQ(
        formatFieldValue(FieldValue{FieldType::MFString, std::vector<std::string>{"x", "\\\""}}),
        "[ \"x\", \"\\\\\\\"\" ]");
}

TEST(VrmlWriter, ImagesAreHexWithTwoDigitsPerComponent) {
    EXPECT_EQ(formatFieldValue(
                  FieldValue{FieldType::SFImage, PixelImage{2, 1, 3, {0xFF0000u, 0x00FF00u}}}),
              "2 1 3 0xFF0000 0x00FF00");
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::SFImage, PixelImage{1, 1, 1, {0x7u}}}),
              "1 1 1 0x07");
    // Bits beyond the components are kept (more digits), not dropped.
    EXPECT_EQ(formatFieldValue(FieldValue{FieldType::SFImage, PixelImage{1, 1, 1, {0x1FFu}}}),
              "1 1 1 0x1FF");
    expectRoundTrip("#VRML V2.0 utf8\nPixelTexture { image 2 2 2 0x00FF 0xFF00 0x1234 0xABCD }\n");
}

TEST(VrmlWriter, NonFiniteNumbersThrow) {
    LoadedSceneGraph source = parsed("#VRML V2.0 utf8\nSphere { radius 2 }\n");
    source.graph.nodes[source.graph.roots[0].index].fields[0] =
        FieldValue{FieldType::SFFloat, std::numeric_limits<float>::quiet_NaN()};
    EXPECT_THROW(writeVrml(source.graph), Error);
    EXPECT_THROW(formatFieldValue(FieldValue{FieldType::SFDouble, HUGE_VAL}), Error);
}

TEST(VrmlWriter, DefAndUseKeepNodesShared) {
    const std::string text =
        "#VRML V2.0 utf8\n"
        "DEF T Transform {\n"
        "  children [ DEF S Shape { geometry DEF B Box { size 1 2 3 } } USE S ]\n"
        "}\n"
        "Group { children [ USE T Shape { geometry USE B } ] }\n";
    const std::string written = expectRoundTrip(text);
    EXPECT_EQ(written,
              "#VRML V2.0 utf8\n"
              "\n"
              "DEF T Transform {\n"
              "  children [\n"
              "    DEF S Shape {\n"
              "      geometry DEF B Box {\n"
              "        size 1 2 3\n"
              "      }\n"
              "    }\n"
              "    USE S\n"
              "  ]\n"
              "}\n"
              "Group {\n"
              "  children [\n"
              "    USE T\n"
              "    Shape {\n"
              "      geometry USE B\n"
              "    }\n"
              "  ]\n"
              "}\n");
    const LoadedSceneGraph back = parsed(written);
    const Node& transform = root(back.graph, 0);
    const auto& children = transform.field("children")->as<std::vector<NodeHandle>>();
    ASSERT_EQ(children.size(), 2u);
    EXPECT_EQ(children[0], children[1]);
    const auto& group = root(back.graph, 1).field("children")->as<std::vector<NodeHandle>>();
    EXPECT_EQ(group.at(0), back.graph.roots[0]);
    const NodeHandle box = back.graph.node(children[0]).field("geometry")->as<NodeHandle>();
    EXPECT_EQ(back.graph.node(group.at(1)).field("geometry")->as<NodeHandle>(), box);
}

TEST(VrmlWriter, SharedNodesWithoutNamesGetGeneratedDefNames) {
    LoadedSceneGraph source =
        parsed("#VRML V2.0 utf8\nDEF X Shape { geometry Box { } } Group { children USE X }\n");
    source.graph.nodes[source.graph.roots[0].index].defName.clear();
    const std::string written = writeVrml(source.graph);
    const std::string name = "_N" + std::to_string(source.graph.roots[0].index);
    EXPECT_NE(written.find("DEF " + name + " Shape"), std::string::npos) << written;
    EXPECT_NE(written.find("USE " + name), std::string::npos) << written;
}

TEST(VrmlWriter, UseHiddenByALaterDefThrows) {
    // A graph built in code: the Shape's USE M names the first Material, but the second DEF M
    // is moved before it, so no text can say which M the USE means.
    LoadedSceneGraph source = parsed(
        "#VRML V2.0 utf8\n"
        "Group { children [ DEF M Material { } Shape { appearance Appearance { material USE M } }"
        " DEF M Material { } ] }\n");
    Node& group = source.graph.nodes[source.graph.roots[0].index];
    auto& children =
        std::get<std::vector<NodeHandle>>(group.fields[group.fieldIndex("children")].value);
    std::swap(children[1], children[2]);
    EXPECT_THROW(writeVrml(source.graph), Error);
}

TEST(VrmlWriter, ProtoExternProtoIsAndRoutesArePreserved) {
    const std::string text =
        "#VRML V2.0 utf8\n"
        "EXTERNPROTO Far [ exposedField SFFloat size eventIn SFBool go ]\n"
        "  [ \"far.wrl#Far\", \"urn:x:far\" ]\n"
        "PROTO Ball [\n"
        "  field SFFloat r 2\n"
        "  exposedField SFColor c 1 0 0\n"
        "  field SFNode shape Box { size 1 1 1 }\n"
        "  eventIn SFFloat set_r\n"
        "  eventOut SFTime touched\n"
        "]\n"
        "{\n"
        "  PROTO Inner [ field SFInt32 n 3 ] { Group { } }\n"
        "  DEF G Transform {\n"
        "    children [\n"
        "      Shape { geometry Sphere { radius IS r }\n"
        "              appearance Appearance { material DEF M Material { diffuseColor IS c } } }\n"
        "      DEF TS TouchSensor { }\n"
        "      Inner { n 7 }\n"
        "    ]\n"
        "  }\n"
        "  DEF SC Script {\n"
        "    eventIn SFFloat in IS set_r\n"
        "    eventOut SFTime out IS touched\n"
        "    eventIn SFTime clicked\n"
        "    field SFFloat k 0.25\n"
        "    url \"javascript: function in(v) { }\"\n"
        "  }\n"
        "  ROUTE TS.touchTime TO SC.clicked\n"
        "}\n"
        "DEF A Ball { r 5 }\n"
        "DEF B Ball { c 0 0 1 shape NULL }\n"
        "DEF F Far { size 3 }\n"
        "DEF TIMER TimeSensor { cycleInterval 2 }\n"
        "ROUTE TIMER.fraction_changed TO A.set_r\n"
        "ROUTE A.touched TO TIMER.set_startTime\n"
        "Group { }\n"
        "ROUTE TIMER.isActive TO F.go\n";
    const std::string written = expectRoundTrip(text);
    // ROUTEs stay before the Group that followed them in the file, and the last one after it
    // (set_startTime is stored, and written, as the exposedField startTime).
    EXPECT_LT(written.find("ROUTE A.touched TO TIMER.startTime"), written.find("\nGroup { }\n"))
        << written;
    EXPECT_GT(written.find("ROUTE TIMER.isActive TO F.go"), written.find("\nGroup { }\n"));
    EXPECT_NE(written.find("    eventIn SFFloat in IS set_r\n"), std::string::npos) << written;
    EXPECT_NE(written.find("  field SFNode shape Box {\n"), std::string::npos) << written;
    EXPECT_NE(written.find("[ \"far.wrl#Far\", \"urn:x:far\" ]"), std::string::npos) << written;
    // The nested PROTO stays in the body that declared it.
    EXPECT_NE(written.find("\n  PROTO Inner [\n"), std::string::npos) << written;
}

TEST(VrmlWriter, EmptyInterfacesAndEmptyNodes) {
    const std::string written = expectRoundTrip(
        "#VRML V2.0 utf8\nPROTO E [ ] { WorldInfo { } } E { } Group { children [] }\n");
    EXPECT_EQ(written,
              "#VRML V2.0 utf8\n\nPROTO E [ ]\n{\n  WorldInfo { }\n}\nE { }\nGroup {\n  children [ "
              "]\n}\n");
}

TEST(VrmlWriter, LongMultipleValuesWrapAtOneHundredColumns) {
    std::string points;
    for (int i = 0; i < 201; ++i) points += std::to_string(i) + ".5 ";
    const std::string written =
        expectRoundTrip("#VRML V2.0 utf8\nCoordinate { point [ " + points + "] }\n");
    std::size_t start = 0;
    while (start < written.size()) {
        const std::size_t end = written.find('\n', start);
        EXPECT_LE(end - start, 100u) << written.substr(start, end - start);
        start = end + 1;
    }
}

TEST(VrmlWriter, NonDefaultSelectionWritesChangedFieldsOnly) {
    LoadedSceneGraph source =
        parsed("#VRML V2.0 utf8\nMaterial { diffuseColor 0.8 0.8 0.8 shininess 0.5 }\n");
    VrmlWriteOptions options;
    options.fields = FieldSelection::NonDefault;
    // diffuseColor is its default (0.8 0.8 0.8): only shininess differs from Material's defaults.
    EXPECT_EQ(writeVrml(source.graph, options),
              "#VRML V2.0 utf8\n\nMaterial {\n  shininess 0.5\n}\n");
    EXPECT_EQ(writeVrml(source.graph),
              "#VRML V2.0 utf8\n\nMaterial {\n  diffuseColor 0.8 0.8 0.8\n  shininess 0.5\n}\n");
}

TEST(VrmlWriter, X3dClassicUsesX3dHeaderAndAccessNames) {
    const LoadedSceneGraph source = parsed(
        "#VRML V2.0 utf8\nPROTO P [ exposedField SFFloat a 1 eventIn SFBool b ] { Group { } }\n"
        "P { a 2 }\n");
    VrmlWriteOptions options;
    options.encoding = WriteEncoding::X3dClassic;
    const std::string written = writeVrml(source.graph, options);
    EXPECT_EQ(written,
              "#X3D V3.2 utf8\nPROFILE Immersive\n\nPROTO P [\n  inputOutput SFFloat a 1\n"
              "  inputOnly SFBool b\n]\n{\n  Group { }\n}\nP {\n  a 2\n}\n");
    const LoadedSceneGraph back = parsed(written, "w.x3dv");
    EXPECT_EQ(test::GraphComparison(source.graph, back.graph).compare(), "");
}

const char* const kHdrScene =
    "#VRML V2.0 utf8\n"
    "Shape {\n"
    "  appearance Appearance {\n"
    "    texture HDRImageTexture { url \"probe.hdr\" exposure 1.5 }\n"
    "    texgen TexGen { mode \"SPHERE_MAP\" }\n"
    "  }\n"
    "  geometry Teapot { }\n"
    "}\n"
    "Shape {\n"
    "  appearance Appearance { texture HDRICubeMapTexture { urlfront \"f.hdr\" } }\n"
    "  geometry Box { }\n"
    "}\n";

TEST(VrmlWriter, ExtensionNodesGetExternProtosLumoResolvesToItsOwnNodes) {
    const LoadedSceneGraph source = parsed(kHdrScene);
    EXPECT_TRUE(usesExtensionNodes(source.graph));
    const std::string written = writeVrml(source.graph);
    EXPECT_EQ(written.substr(0, written.find("Shape {")),
              "#VRML V2.0 utf8\n"
              "\n"
              "EXTERNPROTO HDRAppearance [\n"
              "  exposedField SFNode material\n"
              "  exposedField SFNode texture\n"
              "  exposedField SFNode textureTransform\n"
              "  exposedField SFNode texgen\n"
              "]\n"
              "[ \"lumo-extensions.wrl#HDRAppearance\", \"urn:lumo:HDRAppearance\" ]\n"
              "EXTERNPROTO HDRICubeMapTexture [\n"
              "  exposedField MFString urlright\n"
              "  exposedField MFString urlleft\n"
              "  exposedField MFString urltop\n"
              "  exposedField MFString urlbottom\n"
              "  exposedField MFString urlfront\n"
              "  exposedField MFString urlback\n"
              "  exposedField SFFloat exposure\n"
              "]\n"
              "[ \"lumo-extensions.wrl#HDRICubeMapTexture\", \"urn:lumo:HDRICubeMapTexture\" ]\n"
              "EXTERNPROTO HDRImageTexture [\n"
              "  exposedField MFString url\n"
              "  exposedField SFFloat exposure\n"
              "  field SFBool repeatS\n"
              "  field SFBool repeatT\n"
              "]\n"
              "[ \"lumo-extensions.wrl#HDRImageTexture\", \"urn:lumo:HDRImageTexture\" ]\n"
              "EXTERNPROTO Teapot [\n"
              "  exposedField SFVec3f size\n"
              "  field SFBool solid\n"
              "  field SFBool manifold\n"
              "  exposedField SFNode texCoord\n"
              "]\n"
              "[ \"lumo-extensions.wrl#Teapot\", \"urn:lumo:Teapot\" ]\n"
              "EXTERNPROTO TexGen [\n"
              "  exposedField SFString mode\n"
              "]\n"
              "[ \"lumo-extensions.wrl#TexGen\", \"urn:lumo:TexGen\" ]\n");
    EXPECT_NE(written.find("appearance HDRAppearance {"), std::string::npos) << written;
    // The Appearance without texgen stays a plain Appearance.
    EXPECT_NE(written.find("appearance Appearance {"), std::string::npos) << written;

    // Re-parsed: instances of the EXTERNPROTOs, written back to the same text.
    const LoadedSceneGraph back = parsed(written);
    EXPECT_FALSE(usesExtensionNodes(back.graph));
    EXPECT_EQ(writeVrml(back.graph), written);

    // Expanded by lumo: urn:lumo:X is the built-in node, with the file's values (no library
    // file needed, none exists beside "w.wrl").
    const LoadedSceneGraph expanded = parsed(written, "w.wrl", SceneGraphOptions{});
    const SceneGraph& graph = expanded.graph;
    const Node& shape = graph.node(graph.roots.at(0));
    const Node& appearance = graph.node(graph.resolve(shape.field("appearance")->as<NodeHandle>()));
    EXPECT_EQ(appearance.type, findNodeType("Appearance"));
    const Node& texture = graph.node(graph.resolve(appearance.field("texture")->as<NodeHandle>()));
    EXPECT_EQ(texture.type, findNodeType("HDRImageTexture"));
    EXPECT_EQ(texture.field("exposure")->as<float>(), 1.5f);  // exact: 1.5 is a binary fraction
    EXPECT_EQ(texture.field("url")->as<std::vector<std::string>>(),
              std::vector<std::string>{"probe.hdr"});
    const Node& texgen = graph.node(graph.resolve(appearance.field("texgen")->as<NodeHandle>()));
    EXPECT_EQ(texgen.type, findNodeType("TexGen"));
    EXPECT_EQ(graph.node(graph.resolve(shape.field("geometry")->as<NodeHandle>())).type,
              findNodeType("Teapot"));
}

TEST(VrmlWriter, ExtensionLibraryGivesStandardFallbacks) {
    lumo::test::ScratchDir dir;
    std::ofstream(dir / "lumo-extensions.wrl", std::ios::binary) << extensionLibraryText();
    const LoadedSceneGraph library =
        parsed(extensionLibraryText(), (dir / "lumo-extensions.wrl").string());
    EXPECT_EQ(library.graph.protos.size(), 6u);
    // A browser without urn:lumo: gets the library's PROTOs: written without the URN here.
    std::string written = writeVrml(parsed(kHdrScene).graph);
    for (const char* name :
         {"HDRAppearance", "HDRICubeMapTexture", "HDRImageTexture", "Teapot", "TexGen"}) {
        const std::string urn = std::string(", \"urn:lumo:") + name + "\"";
        written.erase(written.find(urn), urn.size());
    }
    const LoadedSceneGraph loaded =
        parsed(written, (dir / "scene.wrl").string(), SceneGraphOptions{});
    const SceneGraph& graph = loaded.graph;
    const Node& shape = graph.node(graph.roots.at(0));
    const Node& appearance = graph.node(graph.resolve(shape.field("appearance")->as<NodeHandle>()));
    EXPECT_EQ(appearance.type, findNodeType("Appearance"));
    EXPECT_FALSE(appearance.given[static_cast<std::size_t>(appearance.fieldIndex("texgen"))]);
    const Node& texture = graph.node(graph.resolve(appearance.field("texture")->as<NodeHandle>()));
    EXPECT_EQ(texture.type, findNodeType("ImageTexture"));
    EXPECT_EQ(texture.field("url")->as<std::vector<std::string>>(),
              std::vector<std::string>{"probe.hdr"});
    EXPECT_EQ(graph.node(graph.resolve(shape.field("geometry")->as<NodeHandle>())).type,
              findNodeType("Sphere"));
    const Node& cube = graph.node(
        graph.resolve(graph
                          .node(graph.resolve(
                              graph.node(graph.roots.at(1)).field("appearance")->as<NodeHandle>()))
                          .field("texture")
                          ->as<NodeHandle>()));
    EXPECT_EQ(cube.type, findNodeType("ImageTexture"));
    EXPECT_EQ(cube.field("url")->as<std::vector<std::string>>(), std::vector<std::string>{"f.hdr"});
    // The X3D library parses too.
    const LoadedSceneGraph x3d = parsed(extensionLibraryText(WriteEncoding::X3dClassic), "l.x3dv");
    EXPECT_EQ(x3d.graph.protos.size(), 6u);
}

// A standard browser shows lumo's CSG node as a Group of its two operands.
TEST(VrmlWriter, CsgFallsBackToAGroupOfItsOperands) {
    lumo::test::ScratchDir dir;
    std::ofstream(dir / "lumo-extensions.wrl", std::ios::binary) << extensionLibraryText();
    std::string written =
        writeVrml(parsed("#VRML V2.0 utf8\nCSG { operation \"INTERSECTION\" children [\n"
                         "  Shape { geometry Sphere { } } Shape { geometry Box { } } ] }\n")
                      .graph);
    const std::string urn = ", \"urn:lumo:CSG\"";
    ASSERT_NE(written.find(urn), std::string::npos) << written;
    written.erase(written.find(urn), urn.size());
    const LoadedSceneGraph loaded =
        parsed(written, (dir / "scene.wrl").string(), SceneGraphOptions{});
    const SceneGraph& graph = loaded.graph;
    const Node& group = graph.node(graph.resolve(graph.roots.at(0)));
    EXPECT_EQ(group.type, findNodeType("Group"));
    EXPECT_EQ(group.field("children")->as<std::vector<NodeHandle>>().size(), 2u);
}

TEST(VrmlWriter, WithoutExtensionProtosExtensionNodesStayLumoOnly) {
    const LoadedSceneGraph source = parsed(kHdrScene);
    VrmlWriteOptions options;
    options.extensionProtos = false;
    EXPECT_FALSE(usesExtensionNodes(source.graph, options));
    const std::string written = writeVrml(source.graph, options);
    EXPECT_EQ(written.find("EXTERNPROTO"), std::string::npos) << written;
    const LoadedSceneGraph back = parsed(written);
    EXPECT_EQ(test::GraphComparison(source.graph, back.graph).compare(), "");
}

TEST(VrmlWriter, ExpandedGraphsWriteAsParsed) {
    const std::string text =
        "#VRML V2.0 utf8\nPROTO B [ field SFFloat r 1 ] { Sphere { radius IS r } }\n"
        "Shape { geometry B { r 2 } }\n";
    const LoadedSceneGraph plain = parsed(text);
    const LoadedSceneGraph expanded = parsed(text, "w.wrl", SceneGraphOptions{});
    EXPECT_GT(expanded.graph.nodes.size(), plain.graph.nodes.size());
    EXPECT_EQ(writeVrml(expanded.graph), writeVrml(plain.graph));
}

}  // namespace
}  // namespace lumo::scene
