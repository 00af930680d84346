#include "lumo/scene/FieldValue.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lumo::scene {
namespace {

// Reads one value of `type` from `text`, then checks the whole text was used.
FieldValue readAll(std::string_view text, FieldType type, Variant variant = Variant::Vrml97,
                   const FieldLimits& limits = {}) {
    std::string source = variant == Variant::Vrml97 ? "#VRML V2.0 utf8\n" : "#X3D V3.3 utf8\n";
    source += text;
    Lexer lexer(source, "file.wrl");
    lexer.readHeader();
    FieldValue v = readFieldValue(lexer, type, "Node.field", limits);
    EXPECT_EQ(lexer.next().kind, TokenKind::End) << "left over after " << text;
    EXPECT_EQ(v.type, type);
    return v;
}

// The error message of reading `text` (on line 2 of the file).
std::string errorOf(std::string_view text, FieldType type, const FieldLimits& limits = {}) {
    try {
        readAll(text, type, Variant::Vrml97, limits);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(FieldValue, NamesEveryType) {
    for (int i = 0; i <= static_cast<int>(FieldType::MFNode); ++i) {
        const auto type = static_cast<FieldType>(i);
        FieldType back{};
        ASSERT_TRUE(fieldTypeFromName(fieldTypeName(type), back));
        EXPECT_EQ(back, type);
        EXPECT_EQ(isMultiple(type), fieldTypeName(type)[0] == 'M');
        EXPECT_EQ(defaultFieldValue(type).type, type);
        EXPECT_EQ(defaultFieldValue(type).size(), isMultiple(type) ? 0u : 1u);
    }
    FieldType t{};
    EXPECT_FALSE(fieldTypeFromName("SFMatrix9f", t));
    EXPECT_EQ(singleType(FieldType::MFColor), FieldType::SFColor);
}

TEST(FieldValue, ReadsBools) {
    EXPECT_TRUE(readAll("TRUE", FieldType::SFBool).as<bool>());
    EXPECT_FALSE(readAll("FALSE", FieldType::SFBool).as<bool>());
    EXPECT_TRUE(readAll("true", FieldType::SFBool, Variant::X3d33).as<bool>());
    EXPECT_EQ(
        readAll("[TRUE, FALSE true]", FieldType::MFBool, Variant::X3d33).as<std::vector<bool>>(),
        std::vector<bool>({true, false, true}));
    EXPECT_EQ(readAll("TRUE", FieldType::MFBool).as<std::vector<bool>>(),
              std::vector<bool>({true}));
    EXPECT_EQ(errorOf("true", FieldType::SFBool),
              "file.wrl:2:1: Node.field: expected TRUE or FALSE, got \"true\"");
}

TEST(FieldValue, ReadsInt32IncludingHex) {
    EXPECT_EQ(readAll("-42", FieldType::SFInt32).as<std::int32_t>(), -42);
    EXPECT_EQ(readAll("+0x1F", FieldType::SFInt32).as<std::int32_t>(), 31);
    EXPECT_EQ(readAll("0xFFFFFFFF", FieldType::SFInt32).as<std::int32_t>(), -1);
    EXPECT_EQ(readAll("[0, 1, -1 2147483647 -2147483648]", FieldType::MFInt32)
                  .as<std::vector<std::int32_t>>(),
              std::vector<std::int32_t>({0, 1, -1, 2147483647, -2147483647 - 1}));
    EXPECT_EQ(readAll("7", FieldType::MFInt32).as<std::vector<std::int32_t>>(),
              std::vector<std::int32_t>({7}));
    EXPECT_EQ(readAll("[]", FieldType::MFInt32).size(), 0u);
    EXPECT_EQ(errorOf("1.5", FieldType::SFInt32),
              "file.wrl:2:1: Node.field: expected an integer, got \"1.5\"");
    EXPECT_EQ(errorOf("2147483648", FieldType::SFInt32),
              "file.wrl:2:1: Node.field: integer out of range, got \"2147483648\"");
    EXPECT_EQ(errorOf("99999999999999999999999", FieldType::SFInt32),
              "file.wrl:2:1: Node.field: integer out of range, got \"99999999999999999999999\"");
}

TEST(FieldValue, ReadsFloatsAndDoubles) {
    EXPECT_FLOAT_EQ(readAll("2.5", FieldType::SFFloat).as<float>(), 2.5f);
    EXPECT_FLOAT_EQ(readAll("-3", FieldType::SFFloat).as<float>(), -3.0f);
    EXPECT_FLOAT_EQ(readAll(".5", FieldType::SFFloat).as<float>(), 0.5f);
    EXPECT_FLOAT_EQ(readAll("+1e3", FieldType::SFFloat).as<float>(), 1000.0f);
    EXPECT_FLOAT_EQ(readAll("1.5E-2", FieldType::SFFloat).as<float>(), 0.015f);
    EXPECT_FLOAT_EQ(readAll("0x10", FieldType::SFFloat).as<float>(), 16.0f);
    EXPECT_EQ(readAll("1e-60", FieldType::SFFloat).as<float>(), 0.0f);
    EXPECT_EQ(readAll("[1 2, 3.5]", FieldType::MFFloat).as<std::vector<float>>(),
              std::vector<float>({1.0f, 2.0f, 3.5f}));
    EXPECT_EQ(readAll("4", FieldType::MFFloat).as<std::vector<float>>(),
              std::vector<float>({4.0f}));
    EXPECT_DOUBLE_EQ(readAll("1234567890.125", FieldType::SFTime).as<double>(), 1234567890.125);
    EXPECT_DOUBLE_EQ(readAll("-0.1", FieldType::SFDouble).as<double>(), -0.1);
    EXPECT_EQ(readAll("[1 -2]", FieldType::MFTime).as<std::vector<double>>(),
              std::vector<double>({1.0, -2.0}));
    EXPECT_EQ(readAll("3", FieldType::MFDouble).as<std::vector<double>>(),
              std::vector<double>({3.0}));
    EXPECT_EQ(errorOf("  abc", FieldType::SFFloat),
              "file.wrl:2:3: Node.field: expected a number, got \"abc\"");
    EXPECT_EQ(errorOf("1e39", FieldType::SFFloat),
              "file.wrl:2:1: Node.field: number out of range for a float, got \"1e39\"");
    EXPECT_EQ(errorOf("1e999", FieldType::SFDouble),
              "file.wrl:2:1: Node.field: number out of range, got \"1e999\"");
    EXPECT_EQ(errorOf("\"1\"", FieldType::SFFloat),
              "file.wrl:2:1: Node.field: expected a number, got the string \"1\"");
    EXPECT_EQ(errorOf("", FieldType::SFFloat),
              "file.wrl:2:1: Node.field: expected a number, got end of file");
}

TEST(FieldValue, ReadsVectorsRotationsAndColours) {
    EXPECT_EQ(readAll("1 2", FieldType::SFVec2f).as<glm::vec2>(), glm::vec2(1, 2));
    EXPECT_EQ(readAll("[1 2, 3 4]", FieldType::MFVec2f).as<std::vector<glm::vec2>>(),
              std::vector<glm::vec2>({{1, 2}, {3, 4}}));
    EXPECT_EQ(readAll("1 -2 3e1", FieldType::SFVec3f).as<glm::vec3>(), glm::vec3(1, -2, 30));
    EXPECT_EQ(readAll("1 2 3", FieldType::MFVec3f).as<std::vector<glm::vec3>>(),
              std::vector<glm::vec3>({{1, 2, 3}}));
    EXPECT_EQ(readAll("[0 0 0, 1 1 1,]", FieldType::MFVec3f).size(), 2u);
    EXPECT_EQ(readAll("1e10 2 3", FieldType::SFVec3d).as<glm::dvec3>(), glm::dvec3(1e10, 2, 3));
    EXPECT_EQ(readAll("[1 2 3 4 5 6]", FieldType::MFVec3d).as<std::vector<glm::dvec3>>(),
              std::vector<glm::dvec3>({{1, 2, 3}, {4, 5, 6}}));
    EXPECT_EQ(readAll("0 1 0 1.57", FieldType::SFRotation).as<glm::vec4>(),
              glm::vec4(0, 1, 0, 1.57f));
    EXPECT_EQ(readAll("[0 0 1 0, 1 0 0 3.14]", FieldType::MFRotation).size(), 2u);
    EXPECT_EQ(readAll("1 0.5 0", FieldType::SFColor).as<glm::vec3>(), glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(readAll("[1 0 0, 0 1 0]", FieldType::MFColor).size(), 2u);
    EXPECT_EQ(readAll("1 0 0 0.5", FieldType::SFColorRGBA).as<glm::vec4>(),
              glm::vec4(1, 0, 0, 0.5f));
    EXPECT_EQ(readAll("1 0 0 1", FieldType::MFColorRGBA).size(), 1u);
    EXPECT_EQ(errorOf("[1 2 3, 4 5]", FieldType::MFVec3f),
              "file.wrl:2:12: Node.field: expected a number, got \"]\"");
}

TEST(FieldValue, ReadsStrings) {
    EXPECT_EQ(readAll("\"a \\\"quoted\\\" \\\\ word\"", FieldType::SFString).as<std::string>(),
              "a \"quoted\" \\ word");
    EXPECT_EQ(readAll("[\"a\" \"b\", \"\"]", FieldType::MFString).as<std::vector<std::string>>(),
              std::vector<std::string>({"a", "b", ""}));
    EXPECT_EQ(readAll("\"one\"", FieldType::MFString).as<std::vector<std::string>>(),
              std::vector<std::string>({"one"}));
    EXPECT_EQ(errorOf("[\"a\" b]", FieldType::MFString),
              "file.wrl:2:6: Node.field: expected a string, got \"b\"");
}

TEST(FieldValue, ReadsImages) {
    const PixelImage image =
        readAll("2 1 4 0xFF0000FF 0x00ff0080", FieldType::SFImage).as<PixelImage>();
    EXPECT_EQ(image.width, 2);
    EXPECT_EQ(image.height, 1);
    EXPECT_EQ(image.components, 4);
    EXPECT_EQ(image.pixels, std::vector<std::uint32_t>({0xFF0000FFu, 0x00ff0080u}));
    EXPECT_EQ(readAll("1 2 1 255 -1", FieldType::SFImage).as<PixelImage>().pixels,
              std::vector<std::uint32_t>({255u, 0xffffffffu}));
    EXPECT_EQ(readAll("0 0 0", FieldType::SFImage).as<PixelImage>(), PixelImage{});
    const auto images =
        readAll("[1 1 1 7, 1 1 3 0x102030]", FieldType::MFImage).as<std::vector<PixelImage>>();
    ASSERT_EQ(images.size(), 2u);
    EXPECT_EQ(images[1].pixels, std::vector<std::uint32_t>({0x102030u}));
}

TEST(FieldValue, RejectsBadImages) {
    EXPECT_EQ(errorOf("2 2 3 1 2 3", FieldType::SFImage),
              "file.wrl:2:12: Node.field: expected 4 pixel values, got 3 before end of file");
    EXPECT_EQ(errorOf("2 2 3 1 2 3 }", FieldType::SFImage),
              "file.wrl:2:13: Node.field: expected 4 pixel values, got 3 before \"}\"");
    EXPECT_EQ(errorOf("1 1 5 0", FieldType::SFImage),
              "file.wrl:2:5: Node.field: image components must be 0 to 4, got 5");
    EXPECT_EQ(errorOf("-1 1 3", FieldType::SFImage),
              "file.wrl:2:1: Node.field: image size must be >= 0, got -1x1");
    EXPECT_EQ(errorOf("1 1 1 0x1FFFFFFFF", FieldType::SFImage),
              "file.wrl:2:7: Node.field: pixel value out of range, got \"0x1FFFFFFFF\"");
    // A huge declared image in a tiny file: refused before any allocation.
    EXPECT_EQ(errorOf("2000000000 2000000000 4 0", FieldType::SFImage),
              "file.wrl:2:1: Node.field: image 2000000000x2000000000 exceeds the limit of "
              "268435456 pixels");
    FieldLimits limits;
    limits.maxImagePixels = 16;
    EXPECT_EQ(errorOf("5 4 1", FieldType::SFImage, limits),
              "file.wrl:2:1: Node.field: image 5x4 exceeds the limit of 16 pixels");
    // Within the limit but with the data missing: an error, and no reservation by the size.
    EXPECT_EQ(errorOf("16384 16384 4 1 2", FieldType::SFImage),
              "file.wrl:2:18: Node.field: expected 268435456 pixel values, got 2 before end of "
              "file");
}

TEST(FieldValue, ReadsNullNodes) {
    EXPECT_TRUE(readAll("NULL", FieldType::SFNode).as<NodeHandle>().isNull());
    EXPECT_EQ(readAll("[]", FieldType::MFNode).size(), 0u);
    EXPECT_EQ(errorOf("Shape {}", FieldType::SFNode),
              "file.wrl:2:1: Node.field: expected NULL (node bodies are read by the parser), got "
              "\"Shape\"");
}

TEST(FieldValue, ReportsUnterminatedBracket) {
    EXPECT_EQ(errorOf("[1 2\n3", FieldType::MFFloat),
              "file.wrl:3:2: Node.field: expected \"]\" to close the \"[\" at 2:1, got end of "
              "file");
}

TEST(FieldValue, LimitsMultipleValues) {
    FieldLimits limits;
    limits.maxElements = 3;
    EXPECT_EQ(readAll("[1 2 3]", FieldType::MFFloat, Variant::Vrml97, limits).size(), 3u);
    EXPECT_EQ(errorOf("[1 2 3 4]", FieldType::MFFloat, limits),
              "file.wrl:2:8: Node.field: more than 3 values");
}

TEST(FieldValue, ReportsWrongTypeAndLexicalErrors) {
    EXPECT_EQ(errorOf("[1 \"x\"]", FieldType::MFInt32),
              "file.wrl:2:4: Node.field: expected an integer, got the string \"x\"");
    EXPECT_EQ(errorOf("\"abc", FieldType::SFString), "file.wrl:2:1: unterminated string");
}

TEST(FieldValue, LeavesTheNextTokenUnread) {
    Lexer lexer("1 2 3 radius 4", "f.wrl");
    EXPECT_EQ(readFieldValue(lexer, FieldType::SFVec3f, "T.translation").as<glm::vec3>(),
              glm::vec3(1, 2, 3));
    EXPECT_EQ(lexer.next().text, "radius");
    EXPECT_EQ(readFieldValue(lexer, FieldType::MFFloat, "X.y").size(), 1u);
}

}  // namespace
}  // namespace lumo::scene
