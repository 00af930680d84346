// Reading and writing images in every format lumo knows (ImageFormat.h). Readers return linear
// float images (8-bit formats are sRGB-decoded); writers of HDR formats store the values as they
// are, writers of 8/16-bit formats tone map and sRGB-encode first (DESIGN.md, Colour).
//
// Every reader throws lumo::Error naming the file and the place for malformed input; no reader
// allocates more than the header's dimensions justify. Every writer writes atomically: on error
// no partial file is left behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "lumo/image/Image.h"
#include "lumo/image/ImageFormat.h"
#include "lumo/image/ToneMap.h"

namespace lumo::image {

struct ReadOptions {
    // Largest image accepted (width x height); larger headers are an error before allocating.
    std::int64_t maxPixels = kMaxPixels;
};

enum class ExrPixelType { Half, Float };
enum class ExrCompression { None, Zip, Piz };

struct WriteOptions {
    // OpenEXR: float keeps every value; half clips above 65504.
    ExrPixelType exrPixelType = ExrPixelType::Float;
    ExrCompression exrCompression = ExrCompression::Zip;
    // PNG: 8 or 16 bits per channel.
    int pngBits = 8;
    // JPEG quality, 1..100.
    int jpegQuality = 95;
    // How 8/16-bit outputs are made display-ready (ignored by HDR formats).
    ToneMapSettings toneMap;
};

// For decoders: throws lumo::Error naming `name` unless 0 < width, height and width * height is
// within options.maxPixels (and kMaxPixels, which Image enforces). Call it before allocating.
void checkImageSize(const std::string& name, std::int64_t width, std::int64_t height,
                    const ReadOptions& options);

// Reads a file; the format comes from its content, else its extension.
Image readImage(const std::filesystem::path& path, const ReadOptions& options = {});

// Decodes bytes already in memory. `name` is used in error messages and for the extension
// fallback.
Image decodeImage(std::span<const std::uint8_t> bytes, const std::string& name,
                  const ReadOptions& options = {});

// Writes a file in the format its extension names (.hdr .pfm .exr .tif .png .jpg).
void writeImage(const std::filesystem::path& path, const Image& image,
                const WriteOptions& options = {});

}  // namespace lumo::image
