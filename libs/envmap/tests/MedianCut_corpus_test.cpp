// Light extraction on a real probe: HDR Shop's lat-long Grace Cathedral (SOURCES.md).
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lumo/envmap/LightClusters.h"
#include "lumo/envmap/MedianCut.h"
#include "lumo/image/ImageIO.h"

namespace lumo::envmap {
namespace {

glm::dvec3 integral(const Environment& env) {
    glm::dvec3 sum(0.0);
    env.forEachTexel(
        [&](glm::vec3, float omega, glm::vec3 rgb) { sum += glm::dvec3(rgb) * double(omega); });
    return sum;
}

TEST(MedianCutCorpus, LightsOfGraceCarryTheMapIntegral) {
    LUMO_REQUIRE_CORPUS();
    const Environment env(
        image::readImage(test::corpusDir() / "hdr" / "grace_latlong_512x256.hdr"));
    const glm::dvec3 expected = integral(env);
    const MedianCutResult cut = medianCut(env, 64);
    ASSERT_EQ(cut.regions.size(), 64u);
    const glm::dvec3 medianTotal = totalPower(cut.lights);
    ClusterOptions options;
    options.lightCount = 16;
    const auto clusters = clusterLights(env, options);
    ASSERT_EQ(clusters.size(), 16u);
    const glm::dvec3 clusterTotal = totalPower(clusters);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(medianTotal[c], expected[c], 1e-4 * expected[c]);
        EXPECT_NEAR(clusterTotal[c], expected[c], 1e-4 * expected[c]);
    }
}

}  // namespace
}  // namespace lumo::envmap
