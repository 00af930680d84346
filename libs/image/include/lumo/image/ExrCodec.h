// OpenEXR through the OpenEXR 3 library: scanline and tiled files (level 0), half, float and
// uint channels, RGB, RGBA, Y and luminance/chroma images, the first part of multipart files,
// the envmap attribute. Writes half or float, ZIP or PIZ, with the envmap attribute.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "lumo/image/Image.h"

namespace lumo::image {

struct ReadOptions;
struct WriteOptions;

Image decodeExr(std::span<const std::uint8_t> bytes, const std::string& name,
                const ReadOptions& options);

// Writes to `path` directly (callers make it atomic); throws lumo::Error on failure.
void writeExr(const std::filesystem::path& path, const Image& image, const WriteOptions& options);

}  // namespace lumo::image
