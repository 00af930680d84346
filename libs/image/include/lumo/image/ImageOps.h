// Whole-image operations for `lumo hdr convert`: mirror, resize, exposure.
#pragma once

#include "lumo/image/Image.h"

namespace lumo::image {

void flipHorizontal(Image& image);  // mirror left <-> right
void flipVertical(Image& image);    // mirror top <-> bottom

// Separable resampling with a tent filter whose support grows with the reduction factor, so
// downsizing averages (no aliasing) and upsizing interpolates bilinearly. Pixel centres at
// (i + 0.5) * scale; edges clamp.
Image resize(const Image& image, int width, int height);

// Multiplies every colour channel (not alpha) by `scale`.
void scaleColour(Image& image, float scale);

}  // namespace lumo::image
