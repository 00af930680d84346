// Radiance RGBE (.hdr .pic .rgbe): Greg Ward's format, own code (fast and hardened).
// Reads flat, old-style RLE and new-style RLE scanlines, mixed in one file; FORMAT=32-bit_rle_rgbe
// and 32-bit_rle_xyze (converted to Rec.709 RGB); EXPOSURE= (divided out); all eight
// orientation strings. A mantissa m with exponent e decodes to m * 2^(e - 136), as Ward's
// reference code, stb_image and OpenImageIO do (no +0.5 offset). Writes new-style RLE.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lumo/image/Image.h"

namespace lumo::image {

struct ReadOptions;

// `name` is the file name used in error messages.
Image decodeRgbe(std::span<const std::uint8_t> bytes, const std::string& name,
                 const ReadOptions& options);

// Encodes RGB (Y and RGBA are converted: luminance replicated, alpha dropped) with header
// FORMAT=32-bit_rle_rgbe and orientation -Y H +X W. Negative and NaN values become 0.
std::vector<std::uint8_t> encodeRgbe(const Image& image);

}  // namespace lumo::image
