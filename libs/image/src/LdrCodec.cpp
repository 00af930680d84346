// 8/16-bit images: stb_image decodes, libpng writes PNG (8 and 16 bit), stb_image_write JPEG.
#include "lumo/image/LdrCodec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <limits>
#include <memory>

#include <png.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"
#include "lumo/image/ColourSpace.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

// Copies decoded samples into a float image: colour channels sRGB-decoded, alpha linear.
// stb's grey+alpha (2 channels) becomes RGBA.
template <typename Sample, typename Decode>
Image toImage(const Sample* samples, int width, int height, int stbChannels, Decode decode,
              float alphaScale) {
    const int channels = stbChannels == 1 ? 1 : stbChannels == 3 ? 3 : 4;
    Image image = Image::uninitialized(width, height, channels);
    float* out = image.data();
    for (std::size_t i = 0; i < image.pixelCount(); ++i, samples += stbChannels, out += channels) {
        switch (stbChannels) {
            case 1:
                out[0] = decode(samples[0]);
                break;
            case 2:
                out[0] = out[1] = out[2] = decode(samples[0]);
                out[3] = static_cast<float>(samples[1]) * alphaScale;
                break;
            default:
                out[0] = decode(samples[0]);
                out[1] = decode(samples[1]);
                out[2] = decode(samples[2]);
                if (stbChannels == 4) out[3] = static_cast<float>(samples[3]) * alphaScale;
        }
    }
    return image;
}

// Display values in [0,1] -> integers with rounding.
template <typename Sample>
std::vector<Sample> quantize(const Image& display, int channels, float maxValue) {
    std::vector<Sample> out(display.pixelCount() * channels);
    const float* in = display.data();
    for (std::size_t i = 0; i < out.size(); ++i) {
        const float v = in[i] >= 0.0f ? std::min(in[i], 1.0f) : 0.0f;  // NaN -> 0
        out[i] = static_cast<Sample>(v * maxValue + 0.5f);
    }
    return out;
}

void writePng(const std::filesystem::path& path, const Image& display, int bits) {
    const int channels = display.channels();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) throw Error({path.string()}, "cannot create file");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw Error({path.string()}, "libpng could not start");
    }
    std::vector<std::uint8_t> bytes;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw Error({path.string()}, "libpng failed to write the file");
    }
    png_init_io(png, file);
    const int colorType = channels == 1   ? PNG_COLOR_TYPE_GRAY
                          : channels == 3 ? PNG_COLOR_TYPE_RGB
                                          : PNG_COLOR_TYPE_RGB_ALPHA;
    png_set_IHDR(png, info, static_cast<png_uint_32>(display.width()),
                 static_cast<png_uint_32>(display.height()), bits, colorType, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_set_compression_level(png, 6);
    png_write_info(png, info);
    const std::size_t rowSamples = static_cast<std::size_t>(display.width()) * channels;
    if (bits == 16) {
        auto samples = quantize<std::uint16_t>(display, channels, 65535.0f);
        bytes.resize(samples.size() * 2);
        for (std::size_t i = 0; i < samples.size(); ++i) {  // PNG stores big-endian
            bytes[2 * i] = static_cast<std::uint8_t>(samples[i] >> 8);
            bytes[2 * i + 1] = static_cast<std::uint8_t>(samples[i] & 0xff);
        }
    } else {
        bytes = quantize<std::uint8_t>(display, channels, 255.0f);
    }
    const std::size_t rowBytes = rowSamples * (bits / 8);
    for (int y = 0; y < display.height(); ++y)
        png_write_row(png, bytes.data() + rowBytes * static_cast<std::size_t>(y));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(file) != 0) throw Error({path.string()}, "cannot write file");
}

}  // namespace

Image decodeLdr(std::span<const std::uint8_t> bytes, const std::string& name,
                const ReadOptions& options) {
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw Error({name}, "file is too large for the 8-bit decoder");
    const auto* data = bytes.data();
    const int size = static_cast<int>(bytes.size());
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(data, size, &width, &height, &channels))
        throw Error({name}, std::string("cannot decode image: ") + stbi_failure_reason());
    checkImageSize(name, width, height, options);
    Image image;
    if (stbi_is_16_bit_from_memory(data, size)) {
        std::unique_ptr<stbi_us, StbFree> pixels(
            stbi_load_16_from_memory(data, size, &width, &height, &channels, 0));
        if (!pixels)
            throw Error({name}, std::string("cannot decode image: ") + stbi_failure_reason());
        image = toImage(
            pixels.get(), width, height, channels,
            [](stbi_us v) { return srgbDecode(static_cast<float>(v) / 65535.0f); },
            1.0f / 65535.0f);
    } else {
        std::unique_ptr<stbi_uc, StbFree> pixels(
            stbi_load_from_memory(data, size, &width, &height, &channels, 0));
        if (!pixels)
            throw Error({name}, std::string("cannot decode image: ") + stbi_failure_reason());
        const auto& table = srgbDecodeTable8();
        image = toImage(
            pixels.get(), width, height, channels, [&](stbi_uc v) { return table[v]; },
            1.0f / 255.0f);
    }
    image.metadata().sourceFormat = formatName(formatFromContent(bytes));
    return image;
}

void writeLdr(const std::filesystem::path& path, const Image& image, const WriteOptions& options) {
    const Image display = toneMap(image, options.toneMap);
    const ImageFormat format = formatFromExtension(path);
    if (format == ImageFormat::Png) {
        if (options.pngBits != 8 && options.pngBits != 16)
            throw Error({path.string()},
                        "PNG bit depth must be 8 or 16, got " + std::to_string(options.pngBits));
        writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
            writePng(temporary, display, options.pngBits);
        });
    } else if (format == ImageFormat::Jpeg) {
        const int channels = display.channels() == 4 ? 3 : display.channels();
        const Image rgb = display.channels() == 4 ? convertChannels(display, 3) : display.clone();
        const auto samples = quantize<std::uint8_t>(rgb, channels, 255.0f);
        writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
            if (!stbi_write_jpg(temporary.c_str(), rgb.width(), rgb.height(), channels,
                                samples.data(), std::clamp(options.jpegQuality, 1, 100)))
                throw Error({path.string()}, "cannot write JPEG");
        });
    } else {
        throw Error({path.string()},
                    "cannot write " + formatName(format) + " (8-bit output is .png or .jpg)");
    }
}

}  // namespace lumo::image
