#include "lumo/raster/Readback.h"

#include <vector>

#include "lumo/core/Check.h"

namespace lumo::raster {

image::Image readImage(const gl::Texture& texture, int channels) {
    LUMO_CHECK(channels == 3 || channels == 4);
    const int w = texture.desc().width, h = texture.desc().height;
    const std::vector<float> texels = texture.readFloat(0, 0);
    image::Image out(w, h, channels);
    for (int y = 0; y < h; ++y) {
        const float* src = texels.data() + std::size_t(h - 1 - y) * w * 4;
        float* dst = out.row(y);
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c)
                dst[std::size_t(x) * channels + c] = src[std::size_t(x) * 4 + c];
    }
    return out;
}

gl::Texture uploadImage(const image::Image& img, const std::string& label) {
    const int w = img.width(), h = img.height(), c = img.channels();
    gl::Texture texture(label, {.format = gl::TextureFormat::RGBA32F, .width = w, .height = h});
    std::vector<float> texels(std::size_t(w) * h * 4, 1.0f);
    for (int y = 0; y < h; ++y) {
        const float* src = img.row(h - 1 - y);
        float* dst = texels.data() + std::size_t(y) * w * 4;
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k) {
                const int from = c >= 3 ? (k < c ? k : -1) : (k < 3 ? 0 : -1);
                if (from >= 0) dst[std::size_t(x) * 4 + k] = src[std::size_t(x) * c + from];
            }
    }
    texture.upload({}, std::span<const float>(texels));
    return texture;
}

}  // namespace lumo::raster
