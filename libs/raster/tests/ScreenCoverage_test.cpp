// ScreenCoverage: the tiles an object's projected bounds touch, merged into non-overlapping
// rectangles; and, on frames the Renderer draws, every pixel that differs from a one-colour
// background lies inside the frame's DrawnRegion.
#include "lumo/raster/ScreenCoverage.h"

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "RasterTestSupport.h"
#include "lumo/raster/Renderer.h"

namespace lumo::raster {
namespace {

constexpr int kTile = ScreenCoverage::kTileSize;

bool inside(const gl::Rect& r, int x, int y) {
    return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
}

// How many of the rectangles hold pixel (x, y) (window coordinates).
int holders(const std::vector<gl::Rect>& rects, int x, int y) {
    int n = 0;
    for (const gl::Rect& r : rects) n += inside(r, x, y) ? 1 : 0;
    return n;
}

Bounds box(glm::vec3 lower, glm::vec3 upper) {
    Bounds b;
    b.extend(lower);
    b.extend(upper);
    return b;
}

TEST(ScreenCoverage, MarksTheTilesOfAProjectedBoxAndMergesThemIntoRectangles) {
    // Orthographic clip space = the box's own x, y: a box from NDC (-0.5, -0.5) to (0, 0) on a
    // 256 x 128 frame spans pixels [64, 128) x [32, 64), widened by one pixel to [63, 129) x
    // [31, 65): the tiles from 63 / kTile to 128 / kTile in x, 31 / kTile to 64 / kTile in y.
    static_assert(kTile < 31, "the widened edges 63 and 31 must fall in the tile before");
    ScreenCoverage coverage(256, 128);
    coverage.add(glm::mat4(1.0f), box({-0.5f, -0.5f, 0.0f}, {0.0f, 0.0f, 0.5f}));
    const std::vector<gl::Rect> rects = coverage.rects();
    ASSERT_EQ(rects.size(), 1u);  // one run per row, equal in every row: one rectangle
    const int x0 = 63 / kTile * kTile, x1 = (128 / kTile + 1) * kTile;
    const int y0 = 31 / kTile * kTile, y1 = (64 / kTile + 1) * kTile;
    EXPECT_EQ(rects[0], (gl::Rect{x0, y0, x1 - x0, y1 - y0}));
    EXPECT_EQ(coverage.coveredPixels(), (long long)(x1 - x0) * (y1 - y0));
}

TEST(ScreenCoverage, RectanglesNeverOverlapAndHoldEveryMarkedPixel) {
    ScreenCoverage coverage(300, 200);  // not a multiple of the tile size
    // An L of two boxes and one far away (NDC coordinates, orthographic).
    const Bounds boxes[] = {box({-1.0f, -1.0f, 0.0f}, {-0.2f, -0.7f, 0.0f}),
                            box({-1.0f, -1.0f, 0.0f}, {-0.8f, 0.3f, 0.0f}),
                            box({0.6f, 0.6f, 0.0f}, {0.7f, 0.9f, 0.0f})};
    for (const Bounds& b : boxes) coverage.add(glm::mat4(1.0f), b);
    const std::vector<gl::Rect> rects = coverage.rects();
    EXPECT_GE(rects.size(), 3u);
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 300; ++x) ASSERT_LE(holders(rects, x, y), 1) << x << ", " << y;
    for (const Bounds& b : boxes) {
        // Every pixel whose centre lies in a box is held (window = (ndc + 1) / 2 * size).
        for (int y = 0; y < 200; ++y)
            for (int x = 0; x < 300; ++x) {
                const float nx = (x + 0.5f) / 150.0f - 1.0f, ny = (y + 0.5f) / 100.0f - 1.0f;
                if (nx >= b.lower.x && nx <= b.upper.x && ny >= b.lower.y && ny <= b.upper.y) {
                    ASSERT_EQ(holders(rects, x, y), 1) << x << ", " << y;
                }
            }
    }
    for (const gl::Rect& r : rects) {
        EXPECT_LE(r.x + r.width, 300);
        EXPECT_LE(r.y + r.height, 200);
    }
    EXPECT_LT(coverage.coveredPixels(), 300LL * 200 / 2);  // far from the whole frame
}

TEST(ScreenCoverage, ABoxReachingBehindTheCameraCoversTheWholeFrame) {
    const glm::mat4 clipFromWorld = glm::perspective(1.0f, 4.0f / 3.0f, 0.1f, 100.0f);
    ScreenCoverage ahead(64, 48), across(64, 48);
    ahead.add(clipFromWorld, box({-0.1f, -0.1f, -5.1f}, {0.1f, 0.1f, -4.9f}));
    across.add(clipFromWorld, box({-0.1f, -0.1f, -5.0f}, {0.1f, 0.1f, 1.0f}));
    EXPECT_LT(ahead.coveredPixels(), 64 * 48);
    EXPECT_GT(ahead.coveredPixels(), 0);
    ASSERT_EQ(across.rects().size(), 1u);
    EXPECT_EQ(across.rects()[0], (gl::Rect{0, 0, 64, 48}));
}

using DrawnRegionTest = test::RasterTest;

// Small shapes of every kind (a mesh, a transparent mesh, lines, points) spread over a black
// one-colour background: the frame differs from the background only inside the region.
TEST_F(DrawnRegionTest, EveryPixelOutsideTheRegionHoldsTheBackground) {
    const std::string shapes = R"(
Viewpoint { position 0 0 10 }
Transform { translation -3 2 0 children Shape {
  appearance Appearance { material Material { diffuseColor 0.8 0.3 0.2 } }
  geometry Sphere { radius 0.5 } } }
Transform { translation 3 -2 0 children Shape {
  appearance Appearance { material Material { diffuseColor 0.2 0.3 0.8 transparency 0.5 } }
  geometry Box { size 1 1 1 } } }
Shape { appearance Appearance { material Material { emissiveColor 1 1 0 } }
  geometry IndexedLineSet { coord Coordinate { point [ -1 -3 0, 1 -3.2 0 ] } coordIndex [ 0 1 ] } }
Shape { geometry PointSet { coord Coordinate { point [ 2 3 0 ] } color Color { color 0 1 0 } } }
)";
    for (const char* background : {"", "Background { skyColor 0.2 0.3 0.4 }"}) {
        SCOPED_TRACE(background);
        const scene::RenderScene scene =
            test::sceneFromText(std::string("#VRML V2.0 utf8\n") + background + "\n" + shapes);
        constexpr int kW = 160, kH = 120;
        const image::Image frame = renderRaster(scene, kW, kH);
        const DrawnRegion& region = renderer_->drawnRegion();
        ASSERT_TRUE(region.background.has_value());
        long long covered = 0, differing = 0;
        for (const gl::Rect& r : region.rects) covered += (long long)r.width * r.height;
        EXPECT_LT(covered, kW * kH / 2);
        for (int row = 0; row < kH; ++row)
            for (int x = 0; x < kW; ++x) {
                const int y = kH - 1 - row;  // the image's top row first
                // The background as stored, within half-float rounding (the clear's conversion
                // to RGBA16F is the implementation's: 2^-11 relative, with margin).
                const glm::vec3 d = glm::abs(frame.rgb(x, row) - *region.background);
                if (glm::all(glm::lessThanEqual(d, 1e-3f * (glm::abs(*region.background) + 1e-3f))))
                    continue;
                ++differing;
                EXPECT_EQ(holders(region.rects, x, y), 1) << x << ", " << y;
            }
        EXPECT_GT(differing, 50);  // the shapes are drawn
    }
}

