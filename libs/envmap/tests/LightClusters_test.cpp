#include "lumo/envmap/LightClusters.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include <gtest/gtest.h>

#include "lumo/core/Error.h"

namespace lumo::envmap {
namespace {

const glm::vec3 kDiscCentre = glm::normalize(glm::vec3(-0.6f, 0.2f, 0.7f));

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

TEST(LightClusters, BrightestLightSitsOnTheDiscWithinATexel) {
    const Environment env = discMap(128);
    for (int count : {1, 8, 32}) {
        ClusterOptions options;
        options.lightCount = count;
        const auto lights = clusterLights(env, options);
        ASSERT_EQ(lights.size(), std::size_t(count));
        std::size_t best = 0;
        for (std::size_t i = 1; i < lights.size(); ++i)
            if (lights[i].power.g > lights[best].power.g) best = i;
        if (count == 1) continue;  // one light points at the mean of everything
        EXPECT_LT(std::acos(std::min(1.0f, glm::dot(lights[best].direction, kDiscCentre))),
                  std::numbers::pi / 64)
            << count << " lights";
    }
}

TEST(LightClusters, TotalPowerEqualsTheMapIntegral) {
    const Environment env = discMap(128);
    const glm::dvec3 expected = integral(env);
    for (int count : {1, 5, 64}) {
        ClusterOptions options;
        options.lightCount = count;
        const glm::dvec3 total = totalPower(clusterLights(env, options));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(total[c], expected[c], 1e-4 * expected[c]);
    }
}

TEST(LightClusters, WorksOnAnyProjectionAndIsDeterministic) {
    image::Image cube(32, 32 * 6, 3);
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 0; x < cube.width(); ++x) cube.setRgb(x, y, glm::vec3(1.0f + (x * y) % 7));
    const Environment env(std::move(cube), MapLayout{Projection::Cube, CubeLayout::Faces});
    ClusterOptions options;
    options.lightCount = 6;
    const auto a = clusterLights(env, options);
    const auto b = clusterLights(env, options);
    ASSERT_EQ(a.size(), 6u);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].direction, b[i].direction);
        EXPECT_EQ(a[i].power, b[i].power);
    }
    const glm::dvec3 expected = integral(env);
    EXPECT_NEAR(totalPower(a).r, expected.r, 1e-4 * expected.r);
}

TEST(LightClusters, BlackMapGivesOneBlackLight) {
    const auto lights = clusterLights(Environment(image::Image(16, 8, 3)), {});
    ASSERT_EQ(lights.size(), 1u);
    EXPECT_EQ(lights[0].power, glm::vec3(0.0f));
}

TEST(LightClusters, RejectsCountsOutOfRange) {
    const Environment env = discMap(32);
    for (int count : {0, -1, 65537}) {
        ClusterOptions options;
        options.lightCount = count;
        try {
            clusterLights(env, options);
            FAIL() << count;
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()),
                      "light clustering: the light count must be from 1 to 65536, got " +
                          std::to_string(count));
        }
    }
}

}  // namespace
}  // namespace lumo::envmap
