// Tokens of VRML97 (ISO/IEC 14772-1, clause 5) and the X3D classic encoding (ISO/IEC 19776-2).
// The lexer works on a string_view that must outlive it; tokens point into that text. It is a
// plain loop over a byte-class table: no virtual calls, no regex, no allocation per token.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "lumo/core/Error.h"

namespace lumo::scene {

// Which language the header line declared.
enum class Variant : std::uint8_t { Vrml97, X3d30, X3d31, X3d32, X3d33, X3d40 };

inline bool isX3d(Variant v) {
    return v != Variant::Vrml97;
}
// "VRML 2.0", "X3D 3.2", ...
const char* variantName(Variant v);

enum class TokenKind : std::uint8_t {
    End,         // end of input; text is empty
    Identifier,  // node, field and DEF names, keywords (DEF, USE, ROUTE, TRUE, NULL, ...)
    Int,         // [+-]digits or [+-]0x hexdigits
    Float,       // any other number: a fraction, an exponent or both ("1.", ".5", "-2e3")
    String,      // text is the raw content between the quotes, escapes not yet resolved
    LBrace,      // {
    RBrace,      // }
    LBracket,    // [
    RBracket,    // ]
    Period,      // . (ROUTE a.b TO c.d)
    Colon,       // : (X3D only: COMPONENT name:level; in VRML97 ':' is an identifier char)
};

const char* tokenKindName(TokenKind kind);

struct Token {
    TokenKind kind = TokenKind::End;
    std::string_view text;
    // 1-based; the column counts characters (UTF-8 code points), a tab counts 1.
    int line = 0;
    int column = 0;
};

class Lexer {
public:
    // `fileName` prefixes error messages. A UTF-8 BOM at the start is skipped.
    Lexer(std::string_view text, std::string fileName);

    // Checks the header line (the first line, which is also a comment): "#VRML V2.0 utf8" or
    // "#X3D V3.0 utf8" .. "#X3D V3.3 utf8", "#X3D V4.0 utf8", optionally followed by blanks and
    // any text. Throws lumo::Error at 1:1 otherwise; VRML 1.0 gets its own message. Sets
    // variant(), which decides whether ':' is a token.
    Variant readHeader();
    Variant variant() const { return variant_; }

    // The next token without consuming it.
    const Token& peek() {
        if (!hasPeeked_) {
            peeked_ = scan();
            hasPeeked_ = true;
        }
        return peeked_;
    }
    // Consumes and returns the next token. Lexical errors (unterminated string, a character that
    // cannot start a token, a malformed number such as "1x") throw lumo::Error with the place;
    // the lexer has then moved past the bad text, so a caller may catch and go on.
    Token next() {
        if (hasPeeked_) {
            hasPeeked_ = false;
            lastKind_ = peeked_.kind;
            return peeked_;
        }
        Token token = scan();
        lastKind_ = token.kind;
        return token;
    }
    // The kind of the token next() returned last (End before the first): after a reader threw,
    // this tells a parser whether the offending token was a brace it must account for.
    TokenKind lastKind() const { return lastKind_; }

    const std::string& fileName() const { return fileName_; }
    SourceLocation location(const Token& token) const {
        return SourceLocation(fileName_, token.line, token.column);
    }
    [[noreturn]] void fail(const Token& token, const std::string& message) const;

    // Resolves \" and \\ in a String token's text. A backslash before any other character is
    // kept with that character (ISO/IEC 14772-1 5.3 defines only those two escapes).
    static std::string unescape(std::string_view raw);

private:
    Token scan();
    int columnAt(const char* p);
    void newLine(const char* nextLineStart);

    std::string_view text_;
    std::string fileName_;
    const char* pos_;
    const char* end_;
    // Column bookkeeping: columnBase_ is a point on the current line whose column is known.
    const char* columnBase_;
    int column_ = 1;
    int line_ = 1;
    Variant variant_ = Variant::Vrml97;
    bool hasPeeked_ = false;
    TokenKind lastKind_ = TokenKind::End;
    Token peeked_;
};

}  // namespace lumo::scene
