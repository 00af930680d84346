// Portable Float Map: "PF" or "Pf", whitespace, width, height, scale, one whitespace byte, then
// 32-bit floats, rows bottom to top, byte order given by the sign of the scale.
#include "lumo/image/PfmCodec.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>

#include "ByteReader.h"
#include "lumo/core/Error.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

bool isSpace(std::uint8_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// The PFM header is three whitespace-separated tokens after the magic; we track line and column
// ourselves for error messages.
class HeaderTokens {
public:
    HeaderTokens(std::span<const std::uint8_t> bytes, const std::string& name)
        : bytes_(bytes), name_(name) {}

    std::string_view next(const char* what) {
        while (offset_ < bytes_.size() && isSpace(bytes_[offset_])) advance();
        const std::size_t start = offset_;
        tokenLine_ = line_;
        tokenColumn_ = column();
        while (offset_ < bytes_.size() && !isSpace(bytes_[offset_]) && offset_ - start < 64)
            advance();
        if (offset_ == start)
            throw Error({name_, tokenLine_, tokenColumn_},
                        std::string("file ends in the header: expected ") + what);
        return {reinterpret_cast<const char*>(bytes_.data()) + start, offset_ - start};
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw Error({name_, tokenLine_, tokenColumn_}, message);
    }

    // The header ends with exactly one whitespace byte after the scale.
    std::size_t dataOffset() const {
        if (offset_ >= bytes_.size())
            throw Error({name_, line_, column()}, "file ends after the header: no pixel data");
        return offset_ + 1;
    }

private:
    void advance() {
        if (bytes_[offset_] == '\n') {
            ++line_;
            lineStart_ = offset_ + 1;
        }
        ++offset_;
    }
    int column() const { return static_cast<int>(offset_ - lineStart_) + 1; }

    std::span<const std::uint8_t> bytes_;
    const std::string& name_;
    std::size_t offset_ = 0;
    std::size_t lineStart_ = 0;
    int line_ = 1;
    int tokenLine_ = 1;
    int tokenColumn_ = 1;
};

int parseDimension(HeaderTokens& tokens, const char* what) {
    const std::string_view text = tokens.next(what);
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        tokens.fail(std::string("expected ") + what + " as a whole number, got \"" +
                    std::string(text) + "\"");
    if (value <= 0) tokens.fail(std::string(what) + " must be > 0, got " + std::to_string(value));
    return value;
}

}  // namespace

Image decodePfm(std::span<const std::uint8_t> bytes, const std::string& name,
                const ReadOptions& options) {
    HeaderTokens tokens(bytes, name);
    const std::string_view magic = tokens.next("\"PF\" or \"Pf\"");
    if (magic != "PF" && magic != "Pf")
        tokens.fail("not a PFM file: expected \"PF\" or \"Pf\", got \"" +
                    std::string(magic.substr(0, 16)) + "\"");
    const int channels = magic == "PF" ? 3 : 1;
    const int width = parseDimension(tokens, "the width");
    const int height = parseDimension(tokens, "the height");
    const std::string_view scaleText = tokens.next("the scale");
    double scale = 0;
    const auto [end, ec] =
        std::from_chars(scaleText.data(), scaleText.data() + scaleText.size(), scale);
    if (ec != std::errc() || end != scaleText.data() + scaleText.size() || scale == 0 ||
        !std::isfinite(scale))
        tokens.fail("expected a non-zero scale (negative: little-endian), got \"" +
                    std::string(scaleText) + "\"");
    const std::size_t dataOffset = tokens.dataOffset();

    checkImageSize(name, width, height, options);
    const std::int64_t pixels = static_cast<std::int64_t>(width) * height;
    const std::uint64_t needed = static_cast<std::uint64_t>(pixels) * channels * 4;
    const std::uint64_t available = bytes.size() - dataOffset;
    if (available < needed)
        throw Error({name}, "file is truncated: " + std::to_string(width) + "x" +
                                std::to_string(height) + " needs " + std::to_string(needed) +
                                " bytes of pixels, found " + std::to_string(available));

    Image image = Image::uninitialized(width, height, channels);
    image.metadata().sourceFormat = "PFM";
    image.metadata().header.emplace_back("scale", std::string(scaleText));
    const bool littleEndian = scale < 0;
    const bool swap = littleEndian != (std::endian::native == std::endian::little);
    const std::size_t rowBytes = static_cast<std::size_t>(width) * channels * 4;
    for (int y = 0; y < height; ++y) {
        // File rows run bottom to top.
        const std::uint8_t* src = bytes.data() + dataOffset + rowBytes * (height - 1 - y);
        float* dst = image.row(y);
        std::memcpy(dst, src, rowBytes);
        if (swap) {
            for (std::size_t i = 0; i < rowBytes / 4; ++i) {
                std::uint32_t word;
                std::memcpy(&word, dst + i, 4);
                word = __builtin_bswap32(word);
                std::memcpy(dst + i, &word, 4);
            }
        }
    }
    return image;
}

std::vector<std::uint8_t> encodePfm(const Image& image) {
    const int channels = image.channels() == 1 ? 1 : 3;
    const std::string header = std::string(channels == 3 ? "PF" : "Pf") + "\n" +
                               std::to_string(image.width()) + " " +
                               std::to_string(image.height()) + "\n-1.0\n";
    std::vector<std::uint8_t> out(header.begin(), header.end());
    const std::size_t rowValues = static_cast<std::size_t>(image.width()) * channels;
    out.resize(header.size() + rowValues * image.height() * 4);
    std::uint8_t* dst = out.data() + header.size();
    for (int y = image.height() - 1; y >= 0; --y) {
        const float* src = image.row(y);
        for (int x = 0; x < image.width(); ++x) {
            for (int c = 0; c < channels; ++c) {
                std::uint32_t word;
                std::memcpy(&word, &src[static_cast<std::size_t>(x) * image.channels() + c], 4);
                if constexpr (std::endian::native == std::endian::big)
                    word = __builtin_bswap32(word);
                std::memcpy(dst, &word, 4);
                dst += 4;
            }
        }
    }
    return out;
}

}  // namespace lumo::image
