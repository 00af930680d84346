#include "lumo/envmap/MedianCut.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include <gtest/gtest.h>

#include "lumo/core/Error.h"

namespace lumo::envmap {
namespace {

const glm::vec3 kDiscCentre = glm::normalize(glm::vec3(0.3f, 0.5f, -0.8f));

// A dim sky (0.01) with one disc of radius 2 degrees and radiance 1000 about kDiscCentre.
Environment discMap(int width) {
    image::Image image(width, width / 2, 3);
    const MapGeometry geometry(MapLayout{}, width, width / 2);
    const float cosRadius = std::cos(2.0f * std::numbers::pi_v<float> / 180.0f);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 d = *geometry.direction({x + 0.5f, y + 0.5f});
            image.setRgb(x, y,
                         glm::dot(d, kDiscCentre) > cosRadius ? glm::vec3(1000, 900, 800)
                                                              : glm::vec3(0.01f));
        }
    return Environment(std::move(image));
}

glm::dvec3 integral(const Environment& env) {
    glm::dvec3 sum(0.0);
    env.forEachTexel(
        [&](glm::vec3, float omega, glm::vec3 rgb) { sum += glm::dvec3(rgb) * double(omega); });
    return sum;
}

const DirectionalLight& brightest(const std::vector<DirectionalLight>& lights) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < lights.size(); ++i)
        if (image::luminance(lights[i].power) > image::luminance(lights[best].power)) best = i;
    return lights[best];
}

TEST(MedianCut, GivesTwoToTheKRegionsThatTileTheMap) {
    const Environment env = discMap(128);
    for (int k = 0; k <= 8; ++k) {
        const MedianCutResult result = medianCut(env, 1 << k);
        ASSERT_EQ(result.regions.size(), std::size_t{1} << k) << "k = " << k;
        ASSERT_EQ(result.lights.size(), result.regions.size());
        std::vector<int> covered(128 * 64, 0);
        for (const MapRegion& r : result.regions) {
            ASSERT_LT(r.x0, r.x1);
            ASSERT_LT(r.y0, r.y1);
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x) ++covered[y * 128 + x];
        }
        for (int c : covered) ASSERT_EQ(c, 1) << "k = " << k;
    }
}

TEST(MedianCut, BrightestLightSitsOnTheDiscWithinATexel) {
    const Environment env = discMap(128);
    const double texelAngle = std::numbers::pi / 64;  // radians
    for (int count : {1, 4, 16, 64}) {
        const MedianCutResult result = medianCut(env, count);
        const DirectionalLight& light = brightest(result.lights);
        EXPECT_NEAR(glm::length(light.direction), 1.0f, 1e-5f);
        EXPECT_LT(std::acos(std::min(1.0f, glm::dot(light.direction, kDiscCentre))), texelAngle)
            << count << " lights";
    }
}

TEST(MedianCut, TotalPowerEqualsTheMapIntegral) {
    const Environment env = discMap(128);
    const glm::dvec3 expected = integral(env);
    for (int count : {1, 2, 32, 256}) {
        const glm::dvec3 total = totalPower(medianCut(env, count).lights);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(total[c], expected[c], 1e-4 * expected[c]);
    }
}

TEST(MedianCut, CutsAlongTheLongerAngularSide) {
    // A uniform map: the first cut halves longitude (360 x 180 degrees), the second each half's
    // longitude again (180 degrees wide x cos 0 against 180 high: ties cut columns).
    image::Image image(64, 32, 3);
    for (float& v : image.values()) v = 1.0f;
    const MedianCutResult two = medianCut(Environment(std::move(image)), 2);
    EXPECT_EQ(two.regions[0].x1, 32);
    EXPECT_EQ(two.regions[0].y1, 32);
}

TEST(MedianCut, RejectsCountsThatAreNotPowersOfTwo) {
    const Environment env = discMap(32);
    for (int count : {0, 3, 12, -4, 131072}) {
        try {
            medianCut(env, count);
            FAIL() << count;
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()),
                      "median cut: the light count must be a power of two from 1 to 65536, got " +
                          std::to_string(count));
        }
    }
}

TEST(MedianCut, NeedsALatLongMapAndLatLongEnvironmentMakesOne) {
    image::Image square(32, 32, 3);
    for (float& v : square.values()) v = 2.0f;
    const Environment angular(std::move(square));
    try {
        medianCut(angular, 4);
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "median cut needs a lat-long map, got angular");
    }
    const Environment latLong = latLongEnvironment(angular);
    EXPECT_EQ(latLong.layout().projection, Projection::LatLong);
    const glm::dvec3 total = totalPower(medianCut(latLong, 4).lights);
    // A constant map of 2: power 2 x 4 pi whatever the projection (resampling error 1e-3).
    EXPECT_NEAR(total.g, 8.0 * std::numbers::pi, 1e-3 * 8.0 * std::numbers::pi);
}

}  // namespace
}  // namespace lumo::envmap
