#include "lumo/envmap/AmbientCube.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace lumo::envmap {
namespace {

TEST(AmbientCube, ReproducesAConstantEnvironmentExactly) {
    const glm::vec3 c(1.0f, 2.0f, 3.0f);
    image::Image latLong(64, 32, 3);
    image::Image cube(16, 16 * 6, 3);
    for (image::Image* image : {&latLong, &cube})
        for (int y = 0; y < image->height(); ++y)
            for (int x = 0; x < image->width(); ++x) image->setRgb(x, y, c);
    const auto check = [&](const Environment& env) {
        const AmbientCube ambient = ambientCube(env);
        for (const glm::vec3& face : ambient)
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(face[k], c[k], 1e-5f * c[k]);
        for (glm::vec3 n : {glm::vec3(1, 2, 3), glm::vec3(-1, 0.5f, -2), glm::vec3(0, -1, 0)}) {
            const glm::vec3 a = evalAmbientCube(ambient, glm::normalize(n));
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], c[k], 1e-5f * c[k]);
        }
    };
    check(Environment(std::move(latLong)));
    check(Environment(std::move(cube), MapLayout{Projection::Cube, CubeLayout::Faces}));
}

TEST(AmbientCube, OneSidedEnvironmentGivesFullHalfAndZero) {
    // Radiance 4 above the horizon, 0 below: +Y sees all of it, -Y none, the side axes half
    // (the weight max(0, n.d)^2 is symmetric about the horizon). Tolerance 1e-5 relative.
    image::Image image(64, 32, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 64; ++x) image.setRgb(x, y, glm::vec3(4.0f));
    const AmbientCube ambient = ambientCube(Environment(std::move(image)));
    EXPECT_NEAR(ambient[2].g, 4.0f, 4e-5f);
    EXPECT_NEAR(ambient[3].g, 0.0f, 4e-5f);
    for (int face : {0, 1, 4, 5}) EXPECT_NEAR(ambient[face].g, 2.0f, 2e-5f) << face;
    EXPECT_NEAR(evalAmbientCube(ambient, {0, 1, 0}).g, 4.0f, 4e-5f);
    EXPECT_NEAR(evalAmbientCube(ambient, {0, -1, 0}).g, 0.0f, 4e-5f);
}

}  // namespace
}  // namespace lumo::envmap
