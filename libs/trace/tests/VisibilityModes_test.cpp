// Ambient occlusion and shadow visibility against closed forms, and the AOVs of the first hit.
#include "lumo/trace/VisibilityModes.h"

#include <atomic>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "TraceTestScenes.h"
#include "lumo/core/Error.h"
#include "lumo/trace/Renderer.h"

namespace lumo::trace {
namespace {

using test::addLight;
using test::lambertian;
using test::lookingDown;
using test::planeScene;

// Under a parallel ceiling at height h, a cosine-weighted direction at theta is occluded within
// R when h / cos(theta) < R; cos^2(theta) is uniform, so AO = P(cos theta < h / R) = (h / R)^2.
TEST(AmbientOcclusion, UnderAParallelCeilingIsHeightOverRadiusSquared) {
    scene::RenderScene rs = planeScene(lambertian(glm::vec3(0.5f)));
    // The ceiling: a second, one-sided-looking plane at y = 1 (two-sided for rays).
    scene::Shape ceiling = rs.shapes[0];
    ceiling.worldFromObject = glm::translate(glm::mat4(1.0f), {0, 1, 0}) * ceiling.worldFromObject;
    rs.shapes.push_back(ceiling);
    rs = lookingDown(std::move(rs), 0.5f);  // between the planes, looking at the floor
    const EmbreeScene scene(rs);
    RenderOptions options;
    options.mode = RenderMode::AmbientOcclusion;
    options.width = options.height = 2;
    options.samplesPerPixel = 4096;
    for (const double radius : {0.5, 2.0, 4.0}) {
        options.visibility.aoRadius = radius;
        const image::Image img = render(scene, options);
        const double expected = radius <= 1 ? 1.0 : 1 / (radius * radius);
        // 4 pixels x 4096 samples: standard error at most 0.004.
        double mean = 0;
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) mean += img.rgb(x, y).r / 4.0;
        EXPECT_NEAR(mean, expected, 0.016) << "radius " << radius;
    }
}

// A box over x in [-3, -1], z in [-1, 1] at height 1, under a light straight down.
TEST(ShadowVisibility, IsOneWhereALightIsSeenAndZeroWhereBlocked) {
    scene::RenderScene rs = lookingDown(planeScene(lambertian(glm::vec3(0.5f))), 10);
    test::addBox(rs, {-2, 1, 0}, {2, 0.2f, 2});
    scene::Light sun;
    sun.direction = {0, -1, 0};
    addLight(rs, sun);
    const EmbreeScene scene(rs);
    VisibilityOptions options;
    // Rays straight down from height y0 (0.5: under the box, 5: above it).
    auto at = [&](double x, double z, double y0) {
        return shadowVisibility(scene, CameraRay{Ray{{x, y0, z}, {0, -1, 0}}, 0, 1e30}, options);
    };
    EXPECT_EQ(at(-2, 0.5, 0.5), 0.0);  // floor under the box
    EXPECT_EQ(at(1, 0.5, 5), 1.0);     // open floor
    EXPECT_EQ(at(-2, 3, 5), 1.0);      // beside the box
    EXPECT_EQ(at(-2, 0.5, 5), 1.0);    // the box's own top sees the light
    options.light = 0;
    EXPECT_EQ(at(-2, 0.5, 0.5), 0.0);
    EXPECT_EQ(at(1, 0.5, 5), 1.0);
    options.light = 1;
    EXPECT_THROW(checkVisibilityOptions(rs, options), Error);
}

TEST(TraceAovs, DepthNormalAndAlbedoOfThePlaneSeenFromAbove) {
    scene::RenderScene rs = lookingDown(planeScene(lambertian({0.2f, 0.4f, 0.6f})));
    const EmbreeScene scene(rs);
    RenderOptions options;
    options.width = options.height = 3;
    options.jitter = false;
    options.aovs = {true, true, true};
    const RenderResult r = renderImages(scene, options);
    EXPECT_TRUE(r.complete());
    // The centre pixel's ray is the view axis: depth 5 exactly (float Embree t: 1e-5).
    EXPECT_NEAR(r.depth.rgb(1, 1).r, 5.0f, 5e-5f);
    // Off-axis pixels: 5 / cos of the ray's angle, > 5.
    EXPECT_GT(r.depth.rgb(0, 0).r, 5.0f);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 3; ++x) {
            EXPECT_NEAR(r.normal.rgb(x, y).y, 1.0f, 1e-6f);
            EXPECT_EQ(r.albedo.rgb(x, y), glm::vec3(0.2f, 0.4f, 0.6f));
        }
    }
}

TEST(TraceRendererCancel, CancelledBeforeStartRendersNoTile) {
    scene::RenderScene rs = lookingDown(planeScene(lambertian(glm::vec3(0.5f))));
    scene::Light sun;
    sun.direction = {0, -1, 0};
    addLight(rs, sun);
    const EmbreeScene scene(rs);
    std::atomic<bool> cancel{true};
    RenderOptions options;
    options.width = options.height = 40;
    options.cancel = &cancel;
    const RenderResult r = renderImages(scene, options);
    EXPECT_EQ(r.tilesDone, 0);
    EXPECT_EQ(r.tilesTotal, 9);
    for (float v : r.image.values()) ASSERT_EQ(v, 0.0f);
    cancel = false;
    const RenderResult full = renderImages(scene, options);
    EXPECT_TRUE(full.complete());
    EXPECT_NEAR(full.image.rgb(20, 20).r, 0.5f, 1e-5f);
}

}  // namespace
}  // namespace lumo::trace
