// Ward 2003, "Fast, Robust Image Registration for Compositing High Dynamic Range Photographs
// from Hand-Held Exposures": translation-only alignment of a bracketed stack by median threshold
// bitmaps (MTB), which do not depend on the exposure, searched coarse to fine on an image pyramid.
#pragma once

#include "lumo/image/HdrAssembly.h"

namespace lumo::image {

// A translation in pixels: the aligned frame's pixel (x, y) is the original's (x - dx, y - dy).
struct PixelShift {
    int dx = 0;
    int dy = 0;
    bool operator==(const PixelShift&) const = default;
};

struct AlignmentOptions {
    // Pyramid levels: shifts up to 2^levels - 1 pixels are found. 1..12.
    int levels = 6;
    // Ward's exclusion bitmap: pixels within this many codes of the median are ignored (noise).
    int noiseCodes = 4;
};

// The shift that best aligns `frame` with `reference` (same size): at each level from the
// coarsest, the one of nine candidates around twice the previous shift whose bitmaps differ in
// the fewest non-excluded pixels (Ward section 3). Grey is (54 R + 183 G + 19 B) / 256.
PixelShift findShift(const CodeImage& reference, const CodeImage& frame,
                     const AlignmentOptions& options = {});

// The frame moved by `shift`; pixels moved in from outside repeat the nearest edge pixel.
CodeImage shiftFrame(const CodeImage& frame, PixelShift shift);

// Aligns every frame to the median exposure, in place; returns each frame's shift.
// Throws lumo::Error on a bad stack (checkStack) or options out of range.
std::vector<PixelShift> alignStack(ExposureStack& stack, const AlignmentOptions& options = {});

}  // namespace lumo::image
