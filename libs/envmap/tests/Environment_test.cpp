// Environment.h: layout detection, bilinear lookups continuous across seams, texel iteration.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lumo/core/Error.h"
#include "lumo/envmap/Environment.h"

namespace lumo::envmap {
namespace {

// A smooth test radiance: positive, low order in the direction.
glm::vec3 smoothSky(glm::vec3 d) {
    return {1.5f + d.x + 0.3f * d.y * d.z, 1.2f + 0.8f * d.y, 1.0f + 0.5f * d.z - 0.2f * d.x};
}

// A map of `layout` holding smoothSky at every pixel centre.
Environment makeSmooth(const MapLayout& layout, int size) {
    const glm::ivec2 dims = mapImageSize(layout, size);
    const MapGeometry g(layout, dims.x, dims.y);
    image::Image img(dims.x, dims.y, 3);
    for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x)
            if (const auto d = g.direction({x + 0.5f, y + 0.5f})) img.setRgb(x, y, smoothSky(*d));
    return Environment(std::move(img), layout);
}

std::string errorOf(int w, int h) {
    try {
        Environment env(image::Image(w, h, 3));
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(Environment, DetectsLayoutFromAspectAndEnvmapAttribute) {
    EXPECT_EQ(detectLayout(image::Image(64, 32, 3)).projection, Projection::LatLong);
    EXPECT_EQ(detectLayout(image::Image(32, 32, 3)).projection, Projection::Angular);
    EXPECT_EQ(detectLayout(image::Image(24, 32, 3)).cube, CubeLayout::VerticalCross);
    EXPECT_EQ(detectLayout(image::Image(32, 24, 3)).cube, CubeLayout::HorizontalCross);
    EXPECT_EQ(detectLayout(image::Image(8, 48, 3)).cube, CubeLayout::ExrStack);
    image::Image exr(64, 32, 3);
    exr.metadata().envmap = image::EnvmapKind::LatLong;
    EXPECT_EQ(detectLayout(exr).latLong, LatLongConvention::OpenExr);
}

TEST(Environment, SizeThatFitsNoProjectionIsAnErrorNamingIt) {
    EXPECT_EQ(errorOf(300, 200),
              "cannot tell the projection of a 300x200 image: expected 2:1 (lat-long), 1:1 "
              "(angular map or mirror ball), 3:4 (vertical cross), 4:3 (horizontal cross) or 1:6 "
              "(cube faces stacked)");
    EXPECT_EQ(errorOf(0, 0), "an environment map needs pixels, got 0x0");
}

TEST(Environment, ReplacesNonFiniteValuesByZero) {
    image::Image img(8, 4, 3);
    img.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
    img.at(2, 1, 2) = std::numeric_limits<float>::infinity();
    const Environment env(std::move(img));
    EXPECT_EQ(env.nonFiniteCount(), 2u);
    EXPECT_EQ(env.image().at(1, 1, 0), 0.0f);
}

TEST(Environment, BilinearLookupIsContinuousAcrossCubeSeams) {
    // Along circles that cross every face edge, the lookup must follow the smooth function
    // (gradient about 1 per radian) within 1e-2 on 32-pixel faces: a tap beyond an edge reads
    // the nearest texel of the neighbour face, up to half a texel (0.03 rad) from the extended
    // plane's point (measured worst: 4.1e-3, at the corners). A neighbour read in the wrong
    // orientation would be off by ~1.
    for (CubeLayout cube : {CubeLayout::Faces, CubeLayout::VerticalCross,
                            CubeLayout::HorizontalCross, CubeLayout::ExrStack}) {
        const Environment env = makeSmooth({Projection::Cube, cube}, 32);
        float worst = 0;
        for (int k = 0; k < 3600; ++k) {
            const float t = 2.0f * std::numbers::pi_v<float> * k / 3600.0f;
            for (glm::vec3 d : {glm::vec3(std::cos(t), std::sin(t), 0.3f),
                                glm::vec3(0.2f, std::cos(t), std::sin(t)),
                                glm::vec3(std::sin(t), 0.45f, std::cos(t))}) {
                const glm::vec3 n = glm::normalize(d);
                const glm::vec3 diff = env.radiance(n) - smoothSky(n);
                worst = std::max(worst,
                                 std::max({std::abs(diff.x), std::abs(diff.y), std::abs(diff.z)}));
            }
        }
        EXPECT_LT(worst, 1e-2f) << layoutName({Projection::Cube, cube});
    }
}

TEST(Environment, BilinearLookupIsContinuousAcrossLatLongWrapAndPoles) {
    const Environment env = makeSmooth({Projection::LatLong}, 128);
    float worst = 0;
    for (int k = 0; k < 2000; ++k) {
        const float t = 2.0f * std::numbers::pi_v<float> * k / 2000.0f;
        // Through both poles and across the +Z wrap.
        for (glm::vec3 d : {glm::vec3(0.1f * std::cos(t), std::sin(t), std::cos(t)),
                            glm::vec3(std::sin(t), 0.2f, std::cos(t))}) {
            const glm::vec3 n = glm::normalize(d);
            const glm::vec3 diff = env.radiance(n) - smoothSky(n);
            worst = std::max(worst, glm::length(diff));
        }
    }
    EXPECT_LT(worst, 5e-3f);
}

TEST(Environment, FilteredLookupAveragesTheFootprint) {
    // Over a cone of half-angle alpha about +Y the mean of smoothSky's green (1.2 + 0.8 y) is
    // 1.2 + 0.8 (1 + cos alpha) / 2.
    const Environment env = makeSmooth({Projection::LatLong}, 256);
    const float alpha = 0.5f;
    const float omega = 2 * std::numbers::pi_v<float> * (1 - std::cos(alpha));
    const glm::vec3 filtered = env.radianceFiltered({0, 1, 0}, omega);
    EXPECT_NEAR(filtered.g, 1.2f + 0.8f * (1 + std::cos(alpha)) / 2, 2e-3f);
    EXPECT_NEAR(env.radianceFiltered({0, 1, 0}, 1e-8f).g, 2.0f, 1e-3f);
}

TEST(Environment, TexelsCoverTheSphereOnce) {
    // Sum of solid angles 4 pi (1e-5 relative) and of d * omega zero: every direction once. The
    // moment is 1e-4 for lat-long and cubes; disc maps, whose rim texels span several degrees of
    // a strongly curved mapping at 48 pixels, give 5e-3 (angular) and 1.6e-3 (mirror ball), so
    // 1e-2 there.
    for (const MapLayout layout :
         {MapLayout{Projection::LatLong}, MapLayout{Projection::Angular},
          MapLayout{Projection::MirrorBall}, MapLayout{Projection::Cube, CubeLayout::VerticalCross},
          MapLayout{Projection::Cube, CubeLayout::HorizontalCross}}) {
        const Environment env = makeSmooth(layout, 48);
        double sum = 0;
        glm::dvec3 moment(0.0);
        env.forEachTexel([&](glm::vec3 d, float omega, glm::vec3) {
            sum += omega;
            moment += glm::dvec3(d) * static_cast<double>(omega);
        });
        EXPECT_NEAR(sum / (4 * std::numbers::pi), 1.0, 1e-5) << layoutName(layout);
        const bool disc =
            layout.projection == Projection::Angular || layout.projection == Projection::MirrorBall;
        EXPECT_LT(glm::length(moment), disc ? 1e-2 : 1e-4) << layoutName(layout);
    }
    const Environment cross = makeSmooth({Projection::Cube, CubeLayout::VerticalCross}, 8);
    EXPECT_EQ(cross.texelCount(), 6 * 64);
}

TEST(Environment, FromFacesStacksOpenGlFaces) {
    std::array<image::Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[f] = image::Image(4, 4, 3);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) faces[f].setRgb(x, y, glm::vec3(float(f)));
    }
    const Environment env = Environment::fromFaces(std::move(faces));
    EXPECT_EQ(env.radiance({0, 0, -1}).r, 5.0f);
    EXPECT_EQ(env.radiance({0, 1, 0}).r, 2.0f);
    EXPECT_EQ(splitFaces(env.image())[3].rgb(1, 1).r, 3.0f);
}

}  // namespace
}  // namespace lumo::envmap
