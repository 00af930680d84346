#include "lumo/scene/Lexer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lumo::scene {
namespace {

struct Tok {
    TokenKind kind;
    std::string text;
    int line;
    int column;
    bool operator==(const Tok&) const = default;
};

void PrintTo(const Tok& t, std::ostream* os) {
    *os << tokenKindName(t.kind) << " '" << t.text << "' " << t.line << ":" << t.column;
}

std::vector<Tok> lexAll(std::string_view text, Variant variant = Variant::Vrml97) {
    Lexer lexer(text, "t.wrl");
    if (variant != Variant::Vrml97) lexer.readHeader();
    std::vector<Tok> out;
    while (true) {
        const Token t = lexer.next();
        if (t.kind == TokenKind::End) break;
        out.push_back({t.kind, std::string(t.text), t.line, t.column});
    }
    return out;
}

std::string errorOf(std::string_view text) {
    try {
        lexAll(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

std::string headerErrorOf(std::string_view text) {
    try {
        Lexer lexer(text, "file.wrl");
        lexer.readHeader();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

using K = TokenKind;

TEST(Lexer, ReadsEveryTokenKindWithLineAndColumn) {
    const std::vector<Tok> expected = {
        {K::Identifier, "DEF", 1, 1},
        {K::Identifier, "T", 1, 5},
        {K::Identifier, "Transform", 1, 7},
        {K::LBrace, "{", 1, 17},
        {K::Identifier, "translation", 2, 3},
        {K::Int, "1", 2, 15},
        {K::Float, "-2.5", 2, 17},
        {K::Float, "3e-2", 2, 22},
        {K::Identifier, "url", 3, 3},
        {K::LBracket, "[", 3, 7},
        {K::String, "a b", 3, 8},
        {K::RBracket, "]", 3, 13},
        {K::RBrace, "}", 4, 1},
        {K::Identifier, "ROUTE", 5, 1},
        {K::Identifier, "A", 5, 7},
        {K::Period, ".", 5, 8},
        {K::Identifier, "x", 5, 9},
        {K::Identifier, "TO", 5, 11},
        {K::Identifier, "B", 5, 14},
        {K::Period, ".", 5, 15},
        {K::Identifier, "set_x", 5, 16},
    };
    EXPECT_EQ(lexAll("DEF T Transform {\n"
                     "  translation 1 -2.5 3e-2\n"
                     "  url [\"a b\"]\n"
                     "}\n"
                     "ROUTE A.x TO B.set_x\n"),
              expected);
}

TEST(Lexer, ReadsNumberForms) {
    const std::vector<Tok> expected = {
        {K::Int, "0x1F", 1, 1},    {K::Int, "-0xff", 1, 6},      {K::Int, "+7", 1, 12},
        {K::Float, ".5", 1, 15},   {K::Float, "-.5", 1, 18},     {K::Float, "1.", 1, 22},
        {K::Float, "1E+3", 1, 25}, {K::Float, "+2.5e-3", 1, 30}, {K::Int, "007", 1, 38},
    };
    EXPECT_EQ(lexAll("0x1F -0xff +7 .5 -.5 1. 1E+3 +2.5e-3 007"), expected);
}

TEST(Lexer, IdentifiersFollowVrmlRules) {
    // + - and digits may follow the first character; ':' is an identifier char in VRML97.
    const std::vector<Tok> expected = {
        {K::Identifier, "a+b-c9", 1, 1},
        {K::Identifier, "x:y", 1, 8},
        {K::Identifier, "_$%&()*/;<=>?@^`|~", 1, 12},
        {K::Identifier, "\xc3\xa9t\xc3\xa9", 1, 31},
        {K::Identifier, "z", 1, 35},
    };
    EXPECT_EQ(lexAll("a+b-c9 x:y _$%&()*/;<=>?@^`|~ \xc3\xa9t\xc3\xa9 z"), expected);
}

TEST(Lexer, ColonIsATokenInX3d) {
    const std::vector<Tok> expected = {
        {K::Identifier, "COMPONENT", 2, 1},
        {K::Identifier, "Grouping", 2, 11},
        {K::Colon, ":", 2, 19},
        {K::Int, "100", 2, 20},
    };
    EXPECT_EQ(lexAll("#X3D V3.0 utf8\nCOMPONENT Grouping:100\n", Variant::X3d30), expected);
}

TEST(Lexer, SkipsCommentsAndCommasAndCountsCrLfOnce) {
    // CRLF is one line end, a lone CR is one too; commas are blanks.
    const std::vector<Tok> expected = {
        {K::Float, "1.5", 2, 1},    {K::Int, "2", 2, 5},        {K::Int, "3", 3, 3},
        {K::Identifier, "x", 4, 1}, {K::Identifier, "y", 5, 1},
    };
    EXPECT_EQ(lexAll("#VRML V2.0 utf8 # header\r\n1.5,2 # comment, \"not a string\r\n\t,3\r\nx\ry\n"
                     " # last"),
              expected);
    EXPECT_EQ(lexAll("\n\n\n\n y"), std::vector<Tok>({{K::Identifier, "y", 5, 2}}));
}

TEST(Lexer, SkipsUtf8ByteOrderMark) {
    Lexer lexer("\xef\xbb\xbf#VRML V2.0 utf8\nShape", "t.wrl");
    EXPECT_EQ(lexer.readHeader(), Variant::Vrml97);
    const Token t = lexer.next();
    EXPECT_EQ(t.text, "Shape");
    EXPECT_EQ(t.line, 2);
    EXPECT_EQ(t.column, 1);
}

TEST(Lexer, StringsKeepRawTextAndSpanLines) {
    Lexer lexer("\"a\\\"b\\\\c\" \"two\nlines\" x", "t.wrl");
    const Token s1 = lexer.next();
    EXPECT_EQ(s1.kind, K::String);
    EXPECT_EQ(s1.text, "a\\\"b\\\\c");
    EXPECT_EQ(Lexer::unescape(s1.text), "a\"b\\c");
    const Token s2 = lexer.next();
    EXPECT_EQ(s2.text, "two\nlines");
    const Token x = lexer.next();
    EXPECT_EQ(x.line, 2);
    EXPECT_EQ(x.column, 8);
    EXPECT_EQ(Lexer::unescape("\\n"), "\\n");
}

TEST(Lexer, ColumnsCountCharactersNotBytes) {
    // "é" is two bytes but one column; a tab is one column.
    const std::vector<Tok> expected = {{K::String, "\xc3\xa9\xc3\xa9", 1, 1},
                                       {K::Identifier, "x", 1, 6}};
    EXPECT_EQ(lexAll("\"\xc3\xa9\xc3\xa9\"\tx"), expected);
}

TEST(Lexer, PeekDoesNotConsume) {
    Lexer lexer("a b", "t.wrl");
    EXPECT_EQ(lexer.peek().text, "a");
    EXPECT_EQ(lexer.peek().text, "a");
    EXPECT_EQ(lexer.next().text, "a");
    EXPECT_EQ(lexer.next().text, "b");
    const Token end = lexer.next();
    EXPECT_EQ(end.kind, K::End);
    EXPECT_EQ(end.column, 4);
}

TEST(Lexer, ReportsUnterminatedString) {
    EXPECT_EQ(errorOf("x\n  \"abc\ndef"), "t.wrl:2:3: unterminated string");
}

TEST(Lexer, ReportsBadCharacters) {
    EXPECT_EQ(errorOf("a 'b'"), "t.wrl:1:3: unexpected character \"'\"");
    EXPECT_EQ(errorOf("a\n - b"), "t.wrl:2:2: unexpected character \"-\"");
    EXPECT_EQ(errorOf("a \x01"), "t.wrl:1:3: unexpected character 0x01");
    EXPECT_EQ(errorOf("a \\"), "t.wrl:1:3: unexpected character \"\\\"");
    EXPECT_EQ(errorOf("1 12abc 3"), "t.wrl:1:3: malformed number \"12abc\"");
    EXPECT_EQ(errorOf("0x"), "t.wrl:1:1: malformed number \"0x\"");
    EXPECT_EQ(errorOf("1.5.2"), "t.wrl:1:1: malformed number \"1.5.2\"");
}

TEST(Lexer, GoesOnAfterALexicalError) {
    Lexer lexer("a 'b", "t.wrl");
    EXPECT_EQ(lexer.next().text, "a");
    EXPECT_THROW(lexer.next(), Error);
    const Token b = lexer.next();
    EXPECT_EQ(b.text, "b");
    EXPECT_EQ(b.column, 4);
}

TEST(LexerHeader, AcceptsVrml97WithTrailingText) {
    EXPECT_EQ(Lexer("#VRML V2.0 utf8", "f").readHeader(), Variant::Vrml97);
    EXPECT_EQ(Lexer("#VRML V2.0 utf8 CosmoWorlds V1.0\n", "f").readHeader(), Variant::Vrml97);
    EXPECT_EQ(Lexer("#VRML V2.0 utf8\r\nShape", "f").readHeader(), Variant::Vrml97);
    EXPECT_EQ(Lexer("#VRML    V2.0\tutf8", "f").readHeader(), Variant::Vrml97);
}

TEST(LexerHeader, AcceptsX3dVersions) {
    EXPECT_EQ(Lexer("#X3D V3.0 utf8\n", "f").readHeader(), Variant::X3d30);
    EXPECT_EQ(Lexer("#X3D V3.1 utf8\n", "f").readHeader(), Variant::X3d31);
    EXPECT_EQ(Lexer("#X3D V3.2 utf8\n", "f").readHeader(), Variant::X3d32);
    EXPECT_EQ(Lexer("#X3D V3.3 utf8\n", "f").readHeader(), Variant::X3d33);
    EXPECT_EQ(Lexer("#X3D V4.0 utf8\n", "f").readHeader(), Variant::X3d40);
    EXPECT_STREQ(variantName(Variant::X3d32), "X3D 3.2");
}

TEST(LexerHeader, RejectsVrml10) {
    EXPECT_EQ(headerErrorOf("#VRML V1.0 ascii\nSeparator {}"),
              "file.wrl:1:1: VRML 1.0 is not supported (expected #VRML V2.0 utf8 or #X3D V3.x "
              "utf8)");
}

TEST(LexerHeader, RejectsOtherHeaders) {
    EXPECT_EQ(headerErrorOf("# VRML V2.0 utf8\n"),
              "file.wrl:1:1: expected the header #VRML V2.0 utf8 or #X3D V3.x utf8, got \"# VRML "
              "V2.0 utf8\"");
    EXPECT_EQ(headerErrorOf("#VRML V2.0 ascii"),
              "file.wrl:1:1: expected the header #VRML V2.0 utf8 or #X3D V3.x utf8, got \"#VRML "
              "V2.0 ascii\"");
    EXPECT_EQ(headerErrorOf("Shape {}"),
              "file.wrl:1:1: expected the header #VRML V2.0 utf8 or #X3D V3.x utf8, got "
              "\"Shape {}\"");
    EXPECT_EQ(headerErrorOf(""),
              "file.wrl:1:1: expected the header #VRML V2.0 utf8 or #X3D V3.x utf8, got an "
              "empty file");
    EXPECT_EQ(headerErrorOf("\x89PNG\r\n"),
              "file.wrl:1:1: expected the header #VRML V2.0 utf8 or #X3D V3.x utf8, got "
              "\"\x89PNG\"");
    EXPECT_EQ(headerErrorOf("#X3D V3.7 utf8"),
              "file.wrl:1:1: X3D version \"V3.7\" is not supported (expected V3.0 to V3.3 or "
              "V4.0)");
}

}  // namespace
}  // namespace lumo::scene
