// TIFF through libtiff: 32-bit float, 16- and 8-bit integer (8-bit sRGB-decoded, 16-bit taken as
// linear unless tagged otherwise), greyscale and RGB(A), strips and tiles, and the SGI LogLuv HDR
// encodings (SGILOG, SGILOG24, decoded to XYZ then Rec.709 RGB). Writes 32-bit float.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "lumo/image/Image.h"

namespace lumo::image {

struct ReadOptions;
struct WriteOptions;

Image decodeTiff(std::span<const std::uint8_t> bytes, const std::string& name,
                 const ReadOptions& options);

void writeTiff(const std::filesystem::path& path, const Image& image, const WriteOptions& options);

}  // namespace lumo::image
