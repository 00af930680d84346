#include "lumo/image/ImageFormat.h"

#include <algorithm>
#include <cstring>

#include "lumo/core/Error.h"

namespace lumo::image {

std::string formatName(ImageFormat format) {
    switch (format) {
        case ImageFormat::Rgbe:
            return "Radiance RGBE";
        case ImageFormat::Pfm:
            return "PFM";
        case ImageFormat::OpenExr:
            return "OpenEXR";
        case ImageFormat::Tiff:
            return "TIFF";
        case ImageFormat::Png:
            return "PNG";
        case ImageFormat::Jpeg:
            return "JPEG";
        case ImageFormat::Gif:
            return "GIF";
        case ImageFormat::Bmp:
            return "BMP";
        case ImageFormat::Pnm:
            return "PNM";
        case ImageFormat::Tga:
            return "TGA";
        case ImageFormat::Unknown:
            break;
    }
    return "unknown";
}

ImageFormat formatFromContent(std::span<const std::uint8_t> head) {
    auto startsWith = [&](std::initializer_list<std::uint8_t> magic) {
        return head.size() >= magic.size() && std::equal(magic.begin(), magic.end(), head.begin());
    };
    auto isSpace = [](std::uint8_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    if (startsWith({'#', '?'})) return ImageFormat::Rgbe;
    if (head.size() >= 3 && head[0] == 'P' && (head[1] == 'F' || head[1] == 'f') &&
        isSpace(head[2]))
        return ImageFormat::Pfm;
    if (startsWith({0x76, 0x2f, 0x31, 0x01})) return ImageFormat::OpenExr;
    if (startsWith({'I', 'I', 42, 0}) || startsWith({'M', 'M', 0, 42})) return ImageFormat::Tiff;
    if (startsWith({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'})) return ImageFormat::Png;
    if (startsWith({0xff, 0xd8, 0xff})) return ImageFormat::Jpeg;
    if (startsWith({'G', 'I', 'F', '8'})) return ImageFormat::Gif;
    if (startsWith({'B', 'M'})) return ImageFormat::Bmp;
    if (head.size() >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' && isSpace(head[2]))
        return ImageFormat::Pnm;
    return ImageFormat::Unknown;
}

ImageFormat formatFromExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".hdr" || ext == ".pic" || ext == ".rgbe") return ImageFormat::Rgbe;
    if (ext == ".pfm") return ImageFormat::Pfm;
    if (ext == ".exr") return ImageFormat::OpenExr;
    if (ext == ".tif" || ext == ".tiff") return ImageFormat::Tiff;
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    if (ext == ".gif") return ImageFormat::Gif;
    if (ext == ".bmp") return ImageFormat::Bmp;
    if (ext == ".ppm" || ext == ".pgm" || ext == ".pnm" || ext == ".pbm") return ImageFormat::Pnm;
    if (ext == ".tga") return ImageFormat::Tga;
    return ImageFormat::Unknown;
}

ImageFormat requireOutputFormat(const std::filesystem::path& path) {
    const ImageFormat format = formatFromExtension(path);
    if (format == ImageFormat::Unknown)
        throw Error({path.string()},
                    "cannot tell the output format from the extension: "
                    "expected .hdr, .pfm, .exr, .tif, .png or .jpg");
    return format;
}

bool isHdrFormat(ImageFormat format) {
    return format == ImageFormat::Rgbe || format == ImageFormat::Pfm ||
           format == ImageFormat::OpenExr || format == ImageFormat::Tiff;
}

}  // namespace lumo::image
