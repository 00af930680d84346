// 8-bit (and 16-bit PNG) formats through stb_image: PNG, JPEG, GIF, BMP, PPM/PGM, TGA, decoded
// from sRGB to linear. Writes PNG (8 or 16 bits) and JPEG after tone mapping and sRGB encoding.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "lumo/image/Image.h"

namespace lumo::image {

struct ReadOptions;
struct WriteOptions;

Image decodeLdr(std::span<const std::uint8_t> bytes, const std::string& name,
                const ReadOptions& options);

// Tone maps with options.toneMap, encodes, writes PNG or JPEG as the extension says.
void writeLdr(const std::filesystem::path& path, const Image& image, const WriteOptions& options);

}  // namespace lumo::image
