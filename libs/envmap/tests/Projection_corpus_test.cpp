// Our projections against third-party files of the same scene (SOURCES.md in the corpus): the
// Grace Cathedral probe as an angular map and a vertical cross against HDR Shop's lat-long, and
// OpenEXR's Stage cube-face map against its lat-long. Log-luminance correlation >= 0.99 (the
// value pfstools reaches for the angular map is 0.996).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lumo/envmap/Environment.h"
#include "lumo/envmap/Resample.h"
#include "lumo/image/ImageCompare.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ImageOps.h"

namespace lumo::envmap {
namespace {

// The log-luminance correlation of `sourceName` resampled to `target` at `width` against
// `referenceName`; `mirror` flips the source left-right first (to show a mirrored convention
// fails).
double correlationAgainst(const std::string& sourceName, const std::string& referenceName,
                          const MapLayout& target, int width, bool mirror = false) {
    const auto dir = test::corpusDir() / "hdr";
    image::Image input = image::readImage(dir / sourceName);
    if (mirror) image::flipHorizontal(input);
    const Environment source(std::move(input));
    const image::Image reference = image::readImage(dir / referenceName);
    ResampleOptions options;
    options.layout = target;
    options.size = width;
    options.progress = false;
    const image::Image ours = resample(source, options);
    const double r = image::compareImages(ours, reference).logLuminanceCorrelation;
    std::printf("%s%s -> %s vs %s: log-luminance correlation %.4f\n", sourceName.c_str(),
                mirror ? " (mirrored)" : "", layoutName(target).c_str(), referenceName.c_str(), r);
    return r;
}

TEST(ProjectionCorpus, GraceAngularMapMatchesHdrShopLatLong) {
    LUMO_REQUIRE_CORPUS();
    EXPECT_GE(correlationAgainst("grace_probe.hdr", "grace_latlong_512x256.hdr",
                                 {Projection::LatLong}, 512),
              0.99);
}

TEST(ProjectionCorpus, GraceVerticalCrossMatchesHdrShopLatLong) {
    LUMO_REQUIRE_CORPUS();
    EXPECT_GE(correlationAgainst("grace_cross.hdr", "grace_latlong_512x256.hdr",
                                 {Projection::LatLong}, 512),
              0.99);
}

TEST(ProjectionCorpus, StageCubeFaceMapMatchesOpenExrLatLong) {
    LUMO_REQUIRE_CORPUS();
    EXPECT_GE(
        correlationAgainst(
            "StageEnvCube.exr", "StageEnvLatLong.exr",
            {Projection::LatLong, CubeLayout::VerticalCross, LatLongConvention::OpenExr}, 1000),
        0.99);
}

// The conventions are not a coincidence: the mirrored angular map and the Stage cube read as
// HDR Shop's lat-long (centre -Z instead of +Z) both fall far below 0.99.
TEST(ProjectionCorpus, OtherConventionsDoNotMatch) {
    LUMO_REQUIRE_CORPUS();
    EXPECT_LT(correlationAgainst("grace_probe.hdr", "grace_latlong_512x256.hdr",
                                 {Projection::LatLong}, 512, true),
              0.9);
    EXPECT_LT(
        correlationAgainst("StageEnvCube.exr", "StageEnvLatLong.exr", {Projection::LatLong}, 1000),
        0.9);
}

}  // namespace
}  // namespace lumo::envmap
