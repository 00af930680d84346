// Ward's MTB alignment finds a known translation between two differently exposed frames.
#include <cmath>

#include <gtest/gtest.h>

#include "lumo/image/ExposureAlignment.h"

namespace lumo::image {
namespace {

// A smooth, textured scene seen at `time` through code = 255 (E t)^(1/2.2), moved by (dx, dy).
CodeImage frameOf(double time, int dx, int dy) {
    CodeImage frame{"f", 160, 120, 1, {}};
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const double u = x - dx, v = y - dy;
            const double e = 0.3 * (1.2 + std::sin(u * 0.21) * std::cos(v * 0.17) +
                                    0.5 * std::sin((u + v) * 0.05));
            frame.codes.push_back(static_cast<std::uint8_t>(
                std::lround(std::min(255.0, 255.0 * std::pow(e * time, 1 / 2.2)))));
        }
    return frame;
}

// The texture repeats every 30 pixels or so, so the search stops at 3 levels (shifts up to 7)
// lest a coarse level lock onto the next period.
TEST(ExposureAlignment, FindsAKnownShiftAcrossExposures) {
    const CodeImage reference = frameOf(1.0, 0, 0);
    const CodeImage moved = frameOf(0.25, -5, 3);
    const PixelShift shift = findShift(reference, moved, {.levels = 3});
    EXPECT_EQ(shift, (PixelShift{5, -3}));
    // Shifting back lines the frames up away from the edges.
    const CodeImage back = shiftFrame(moved, shift);
    const CodeImage expected = frameOf(0.25, 0, 0);
    for (int y = 10; y < 110; ++y)
        for (int x = 10; x < 150; ++x) {
            const std::size_t p = static_cast<std::size_t>(y) * 160 + x;
            ASSERT_EQ(back.codes[p], expected.codes[p]) << x << "," << y;
        }
}

TEST(ExposureAlignment, AlignsAStackToItsMedianExposure) {
    ExposureStack stack;
    stack.frames = {frameOf(0.25, 2, 0), frameOf(1, 0, 0), frameOf(4, -3, 4)};
    stack.exposures = {0.25, 1, 4};
    const auto shifts = alignStack(stack, {.levels = 3});
    ASSERT_EQ(shifts.size(), 3u);
    EXPECT_EQ(shifts[0], (PixelShift{-2, 0}));
    EXPECT_EQ(shifts[1], (PixelShift{0, 0}));
    EXPECT_EQ(shifts[2], (PixelShift{3, -4}));
}

}  // namespace
}  // namespace lumo::image
