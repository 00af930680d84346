#include "lumo/scene/FieldValue.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "Quote.h"

namespace lumo::scene {
namespace {

constexpr std::array<const char*, 28> kTypeNames = {
    "SFBool",      "MFBool",   "SFInt32",    "MFInt32",    "SFFloat", "MFFloat", "SFDouble",
    "MFDouble",    "SFTime",   "MFTime",     "SFVec2f",    "MFVec2f", "SFVec3f", "MFVec3f",
    "SFVec3d",     "MFVec3d",  "SFRotation", "MFRotation", "SFColor", "MFColor", "SFColorRGBA",
    "MFColorRGBA", "SFString", "MFString",   "SFImage",    "MFImage", "SFNode",  "MFNode"};

std::string describe(const Token& token) {
    switch (token.kind) {
        case TokenKind::End:
            return "end of file";
        case TokenKind::String:
            return "the string " + detail::quoteForMessage(token.text);
        default:
            return detail::quoteForMessage(token.text);
    }
}

class Reader {
public:
    Reader(Lexer& lexer, std::string_view fieldName, const FieldLimits& limits)
        : lexer_(lexer), name_(fieldName), limits_(limits) {}

    [[noreturn]] void fail(const Token& token, const std::string& message) const {
        lexer_.fail(token, std::string(name_) + ": " + message);
    }
    [[noreturn]] void expected(const Token& token, const char* what) const {
        fail(token, std::string("expected ") + what + ", got " + describe(token));
    }

    enum class IntParse { Invalid, Ok, TooLarge };

    // Integers as written: [+-]digits or [+-]0x hex.
    static IntParse parseInteger(std::string_view text, bool& hex, std::int64_t& value) {
        bool negative = false;
        std::size_t i = 0;
        if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
        hex = text.size() > i + 1 && text[i] == '0' && (text[i + 1] == 'x' || text[i + 1] == 'X');
        if (hex) i += 2;
        const char* first = text.data() + i;
        const char* last = text.data() + text.size();
        if (first == last) return IntParse::Invalid;
        std::uint64_t magnitude = 0;
        const auto [ptr, ec] = std::from_chars(first, last, magnitude, hex ? 16 : 10);
        if (ptr != last) return IntParse::Invalid;
        if (ec == std::errc::result_out_of_range || magnitude > (std::uint64_t{1} << 40))
            return IntParse::TooLarge;
        if (ec != std::errc()) return IntParse::Invalid;
        value =
            negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
        return IntParse::Ok;
    }

    std::int32_t readInt32() {
        const Token token = lexer_.next();
        bool hex = false;
        std::int64_t v = 0;
        const IntParse parsed =
            token.kind == TokenKind::Int ? parseInteger(token.text, hex, v) : IntParse::Invalid;
        if (parsed == IntParse::Invalid) expected(token, "an integer");
        // Hex writes a bit pattern: 0xFFFFFFFF is -1 (as in every browser).
        const std::int64_t high = hex ? std::int64_t{0xffffffff} : std::int64_t{0x7fffffff};
        if (parsed == IntParse::TooLarge || v < -(std::int64_t{1} << 31) || v > high)
            fail(token, "integer out of range, got " + describe(token));
        return static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
    }

    std::uint32_t readPixel(const Token& token) {
        bool hex = false;
        std::int64_t v = 0;
        if (parseInteger(token.text, hex, v) != IntParse::Ok || v < -(std::int64_t{1} << 31) ||
            v > std::int64_t{0xffffffff})
            fail(token, "pixel value out of range, got " + describe(token));
        return static_cast<std::uint32_t>(v);
    }

    double readDouble() {
        const Token token = lexer_.next();
        if (token.kind == TokenKind::Int) {
            bool hex = false;
            std::int64_t v = 0;
            if (parseInteger(token.text, hex, v) == IntParse::Ok && hex)
                return static_cast<double>(v);
        } else if (token.kind != TokenKind::Float) {
            expected(token, "a number");
        }
        std::string_view text = token.text;
        if (!text.empty() && text[0] == '+') text.remove_prefix(1);
        double v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc::result_out_of_range) {
            // Underflow reads as zero; overflow is an error.
            const std::size_t e = text.find_first_of("eE");
            if (e != std::string_view::npos && e + 1 < text.size() && text[e + 1] == '-')
                return 0.0;
            fail(token, "number out of range, got " + describe(token));
        }
        if (ec != std::errc() || ptr != text.data() + text.size()) expected(token, "a number");
        return v;
    }

