// Median threshold bitmap alignment (Ward 2003; ExposureAlignment.h).
#include "lumo/image/ExposureAlignment.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <numeric>

#include "lumo/core/Error.h"

namespace lumo::image {
namespace {

struct Grey {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> values;
    std::uint8_t at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

Grey toGrey(const CodeImage& frame) {
    Grey grey{frame.width, frame.height, std::vector<std::uint8_t>(frame.pixelCount())};
    for (std::size_t p = 0; p < frame.pixelCount(); ++p)
        grey.values[p] =
            frame.channels == 1
                ? frame.at(p, 0)
                : static_cast<std::uint8_t>(
                      (54 * frame.at(p, 0) + 183 * frame.at(p, 1) + 19 * frame.at(p, 2)) >> 8);
    return grey;
}

// Half size, each pixel the mean of a 2x2 block (Ward's pyramid).
Grey halve(const Grey& grey) {
    Grey half{std::max(1, grey.width / 2), std::max(1, grey.height / 2), {}};
    half.values.resize(static_cast<std::size_t>(half.width) * half.height);
    for (int y = 0; y < half.height; ++y)
        for (int x = 0; x < half.width; ++x) {
            const int x0 = std::min(2 * x, grey.width - 1),
                      x1 = std::min(2 * x + 1, grey.width - 1);
            const int y0 = std::min(2 * y, grey.height - 1),
                      y1 = std::min(2 * y + 1, grey.height - 1);
            half.values[static_cast<std::size_t>(y) * half.width + x] = static_cast<std::uint8_t>(
                (grey.at(x0, y0) + grey.at(x1, y0) + grey.at(x0, y1) + grey.at(x1, y1) + 2) / 4);
        }
    return half;
}

// The median threshold bitmap and the exclusion bitmap (1 = usable), one byte per pixel.
struct Bitmaps {
    std::vector<std::uint8_t> threshold;
    std::vector<std::uint8_t> usable;
};

Bitmaps bitmaps(const Grey& grey, int noise) {
    std::array<std::size_t, 256> histogram{};
    for (std::uint8_t v : grey.values) ++histogram[v];
    int median = 0;
    for (std::size_t count = 0; median < 255; ++median) {
        count += histogram[median];
        if (2 * count >= grey.values.size()) break;
    }
    Bitmaps b;
    b.threshold.resize(grey.values.size());
    b.usable.resize(grey.values.size());
    for (std::size_t p = 0; p < grey.values.size(); ++p) {
        b.threshold[p] = grey.values[p] > median;
        b.usable[p] = std::abs(grey.values[p] - median) > noise;
    }
    return b;
}

// Differing, usable pixels between a and b moved by (dx, dy); pixels moved in from outside are
// not counted.
std::size_t difference(const Bitmaps& a, const Bitmaps& b, int width, int height, int dx, int dy) {
    std::size_t count = 0;
    for (int y = std::max(0, dy); y < std::min(height, height + dy); ++y)
        for (int x = std::max(0, dx); x < std::min(width, width + dx); ++x) {
            const std::size_t pa = static_cast<std::size_t>(y) * width + x;
            const std::size_t pb = static_cast<std::size_t>(y - dy) * width + (x - dx);
            count += (a.threshold[pa] != b.threshold[pb]) & a.usable[pa] & b.usable[pb];
        }
    return count;
}

}  // namespace

PixelShift findShift(const CodeImage& reference, const CodeImage& frame,
                     const AlignmentOptions& options) {
    if (options.levels < 1 || options.levels > 12)
        throw Error("alignment levels must be in 1..12, got " + std::to_string(options.levels));
    if (reference.width != frame.width || reference.height != frame.height)
        throw Error({frame.name}, "cannot align images of different sizes");
    std::vector<Grey> a{toGrey(reference)}, b{toGrey(frame)};
    for (int level = 1; level < options.levels; ++level) {
        a.push_back(halve(a.back()));
        b.push_back(halve(b.back()));
    }
    PixelShift shift;
    for (int level = options.levels - 1; level >= 0; --level) {
        const Bitmaps ba = bitmaps(a[level], options.noiseCodes);
        const Bitmaps bb = bitmaps(b[level], options.noiseCodes);
        const PixelShift centre{2 * shift.dx, 2 * shift.dy};
        // The centre first, so that ties (featureless directions) keep the previous shift.
        PixelShift best = centre;
        std::size_t bestCount =
            difference(ba, bb, a[level].width, a[level].height, centre.dx, centre.dy);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const std::size_t count = difference(ba, bb, a[level].width, a[level].height,
                                                     centre.dx + dx, centre.dy + dy);
                if (count < bestCount) {
                    bestCount = count;
                    best = {centre.dx + dx, centre.dy + dy};
                }
            }
        shift = best;
    }
    return shift;
}

CodeImage shiftFrame(const CodeImage& frame, PixelShift shift) {
    CodeImage out = frame;
    for (int y = 0; y < frame.height; ++y) {
        const int sy = std::clamp(y - shift.dy, 0, frame.height - 1);
        for (int x = 0; x < frame.width; ++x) {
            const int sx = std::clamp(x - shift.dx, 0, frame.width - 1);
            const std::size_t to = static_cast<std::size_t>(y) * frame.width + x;
            const std::size_t from = static_cast<std::size_t>(sy) * frame.width + sx;
            for (int c = 0; c < frame.channels; ++c)
                out.codes[to * frame.channels + c] = frame.codes[from * frame.channels + c];
        }
    }
    return out;
}

std::vector<PixelShift> alignStack(ExposureStack& stack, const AlignmentOptions& options) {
    checkStack(stack);
    std::vector<std::size_t> order(stack.frames.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return stack.exposures[a] < stack.exposures[b];
    });
    const CodeImage reference = stack.frames[order[order.size() / 2]];
    std::vector<PixelShift> shifts(stack.frames.size());
    for (std::size_t j = 0; j < stack.frames.size(); ++j) {
        shifts[j] = findShift(reference, stack.frames[j], options);
        if (shifts[j] != PixelShift{}) stack.frames[j] = shiftFrame(stack.frames[j], shifts[j]);
    }
    return shifts;
}

}  // namespace lumo::image
