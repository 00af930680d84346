#include "lumo/image/ImageOps.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "lumo/core/Check.h"
#include "lumo/core/Parallel.h"

namespace lumo::image {

void flipHorizontal(Image& image) {
    const int c = image.channels();
    for (int y = 0; y < image.height(); ++y) {
        float* row = image.row(y);
        for (int x = 0; x < image.width() / 2; ++x)
            std::swap_ranges(row + x * c, row + (x + 1) * c, row + (image.width() - 1 - x) * c);
    }
}

void flipVertical(Image& image) {
    const std::size_t rowValues = static_cast<std::size_t>(image.width()) * image.channels();
    for (int y = 0; y < image.height() / 2; ++y)
        std::swap_ranges(image.row(y), image.row(y) + rowValues, image.row(image.height() - 1 - y));
}

namespace {

// Filter taps for resampling `in` samples to `out`: for each output sample, the first input
// index and normalised weights.
struct Taps {
    std::vector<int> first;
    std::vector<int> count;
    std::vector<float> weights;  // count[i] weights per output, packed
    std::vector<std::size_t> offset;
};

Taps makeTaps(int in, int out) {
    Taps taps;
    const double scale = static_cast<double>(in) / out;  // input pixels per output pixel
    const double radius = std::max(1.0, scale);          // tent half-width in input pixels
    for (int i = 0; i < out; ++i) {
        const double centre = (i + 0.5) * scale;  // in input pixel units
        const int lo = std::max(0, static_cast<int>(std::floor(centre - radius)));
        const int hi = std::min(in - 1, static_cast<int>(std::ceil(centre + radius)));
        taps.first.push_back(lo);
        taps.offset.push_back(taps.weights.size());
        double total = 0;
        std::vector<double> w;
        for (int j = lo; j <= hi; ++j) {
            const double d = std::abs((j + 0.5) - centre) / radius;
            w.push_back(std::max(0.0, 1.0 - d));
            total += w.back();
        }
        if (total <= 0) {  // centre beyond every tap (cannot happen for in >= 1); keep nearest
            w.assign(w.size(), 0.0);
            w[std::min<std::size_t>(w.size() - 1, static_cast<std::size_t>(centre - lo))] = 1.0;
            total = 1;
        }
        taps.count.push_back(static_cast<int>(w.size()));
        for (double v : w) taps.weights.push_back(static_cast<float>(v / total));
    }
    return taps;
}

}  // namespace

Image resize(const Image& image, int width, int height) {
    LUMO_CHECK(width > 0 && height > 0 && !image.empty());
    const int c = image.channels();
    const Taps horizontal = makeTaps(image.width(), width);
    const Taps vertical = makeTaps(image.height(), height);
    Image wide(width, image.height(), c);
    parallelForRange(0, image.height(), 8, [&](std::int64_t y0, std::int64_t y1) {
        for (std::int64_t y = y0; y < y1; ++y) {
            const float* src = image.row(static_cast<int>(y));
            float* dst = wide.row(static_cast<int>(y));
            for (int x = 0; x < width; ++x) {
                const float* w = &horizontal.weights[horizontal.offset[x]];
                for (int k = 0; k < horizontal.count[x]; ++k) {
                    const float* s = src + static_cast<std::size_t>(horizontal.first[x] + k) * c;
                    for (int ch = 0; ch < c; ++ch) dst[x * c + ch] += w[k] * s[ch];
                }
            }
        }
    });
    Image out(width, height, c);
    out.metadata() = image.metadata();
    parallelForRange(0, height, 8, [&](std::int64_t y0, std::int64_t y1) {
        for (std::int64_t y = y0; y < y1; ++y) {
            float* dst = out.row(static_cast<int>(y));
            const float* w = &vertical.weights[vertical.offset[y]];
            for (int k = 0; k < vertical.count[y]; ++k) {
                const float* src = wide.row(vertical.first[y] + k);
                for (int i = 0; i < width * c; ++i) dst[i] += w[k] * src[i];
            }
        }
    });
    return out;
}

void scaleColour(Image& image, float scale) {
    const int c = image.channels();
    const int colour = c == 4 ? 3 : c;
    float* p = image.data();
    for (std::size_t i = 0; i < image.pixelCount(); ++i, p += c)
        for (int ch = 0; ch < colour; ++ch) p[ch] *= scale;
}

}  // namespace lumo::image