    float readFloat() {
        const Token& token = lexer_.peek();
        const Token copy = token;
        const double v = readDouble();
        if (std::abs(v) > static_cast<double>(std::numeric_limits<float>::max()))
            fail(copy, "number out of range for a float, got " + describe(copy));
        return static_cast<float>(v);
    }

    bool readBool() {
        const Token token = lexer_.next();
        if (token.kind == TokenKind::Identifier) {
            if (token.text == "TRUE") return true;
            if (token.text == "FALSE") return false;
            if (isX3d(lexer_.variant())) {
                if (token.text == "true") return true;
                if (token.text == "false") return false;
            }
        }
        expected(token,
                 isX3d(lexer_.variant()) ? "TRUE or FALSE (or true, false)" : "TRUE or FALSE");
    }

    std::string readString() {
        const Token token = lexer_.next();
        if (token.kind != TokenKind::String) expected(token, "a string");
        return Lexer::unescape(token.text);
    }

    NodeHandle readNode() {
        const Token token = lexer_.next();
        if (token.kind == TokenKind::Identifier && token.text == "NULL") return NodeHandle{};
        expected(token, "NULL (node bodies are read by the parser)");
    }

    PixelImage readImage() {
        PixelImage image;
        const Token first = lexer_.peek();
        image.width = readInt32();
        image.height = readInt32();
        const Token componentsToken = lexer_.peek();
        image.components = readInt32();
        if (image.width < 0 || image.height < 0)
            fail(first, "image size must be >= 0, got " + std::to_string(image.width) + "x" +
                            std::to_string(image.height));
        if (image.components < 0 || image.components > 4)
            fail(componentsToken,
                 "image components must be 0 to 4, got " + std::to_string(image.components));
        const std::uint64_t count =
            static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height);
        if (count > limits_.maxImagePixels)
            fail(first, "image " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + " exceeds the limit of " +
                            std::to_string(limits_.maxImagePixels) + " pixels");
        // No reserve: the declared size is not trusted until the pixels are there.
        for (std::uint64_t i = 0; i < count; ++i) {
            const Token token = lexer_.peek();
            if (token.kind != TokenKind::Int)
                fail(token, "expected " + std::to_string(count) + " pixel values, got " +
                                std::to_string(i) + " before " + describe(token));
            lexer_.next();
            image.pixels.push_back(readPixel(token));
        }
        return image;
    }

    template <int N, typename Vec>
    Vec readFloats() {
        Vec v;
        for (int i = 0; i < N; ++i) v[i] = readFloat();
        return v;
    }
    glm::dvec3 readVec3d() {
        glm::dvec3 v;
        for (int i = 0; i < 3; ++i) v[i] = readDouble();
        return v;
    }

    template <typename T, typename ReadOne>
    std::vector<T> readMany(ReadOne readOne) {
        std::vector<T> values;
        if (lexer_.peek().kind != TokenKind::LBracket) {
            values.push_back(readOne());
            return values;
        }
        const Token open = lexer_.next();
        while (true) {
            const Token& token = lexer_.peek();
            if (token.kind == TokenKind::RBracket) {
                lexer_.next();
                return values;
            }
            if (token.kind == TokenKind::End)
                fail(token, "expected \"]\" to close the \"[\" at " + std::to_string(open.line) +
                                ":" + std::to_string(open.column) + ", got end of file");
            if (values.size() >= limits_.maxElements)
                fail(token, "more than " + std::to_string(limits_.maxElements) + " values");
            values.push_back(readOne());
        }
    }

