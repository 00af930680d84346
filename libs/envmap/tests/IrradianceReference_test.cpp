#include "lumo/envmap/IrradianceReference.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

namespace lumo::envmap {
namespace {

// A lat-long grid of `width` x width/2 cells with exact cell solid angles:
// dOmega = dphi (cos theta0 - cos theta1), +Y up.
struct Grid {
    int width;
    int height() const { return width / 2; }
    std::int64_t count() const { return static_cast<std::int64_t>(width) * height(); }
    ShSample sample(std::int64_t i, glm::vec3 (*radiance)(glm::vec3)) const {
        const int x = static_cast<int>(i % width), y = static_cast<int>(i / width);
        const double pi = glm::pi<double>();
        const double theta0 = pi * y / height(), theta1 = pi * (y + 1) / height();
        const double theta = 0.5 * (theta0 + theta1), phi = 2 * pi * (x + 0.5) / width;
        const glm::vec3 d(static_cast<float>(std::sin(theta) * std::cos(phi)),
                          static_cast<float>(std::cos(theta)),
                          static_cast<float>(std::sin(theta) * std::sin(phi)));
        return {d, (2 * pi / width) * (std::cos(theta0) - std::cos(theta1)), radiance(d)};
    }
};

TEST(IrradianceReference, UniformWhiteEnvironmentGivesPiEverywhere) {
    const Grid grid{512};
    const IrradianceReference reference(grid.count(), [&](std::int64_t i) {
        return grid.sample(i, [](glm::vec3) { return glm::vec3(1.0f); });
    });
    // The midpoint rule on the cosine lobe's edge limits accuracy to about 1e-4 at this size.
    for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0.6f, 0, 0.8f)})
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(reference.irradiance(n)[c], glm::pi<float>(), 1e-3f) << c;
}

TEST(IrradianceReference, UpperHemisphereSkyGivesTheClosedForm) {
    // Radiance 1 above the horizon: E(n) = pi (1 + cos a) / 2 for a normal at angle a from +Y.
    const Grid grid{1024};
    const IrradianceReference reference(grid.count(), [&](std::int64_t i) {
        return grid.sample(i, [](glm::vec3 d) { return glm::vec3(d.y > 0 ? 1.0f : 0.0f); });
    });
    for (float a : {0.0f, 0.5f, 1.2f, 2.0f, 3.0f}) {
        const glm::vec3 n(std::sin(a), std::cos(a), 0.0f);
        EXPECT_NEAR(reference.irradiance(n).g, glm::pi<float>() * (1 + std::cos(a)) / 2, 5e-3f)
            << a;
    }
}

TEST(IrradianceReference, ManyNormalsMatchOneAtATime) {
    const Grid grid{64};
    const IrradianceReference reference(grid.count(), [&](std::int64_t i) {
        return grid.sample(i, [](glm::vec3 d) { return glm::vec3(d.x + 1, d.y * d.y, 2.0f); });
    });
    const std::vector<glm::vec3> normals = {{0, 0, 1}, {0, -1, 0}, {0.8f, 0.6f, 0}};
    const auto all = reference.irradiance(normals);
    for (std::size_t i = 0; i < normals.size(); ++i)
        EXPECT_EQ(all[i], reference.irradiance(normals[i]));
}

}  // namespace
}  // namespace lumo::envmap
