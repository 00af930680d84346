#include "lumo/scene/Lexer.h"

#include <array>
#include <cstdio>
#include <vector>

#include "Quote.h"

namespace lumo::scene {
namespace {

enum CharClass : std::uint8_t {
    kInvalid,  // control characters, DEL, ' and \ outside strings
    kBlank,    // space, tab, comma
    kLf,
    kCr,
    kHash,
    kQuote,
    kLBrace,
    kRBrace,
    kLBracket,
    kRBracket,
    kPeriod,
    kColon,
    kSign,
    kDigit,
    kIdStart,
};

// ISO/IEC 14772-1 5.3: IdFirstChar excludes 0x00-0x20 " # ' + , - . 0-9 [ \ ] { } 0x7f;
// IdRestChars excludes the same but allows + - and digits.
constexpr std::array<std::uint8_t, 256> makeClasses() {
    std::array<std::uint8_t, 256> c{};
    for (int i = 0; i < 256; ++i) c[i] = kIdStart;
    for (int i = 0; i <= 0x20; ++i) c[i] = kInvalid;
    c[0x7f] = kInvalid;
    c['\''] = kInvalid;
    c['\\'] = kInvalid;
    c[' '] = c['\t'] = c[','] = kBlank;
    c['\n'] = kLf;
    c['\r'] = kCr;
    c['#'] = kHash;
    c['"'] = kQuote;
    c['{'] = kLBrace;
    c['}'] = kRBrace;
    c['['] = kLBracket;
    c[']'] = kRBracket;
    c['.'] = kPeriod;
    c[':'] = kColon;
    c['+'] = c['-'] = kSign;
    for (int i = '0'; i <= '9'; ++i) c[i] = kDigit;
    return c;
}

constexpr std::array<bool, 256> makeRest(bool x3d) {
    constexpr std::array<std::uint8_t, 256> c = makeClasses();
    std::array<bool, 256> r{};
    for (int i = 0; i < 256; ++i)
        r[i] = c[i] == kIdStart || c[i] == kDigit || c[i] == kSign || (c[i] == kColon && !x3d);
    return r;
}

constexpr std::array<std::uint8_t, 256> kClasses = makeClasses();
constexpr std::array<bool, 256> kRestVrml = makeRest(false);
constexpr std::array<bool, 256> kRestX3d = makeRest(true);

inline unsigned char u8(char c) {
    return static_cast<unsigned char>(c);
}
inline bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
inline bool isHexDigit(char c) {
    return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

std::vector<std::string_view> splitBlanks(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

}  // namespace

const char* variantName(Variant v) {
    switch (v) {
        case Variant::Vrml97:
            return "VRML 2.0";
        case Variant::X3d30:
            return "X3D 3.0";
        case Variant::X3d31:
            return "X3D 3.1";
        case Variant::X3d32:
            return "X3D 3.2";
        case Variant::X3d33:
            return "X3D 3.3";
        case Variant::X3d40:
            return "X3D 4.0";
    }
    return "?";
}

const char* tokenKindName(TokenKind kind) {
    switch (kind) {
        case TokenKind::End:
            return "end of file";
        case TokenKind::Identifier:
            return "identifier";
        case TokenKind::Int:
            return "integer";
        case TokenKind::Float:
            return "number";
        case TokenKind::String:
            return "string";
        case TokenKind::LBrace:
            return "\"{\"";
        case TokenKind::RBrace:
            return "\"}\"";
        case TokenKind::LBracket:
            return "\"[\"";
        case TokenKind::RBracket:
            return "\"]\"";
        case TokenKind::Period:
            return "\".\"";
        case TokenKind::Colon:
            return "\":\"";
    }
    return "?";
}

Lexer::Lexer(std::string_view text, std::string fileName)
    : text_(text), fileName_(std::move(fileName)) {
    pos_ = text_.data();
    end_ = text_.data() + text_.size();
    if (text_.size() >= 3 && u8(text_[0]) == 0xef && u8(text_[1]) == 0xbb && u8(text_[2]) == 0xbf)
        pos_ += 3;
    columnBase_ = pos_;
}

Variant Lexer::readHeader() {
    const char* lineEnd = pos_;
    while (lineEnd < end_ && *lineEnd != '\n' && *lineEnd != '\r') ++lineEnd;
    const std::string_view line(pos_, static_cast<std::size_t>(lineEnd - pos_));
    const std::vector<std::string_view> words = splitBlanks(line);
    const SourceLocation where(fileName_, 1, 1);
    const std::string expected = "#VRML V2.0 utf8 or #X3D V3.x utf8";
    if (words.size() >= 2 && words[0] == "#VRML" && words[1] == "V1.0")
        throw Error(where, "VRML 1.0 is not supported (expected " + expected + ")");
    if (words.size() >= 3 && words[2] == "utf8") {
        if (words[0] == "#VRML" && words[1] == "V2.0") {
            variant_ = Variant::Vrml97;
            return variant_;
        }
        if (words[0] == "#X3D") {
            const std::string_view v = words[1];
            if (v == "V3.0")
                variant_ = Variant::X3d30;
            else if (v == "V3.1")
                variant_ = Variant::X3d31;
            else if (v == "V3.2")
                variant_ = Variant::X3d32;
            else if (v == "V3.3")
                variant_ = Variant::X3d33;
            else if (v == "V4.0")
                variant_ = Variant::X3d40;
            else
                throw Error(where, "X3D version " + detail::quoteForMessage(v) +
                                       " is not supported (expected V3.0 to V3.3 or V4.0)");
            return variant_;
        }
    }
    throw Error(where, "expected the header " + expected + ", got " +
                           (line.empty() && lineEnd == end_ ? std::string("an empty file")
                                                            : detail::quoteForMessage(line)));
}

int Lexer::columnAt(const char* p) {
    int n = 0;
    for (const char* q = columnBase_; q < p; ++q) n += (u8(*q) & 0xc0) != 0x80;
    column_ += n;
    columnBase_ = p;
    return column_;
}

void Lexer::newLine(const char* nextLineStart) {
    ++line_;
    column_ = 1;
    columnBase_ = nextLineStart;
}

void Lexer::fail(const Token& token, const std::string& message) const {
    throw Error(location(token), message);
}

Token Lexer::scan() {
    const char* p = pos_;
    const char* const end = end_;
    // Skip blanks, line ends and comments.
    while (p < end) {
        const std::uint8_t c = kClasses[u8(*p)];
        if (c == kBlank) {
            ++p;
        } else if (c == kLf) {
            ++p;
            newLine(p);
        } else if (c == kCr) {
            ++p;
            if (p < end && *p == '\n') ++p;
            newLine(p);
        } else if (c == kHash) {
            while (p < end && *p != '\n' && *p != '\r') ++p;
        } else {
            break;
        }
    }
    Token token;
    if (p >= end) {
        pos_ = p;
        token.line = line_;
        token.column = columnAt(p);
        return token;
    }
    const char* const start = p;
    token.line = line_;
    token.column = columnAt(start);
    const bool x3d = isX3d(variant_);
    const std::array<bool, 256>& rest = x3d ? kRestX3d : kRestVrml;
    std::uint8_t c = kClasses[u8(*p)];
    if (c == kColon && !x3d) c = kIdStart;
    switch (c) {
        case kLBrace:
            token.kind = TokenKind::LBrace;
            ++p;
            break;
        case kRBrace:
            token.kind = TokenKind::RBrace;
            ++p;
            break;
        case kLBracket:
            token.kind = TokenKind::LBracket;
            ++p;
            break;
        case kRBracket:
            token.kind = TokenKind::RBracket;
            ++p;
            break;
        case kColon:
            token.kind = TokenKind::Colon;
            ++p;
            break;
        case kIdStart:
            ++p;
            while (p < end && rest[u8(*p)]) ++p;
            token.kind = TokenKind::Identifier;
            break;
        case kQuote: {
            ++p;
            while (true) {
                if (p >= end) {
                    pos_ = end;
                    throw Error(location(token), "unterminated string");
                }
                const char ch = *p;
                if (ch == '"') break;
                if (ch == '\\' && p + 1 < end) {
                    p += 2;
                    if (p[-1] == '\n')
                        newLine(p);
                    else if (p[-1] == '\r') {
                        if (p < end && *p == '\n') ++p;
                        newLine(p);
                    }
                } else if (ch == '\n') {
                    ++p;
                    newLine(p);
                } else if (ch == '\r') {
                    ++p;
                    if (p < end && *p == '\n') ++p;
                    newLine(p);
                } else {
                    ++p;
                }
            }
            token.kind = TokenKind::String;
            token.text = std::string_view(start + 1, static_cast<std::size_t>(p - start - 1));
            pos_ = p + 1;
            return token;
        }
        case kPeriod:
        case kSign:
        case kDigit: {
            const char* q = p;
            if (c == kSign) ++q;
            const bool number =
                (q < end && isDigit(*q)) || (q + 1 < end && *q == '.' && isDigit(q[1]));
            if (!number) {
                if (c == kPeriod) {
                    token.kind = TokenKind::Period;
                    ++p;
                    break;
                }
                pos_ = p + 1;
                throw Error(location(token),
                            "unexpected character " + detail::quoteForMessage({p, 1}));
            }
            token.kind = TokenKind::Int;
            if (*q == '0' && q + 2 < end && (q[1] == 'x' || q[1] == 'X') && isHexDigit(q[2])) {
                q += 2;
                while (q < end && isHexDigit(*q)) ++q;
            } else {
                while (q < end && isDigit(*q)) ++q;
                if (q < end && *q == '.') {
                    token.kind = TokenKind::Float;
                    ++q;
                    while (q < end && isDigit(*q)) ++q;
                }
                if (q < end && (*q == 'e' || *q == 'E')) {
                    const char* e = q + 1;
                    if (e < end && (*e == '+' || *e == '-')) ++e;
                    if (e < end && isDigit(*e)) {
                        token.kind = TokenKind::Float;
                        q = e;
                        while (q < end && isDigit(*q)) ++q;
                    }
                }
            }
            if (q < end && (rest[u8(*q)] || *q == '.')) {
                while (q < end && (rest[u8(*q)] || *q == '.')) ++q;
                pos_ = q;
                throw Error(location(token), "malformed number " +
                                                 detail::quoteForMessage(
                                                     {start, static_cast<std::size_t>(q - start)}));
            }
            p = q;
            break;
        }
        default: {
            pos_ = p + 1;
            const unsigned char bad = u8(*p);
            if (bad < 0x20 || bad == 0x7f) {
                char hex[8];
                std::snprintf(hex, sizeof(hex), "0x%02x", bad);
                throw Error(location(token), std::string("unexpected character ") + hex);
            }
            throw Error(location(token), "unexpected character " + detail::quoteForMessage({p, 1}));
        }
    }
    if (token.kind != TokenKind::String)
        token.text = std::string_view(start, static_cast<std::size_t>(p - start));
    pos_ = p;
    return token;
}

std::string Lexer::unescape(std::string_view raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '\\' && i + 1 < raw.size() && (raw[i + 1] == '"' || raw[i + 1] == '\\')) {
            out += raw[i + 1];
            ++i;
        } else {
            out += raw[i];
        }
    }
    return out;
}

}  // namespace lumo::scene