    FieldValue read(FieldType type) {
        FieldValue out;
        out.type = type;
        switch (type) {
            case FieldType::SFBool:
                out.value = readBool();
                break;
            case FieldType::MFBool:
                out.value = readMany<bool>([&] { return readBool(); });
                break;
            case FieldType::SFInt32:
                out.value = readInt32();
                break;
            case FieldType::MFInt32:
                out.value = readMany<std::int32_t>([&] { return readInt32(); });
                break;
            case FieldType::SFFloat:
                out.value = readFloat();
                break;
            case FieldType::MFFloat:
                out.value = readMany<float>([&] { return readFloat(); });
                break;
            case FieldType::SFDouble:
            case FieldType::SFTime:
                out.value = readDouble();
                break;
            case FieldType::MFDouble:
            case FieldType::MFTime:
                out.value = readMany<double>([&] { return readDouble(); });
                break;
            case FieldType::SFVec2f:
                out.value = readFloats<2, glm::vec2>();
                break;
            case FieldType::MFVec2f:
                out.value = readMany<glm::vec2>([&] { return readFloats<2, glm::vec2>(); });
                break;
            case FieldType::SFVec3f:
            case FieldType::SFColor:
                out.value = readFloats<3, glm::vec3>();
                break;
            case FieldType::MFVec3f:
            case FieldType::MFColor:
                out.value = readMany<glm::vec3>([&] { return readFloats<3, glm::vec3>(); });
                break;
            case FieldType::SFVec3d:
                out.value = readVec3d();
                break;
            case FieldType::MFVec3d:
                out.value = readMany<glm::dvec3>([&] { return readVec3d(); });
                break;
            case FieldType::SFRotation:
            case FieldType::SFColorRGBA:
                out.value = readFloats<4, glm::vec4>();
                break;
            case FieldType::MFRotation:
            case FieldType::MFColorRGBA:
                out.value = readMany<glm::vec4>([&] { return readFloats<4, glm::vec4>(); });
                break;
            case FieldType::SFString:
                out.value = readString();
                break;
            case FieldType::MFString:
                out.value = readMany<std::string>([&] { return readString(); });
                break;
            case FieldType::SFImage:
                out.value = readImage();
                break;
            case FieldType::MFImage:
                out.value = readMany<PixelImage>([&] { return readImage(); });
                break;
            case FieldType::SFNode:
                out.value = readNode();
                break;
            case FieldType::MFNode:
                out.value = readMany<NodeHandle>([&] { return readNode(); });
                break;
        }
        return out;
    }

private:
    Lexer& lexer_;
    std::string_view name_;
    const FieldLimits& limits_;
};

}  // namespace

const char* fieldTypeName(FieldType type) {
    return kTypeNames[static_cast<std::size_t>(type)];
}

bool fieldTypeFromName(std::string_view name, FieldType& type) {
    for (std::size_t i = 0; i < kTypeNames.size(); ++i) {
        if (name == kTypeNames[i]) {
            type = static_cast<FieldType>(i);
            return true;
        }
    }
    return false;
}

std::size_t FieldValue::size() const {
    if (!isMultiple(type)) return 1;
    return std::visit(
        [](const auto& v) -> std::size_t {
            using T = std::decay_t<decltype(v)>;
            if constexpr (requires { v.size(); } && !std::is_same_v<T, std::string>)
                return v.size();
            else
                return 1;
        },
        value);
}

FieldValue defaultFieldValue(FieldType type) {
    FieldValue out;
    out.type = type;
    switch (type) {
        case FieldType::SFBool:
            out.value = false;
            break;
        case FieldType::MFBool:
            out.value = std::vector<bool>{};
            break;
        case FieldType::SFInt32:
            out.value = std::int32_t{0};
            break;
        case FieldType::MFInt32:
            out.value = std::vector<std::int32_t>{};
            break;
        case FieldType::SFFloat:
            out.value = 0.0f;
            break;
        case FieldType::MFFloat:
            out.value = std::vector<float>{};
            break;
        case FieldType::SFDouble:
        case FieldType::SFTime:
            out.value = 0.0;
            break;
        case FieldType::MFDouble:
        case FieldType::MFTime:
            out.value = std::vector<double>{};
            break;
        case FieldType::SFVec2f:
            out.value = glm::vec2(0.0f);
            break;
        case FieldType::MFVec2f:
            out.value = std::vector<glm::vec2>{};
            break;
        case FieldType::SFVec3f:
        case FieldType::SFColor:
            out.value = glm::vec3(0.0f);
            break;
        case FieldType::MFVec3f:
        case FieldType::MFColor:
            out.value = std::vector<glm::vec3>{};
            break;
        case FieldType::SFVec3d:
            out.value = glm::dvec3(0.0);
            break;
        case FieldType::MFVec3d:
            out.value = std::vector<glm::dvec3>{};
            break;
        case FieldType::SFRotation:
            out.value = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
            break;
        case FieldType::SFColorRGBA:
            out.value = glm::vec4(0.0f);
            break;
        case FieldType::MFRotation:
        case FieldType::MFColorRGBA:
            out.value = std::vector<glm::vec4>{};
            break;
        case FieldType::SFString:
            out.value = std::string{};
            break;
        case FieldType::MFString:
            out.value = std::vector<std::string>{};
            break;
        case FieldType::SFImage:
            out.value = PixelImage{};
            break;
        case FieldType::MFImage:
            out.value = std::vector<PixelImage>{};
            break;
        case FieldType::SFNode:
            out.value = NodeHandle{};
            break;
        case FieldType::MFNode:
            out.value = std::vector<NodeHandle>{};
            break;
    }
    return out;
}

FieldValue readFieldValue(Lexer& lexer, FieldType type, std::string_view fieldName,
                          const FieldLimits& limits) {
    return Reader(lexer, fieldName, limits).read(type);
}

}  // namespace lumo::scene
