// Every HDR file of the shared corpus reads, and its statistics match OpenImageIO's.
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ImageStatistics.h"

namespace lumo::image {
namespace {

struct Reference {
    const char* file;
    int width, height;
    double max[3];
    double mean[3];
};

// `oiiotool --stats FILE` (OpenImageIO 2.4.7, Debian 12), the tool that produced the rounded
// table in ../shared/corpus/hdr/SOURCES.md.
const Reference kReferences[] = {
    {"grace_probe.hdr", 1000, 1000, {652, 524, 246}, {0.531510, 0.286848, 0.354679}},
    {"grace_cross.hdr", 768, 1024, {2352, 1904, 712}, {1.469827, 0.840834, 1.026023}},
    {"grace_latlong_512x256.hdr", 512, 256, {388, 320, 138}, {0.626794, 0.375081, 0.500547}},
    {"grace_latlong_pbrt.exr",
     1024,
     512,
     {18.375, 15.070312, 6.894531},
     {0.019609, 0.011768, 0.015712}},
    {"uffizi_latlong_256x128.hdr",
     256,
     128,
     {13.75, 13.5625, 15.875},
     {1.785362, 1.755812, 2.033847}},
    {"StageEnvCube.exr", 256, 1536, {4096, 4096, 4096}, {2.487498, 3.150432, 4.286106}},
    {"StageEnvLatLong.exr", 1000, 500, {4096, 4096, 4096}, {2.186420, 2.763721, 3.754086}},
    {"oiio_test-2_le.pfm",
     240,
     240,
     {1.378121, 1.378121, 1.378121},
     {0.042389, 0.042389, 0.042389}},
};

constexpr double kRelativeTolerance = 1e-3;

TEST(ImageIOCorpus, EveryHdrFileMatchesOpenImageIOStatistics) {
    LUMO_REQUIRE_CORPUS();
    for (const Reference& ref : kReferences) {
        const auto path = test::corpusDir() / "hdr" / ref.file;
        const Image image = readImage(path);
        ASSERT_EQ(image.width(), ref.width) << ref.file;
        ASSERT_EQ(image.height(), ref.height) << ref.file;
        const auto stats = computeStatistics(image);
        ASSERT_GE(stats.size(), 3u) << ref.file;
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(stats[c].max, ref.max[c], kRelativeTolerance * ref.max[c])
                << ref.file << " channel " << c;
            EXPECT_NEAR(stats[c].mean, ref.mean[c], kRelativeTolerance * ref.mean[c])
                << ref.file << " channel " << c;
            EXPECT_EQ(stats[c].nanCount + stats[c].infCount, 0u) << ref.file;
        }
    }
}

TEST(ImageIOCorpus, ReadsTheEnvmapAttributeOfOpenExrFiles) {
    LUMO_REQUIRE_CORPUS();
    EXPECT_EQ(readImage(test::corpusDir() / "hdr" / "StageEnvCube.exr").metadata().envmap,
              EnvmapKind::Cube);
    EXPECT_EQ(readImage(test::corpusDir() / "hdr" / "StageEnvLatLong.exr").metadata().envmap,
              EnvmapKind::LatLong);
}

TEST(ImageIOCorpus, ReadsTheMemorialExposures) {
    LUMO_REQUIRE_CORPUS();
    const auto folder = test::corpusDir() / "exposures" / "memorial";
    const Image reference = readImage(folder / "memorial_reference.hdr");
    EXPECT_GT(reference.width(), 0);
    const Image png = readImage(folder / "memorial0061.png");
    EXPECT_EQ(png.metadata().sourceFormat, "PNG");
    for (float v : png.values()) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

}  // namespace
}  // namespace lumo::image
