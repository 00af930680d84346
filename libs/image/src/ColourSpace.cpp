#include "lumo/image/ColourSpace.h"

#include "lumo/core/Check.h"
#include "lumo/image/Image.h"
#include "lumo/image/ToneMap.h"

namespace lumo::image {

void convertXyzToRec709(Image& image) {
    LUMO_CHECK(image.channels() >= 3);
    const int stride = image.channels();
    float* p = image.data();
    for (std::size_t i = 0; i < image.pixelCount(); ++i, p += stride) {
        const float x = p[0], y = p[1], z = p[2];
        p[0] = 3.2404542f * x - 1.5371385f * y - 0.4985314f * z;
        p[1] = -0.9692660f * x + 1.8760108f * y + 0.0415560f * z;
        p[2] = 0.0556434f * x - 0.2040259f * y + 1.0572252f * z;
    }
}

const std::array<float, 256>& srgbDecodeTable8() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[i] = srgbDecode(static_cast<float>(i) / 255.0f);
        return t;
    }();
    return table;
}

}  // namespace lumo::image
