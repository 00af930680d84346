// Tone mapping a real light probe: the black outside the angular map's circle must stay black
// and the probe itself must stay visible, for every operator. (OpenCV's Drago paints the outside
// white; its Mantiuk returns a black disc.)
#include <cmath>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ToneMap.h"

namespace lumo::image {
namespace {

TEST(ToneMapCorpus, LightProbeKeepsItsBlackSurroundAndVisibleDiscForEveryOperator) {
    LUMO_REQUIRE_CORPUS();
    const Image probe = readImage(test::corpusDir() / "hdr" / "grace_probe.hdr");
    const float centre = probe.width() / 2.0f;
    for (const std::string& name : toneMapOperatorNames()) {
        ToneMapSettings settings;
        settings.op = *parseToneMapOperator(name);
        settings.autoExposure =
            settings.op != ToneMapOperator::Photographic && settings.op != ToneMapOperator::Drago;
        const Image display = toneMap(probe, settings);
        double insideSum = 0;
        std::size_t inside = 0, blackOutside = 0, outside = 0;
        for (int y = 0; y < probe.height(); ++y) {
            for (int x = 0; x < probe.width(); ++x) {
                const float r = std::hypot(x + 0.5f - centre, y + 0.5f - centre) / centre;
                const glm::vec3 d = display.rgb(x, y);
                for (int c = 0; c < 3; ++c) ASSERT_TRUE(d[c] >= 0.0f && d[c] <= 1.0f);
                if (r < 0.95f) {
                    insideSum += luminance(d);
                    ++inside;
                } else if (r > 1.02f && probe.rgb(x, y) == glm::vec3(0.0f)) {
                    ++outside;
                    blackOutside += d == glm::vec3(0.0f);
                }
            }
        }
        ASSERT_GT(outside, 100000u) << name;  // the corners of a 1000x1000 angular map
        EXPECT_EQ(blackOutside, outside) << name << ": black surround not kept black";
        EXPECT_GT(insideSum / inside, 0.05) << name << ": probe disc is (nearly) black";
        EXPECT_LT(insideSum / inside, 0.95) << name << ": probe disc is (nearly) white";
    }
}

}  // namespace
}  // namespace lumo::image