// A frame does not depend on the one before: a frame after one whose shapes were elsewhere
// (moved, gone, a changed background, a shape reaching behind the camera) equals, colour and
// depth, the same frame from a fresh Renderer. It guards the Renderer's whole-target depth clear
// and the background pass writing every pixel (docs/RASTER.md: scissored clears were measured
// and left out).
TEST_F(DrawnRegionTest, AFrameAfterAnotherEqualsTheSameFrameRenderedFresh) {
    const auto sceneOf = [](const std::string& background, const std::string& shapes) {
        return test::sceneFromText("#VRML V2.0 utf8\nViewpoint { position 0 0 10 }\n" + background +
                                   "\n" + shapes);
    };
    const auto sphereAt = [](const char* translation) {
        return std::string("Transform { translation ") + translation +
               " children Shape { appearance Appearance { material Material { diffuseColor 0.8 "
               "0.3 0.2 } } geometry Sphere { radius 0.7 } } }\n";
    };
    const std::string grey = "Background { skyColor 0.2 0.3 0.4 }";
    const std::string reachingBehind =
        "Shape { appearance Appearance { material Material { diffuseColor 0.2 0.8 0.3 } } "
        "geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 -1, 1 -1 -1, 0 -0.5 20 ] } "
        "coordIndex [ 0 1 2 ] solid FALSE } }\n";
    // In order, each after the one before: the sphere moves, disappears (a point far off
    // stays), comes back under another background, a triangle reaches behind the camera, and
    // the sphere moves again.
    const std::vector<scene::RenderScene> frames{
        sceneOf(grey, sphereAt("-3 2 0")),
        sceneOf(grey, sphereAt("3 -2 0")),
        sceneOf(grey, "Shape { geometry PointSet { coord Coordinate { point [ 3 2 0 ] } } }"),
        sceneOf("", sphereAt("0 0 0")),
        sceneOf("", sphereAt("2 0 0") + reachingBehind),
        sceneOf("", sphereAt("-2 -1 0"))};
    constexpr int kW = 160, kH = 120;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        SCOPED_TRACE("frame " + std::to_string(i));
        const image::Image after = renderRaster(frames[i], kW, kH);
        const std::vector<float> depthAfter = renderer_->depth().readFloat();
        std::optional<Renderer> kept = std::move(renderer_);
        renderer_.emplace(shaders());
        const image::Image fresh = renderRaster(frames[i], kW, kH);
        const std::vector<float> depthFresh = renderer_->depth().readFloat();
        renderer_ = std::move(kept);
        ASSERT_EQ(depthAfter.size(), depthFresh.size());
        long long differing = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                // Exact: the same draws of the same shapes into the same state.
                const bool same =
                    after.rgb(x, y) == fresh.rgb(x, y) &&
                    depthAfter[std::size_t(y * kW + x)] == depthFresh[std::size_t(y * kW + x)];
                differing += same ? 0 : 1;
            }
        EXPECT_EQ(differing, 0);
    }
}

TEST_F(DrawnRegionTest, ABackgroundOfBandsMakesTheWholeFrameTheRegion) {
    const scene::RenderScene scene = test::sceneFromText(R"(#VRML V2.0 utf8
Background { skyColor [ 0.1 0.2 0.8, 0.9 0.9 1 ] skyAngle [ 1.5 ] }
Shape { geometry Sphere { radius 0.1 } }
)");
    renderRaster(scene, 64, 48);
    const DrawnRegion& region = renderer_->drawnRegion();
    EXPECT_FALSE(region.background.has_value());
    ASSERT_EQ(region.rects.size(), 1u);
    EXPECT_EQ(region.rects[0], (gl::Rect{0, 0, 64, 48}));
}

}  // namespace
}  // namespace lumo::raster
