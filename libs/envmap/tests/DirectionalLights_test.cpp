#include "lumo/envmap/DirectionalLights.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "TestSupport.h"
#include "lumo/image/ImageIO.h"

namespace lumo::envmap {
namespace {

const std::vector<DirectionalLight> kTwoLights{{{0.0f, 1.0f, 0.0f}, {2.0f, 1.0f, 0.5f}},
                                               {{1.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}}};

TEST(DirectionalLights, WritesVrmlWithTravelDirectionAndOneCommonScale) {
    EXPECT_EQ(lightsToVrml(kTwoLights),
              "#VRML V2.0 utf8\n"
              "# lumo hdr lights: 2 directional lights\n"
              "# power = S * intensity * color, S = 2 W m^-2 (the largest RGB component of any "
              "light; VRML97 limits intensity to [0, 1])\n"
              "DirectionalLight { direction 0 -1 0 color 1 0.5 0.25 intensity 1 }\n"
              "DirectionalLight { direction -1 0 0 color 1 1 1 intensity 0.5 }\n");
}

TEST(DirectionalLights, WritesTextAndJson) {
    EXPECT_EQ(lightsToText(kTwoLights),
              "# direction x y z (unit, towards the light)  power r g b (W m^-2)\n"
              "0 1 0 2 1 0.5\n"
              "1 0 0 1 1 1\n");
    EXPECT_EQ(lightsToJson(kTwoLights),
              "{\"lights\":[{\"direction\":[0,1,0],\"power\":[2,1,0.5]},"
              "{\"direction\":[1,0,0],\"power\":[1,1,1]}]}\n");
    const glm::dvec3 total = totalPower(kTwoLights);
    EXPECT_EQ(total, glm::dvec3(3.0, 2.0, 1.5));
}

TEST(DirectionalLights, BlackLightsGetZeroIntensity) {
    const std::vector<DirectionalLight> black{{{0.0f, 0.0f, -1.0f}, {0.0f, 0.0f, 0.0f}}};
    EXPECT_NE(lightsToVrml(black).find("direction 0 0 1 color 0 0 0 intensity 0 }"),
              std::string::npos);
}

TEST(DirectionalLights, DrawsRegionsAndLightsOnTheToneMappedMap) {
    image::Image grey(32, 16, 3);
    for (float& v : grey.values()) v = 0.5f;
    const Environment env(std::move(grey));
    // +Y is the top row; the light marker is green, the borders red.
    const std::vector<MapRegion> regions{{0, 0, 16, 16}, {16, 0, 32, 16}};
    const std::vector<DirectionalLight> lights{{{0.0f, 0.0f, -1.0f}, {1.0f, 1.0f, 1.0f}}};
    const image::Image map = drawLightMap(env, lights, regions);
    ASSERT_EQ(map.width(), 32);
    EXPECT_EQ(map.rgb(16, 8), glm::vec3(0.0f, 1.0f, 0.0f));  // -Z: the centre
    EXPECT_EQ(map.rgb(5, 0), glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(map.rgb(15, 5), glm::vec3(1.0f, 0.0f, 0.0f));
    const glm::vec3 inside = map.rgb(8, 8);
    EXPECT_GT(inside.r, 0.0f);
    EXPECT_EQ(inside.r, inside.g);
    test::ScratchDir dir;
    writeLightMap(dir / "map.png", map);
    const image::Image back = image::readImage(dir / "map.png");
    EXPECT_EQ(back.width(), 32);
    EXPECT_NEAR(back.rgb(16, 8).g, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace lumo::envmap
