// Colour textures back into images: GL's rows run bottom first, images' top first.
#pragma once

#include "lumo/gl/Texture.h"
#include "lumo/image/Image.h"

namespace lumo::raster {

// Level 0 of an RGBA colour texture as an RGB (channels 3) or RGBA (4) float image, top row
// first. Waits for the GPU.
image::Image readImage(const gl::Texture& texture, int channels = 3);

// An RGB, RGBA or Y image into an RGBA32F texture (rows flipped the other way), for tests and
// the tone-mapping of images that were not rendered.
gl::Texture uploadImage(const image::Image& img, const std::string& label);

}  // namespace lumo::raster
