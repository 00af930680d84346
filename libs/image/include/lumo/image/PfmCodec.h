// Portable Float Map (.pfm), own code: "PF" (RGB) and "Pf" (greyscale); the scale's sign gives
// the byte order (negative: little-endian); rows are stored bottom to top. |scale| is kept in
// the metadata and not applied, as Paul Debevec's and OpenImageIO's readers do.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lumo/image/Image.h"

namespace lumo::image {

struct ReadOptions;

Image decodePfm(std::span<const std::uint8_t> bytes, const std::string& name,
                const ReadOptions& options);

// Little-endian, scale -1. One channel writes "Pf"; three or four write "PF" (alpha dropped).
std::vector<std::uint8_t> encodePfm(const Image& image);

}  // namespace lumo::image
