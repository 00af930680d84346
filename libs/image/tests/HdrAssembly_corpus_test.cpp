// HDR assembly of Debevec's Memorial Church sequence against Debevec's own merge
// (corpus/exposures/SOURCES.md). OpenCV 4.6 reaches a log-luminance correlation of 0.990.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lumo/image/ExposureList.h"
#include "lumo/image/HdrAssembly.h"
#include "lumo/image/ImageCompare.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

std::filesystem::path memorialDir() {
    return test::corpusDir() / "exposures" / "memorial";
}

ExposureStack memorialStack(const std::filesystem::path& list) {
    ExposureStack stack;
    for (const ExposureEntry& entry : readExposureList(list)) {
        stack.frames.push_back(readCodeImage(entry.path));
        stack.exposures.push_back(entry.exposure);
    }
    return stack;
}

TEST(HdrAssemblyCorpus, BothListFormatsGiveTheSameRelativeExposures) {
    LUMO_REQUIRE_CORPUS();
    const auto shop = readExposureList(memorialDir() / "memorial.hdr_image_list.txt");
    const auto seconds = readExposureList(memorialDir() / "times_seconds.txt");
    ASSERT_EQ(shop.size(), 16u);
    ASSERT_EQ(seconds.size(), 16u);
    for (std::size_t j = 0; j < shop.size(); ++j) {
        EXPECT_EQ(shop[j].path, seconds[j].path);
        // HDR Shop's list divides by f/8 squared (ExposureList.h).
        EXPECT_NEAR(shop[j].exposure * 64, seconds[j].exposure, 1e-12 * seconds[j].exposure);
    }
    EXPECT_DOUBLE_EQ(seconds.front().exposure, 32.0);
}

double correlationWithReference(const Image& merged, const char* what) {
    const Image reference = readImage(memorialDir() / "memorial_reference.hdr");
    const ImageDifference d = compareImages(merged, reference);
    std::printf("[ measured ] %s: log-luminance correlation %.4f, scale %.4g\n", what,
                d.logLuminanceCorrelation, d.bestFitScale);
    for (float v : merged.values()) EXPECT_TRUE(std::isfinite(v) && v > 0) << what;
    return d.logLuminanceCorrelation;
}

// Measured: 0.9985 (Debevec), 0.9975 (Robertson), 0.973 with eq. 6's plain hat weights, whose
// equal say for Memorial's black-level floor (codes near 18 in short exposures) lifts dark pixels.
TEST(HdrAssemblyCorpus, DebevecMergeOfMemorialMatchesDebevecsOwn) {
    LUMO_REQUIRE_CORPUS();
    const ExposureStack stack = memorialStack(memorialDir() / "times_seconds.txt");
    const ResponseCurve curve = recoverResponseDebevec(stack);
    EXPECT_GE(correlationWithReference(mergeExposures(stack, curve), "Debevec"), 0.99);
    EXPECT_GE(correlationWithReference(mergeExposures(stack, curve, MergeMethod::DebevecHat),
                                       "Debevec, hat weights"),
              0.97);
}

TEST(HdrAssemblyCorpus, RobertsonMergeOfMemorialMatchesDebevecsOwn) {
    LUMO_REQUIRE_CORPUS();
    const ExposureStack stack = memorialStack(memorialDir() / "times_seconds.txt");
    const ResponseCurve curve = recoverResponseRobertson(stack);
    EXPECT_GE(
        correlationWithReference(mergeExposures(stack, curve, MergeMethod::Robertson), "Robertson"),
        0.99);
}

}  // namespace
}  // namespace lumo::image
