// The lumo binary end to end: what a user sees on stdout and stderr, exit codes, and the files
// it leaves (never a partial one).
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "LumoProcess.h"
#include "TestSupport.h"
#include "lumo/core/FileIO.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/TestPatterns.h"

namespace lumo {
namespace {

using testing::HasSubstr;

using test::CliRun;
using test::lumo;
using test::quoted;

class Cli : public testing::Test {
protected:
    void SetUp() override { image::writeImage(dir / "sky.hdr", image::makeSkyPanorama(64, 32)); }
    test::ScratchDir dir;
};

TEST_F(Cli, InfoPrintsSizeAndStatisticsAsJson) {
    const CliRun run = lumo(dir, "hdr info --json " + quoted(dir / "sky.hdr"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_THAT(run.out, HasSubstr("\"format\":\"Radiance RGBE\""));
    EXPECT_THAT(run.out, HasSubstr("\"width\":64,\"height\":32,\"channels\":3"));
    EXPECT_THAT(run.out, HasSubstr("\"nan\":0"));
    const CliRun text = lumo(dir, "hdr info " + quoted(dir / "sky.hdr"));
    EXPECT_THAT(text.out, HasSubstr("size      64 x 32, 3 channels"));
}

TEST_F(Cli, ConvertAppliesExposureFlipsAndResize) {
    ASSERT_EQ(
        lumo(dir, "hdr convert " + quoted(dir / "sky.hdr") + " " + quoted(dir / "a.exr")).exitCode,
        0);
    ASSERT_EQ(lumo(dir, "hdr convert --exposure 1 --flip-x --flip-y --resize 32x16 " +
                            quoted(dir / "sky.hdr") + " " + quoted(dir / "b.exr"))
                  .exitCode,
              0);
    const image::Image a = image::readImage(dir / "a.exr");
    const image::Image b = image::readImage(dir / "b.exr");
    ASSERT_EQ(b.width(), 32);
    ASSERT_EQ(b.height(), 16);
    // A 2:1 reduction of the flipped image: b's top-left is a's bottom-right 2x2 block, doubled,
    // blurred by the tent filter over at most 4x4 pixels; compare against the block average.
    double blockMean = 0;
    for (int y = 30; y < 32; ++y)
        for (int x = 62; x < 64; ++x) blockMean += a.at(x, y, 1) / 4.0;
    EXPECT_NEAR(b.at(0, 0, 1), 2 * blockMean, 0.1 * 2 * blockMean);
}

TEST_F(Cli, ConvertToPngToneMaps) {
    const CliRun run = lumo(dir, "hdr convert --tonemap reinhard --exposure -2 " +
                                     quoted(dir / "sky.hdr") + " " + quoted(dir / "sky.png"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image png = image::readImage(dir / "sky.png");
    EXPECT_EQ(png.width(), 64);
    for (float v : png.values()) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

TEST_F(Cli, MalformedInputExitsOneNamingTheFileAndLeavesNoOutput) {
    std::string bad = "#?RADIANCE\n\n-Y 100000 +X 100000\n";
    bad.resize(1024, '\0');
    writeFileAtomically(dir / "bad.hdr", bad.data(), bad.size());
    const CliRun run =
        lumo(dir, "hdr convert " + quoted(dir / "bad.hdr") + " " + quoted(dir / "out.exr"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: " + (dir / "bad.hdr").string() +
                           ": image is 100000x100000, more than the limit of 268435456 pixels\n");
    EXPECT_THAT(dir.files(), testing::ElementsAre("bad.hdr", "sky.hdr"));
}

TEST_F(Cli, TruncatedInputExitsOneForEveryOutputFormat) {
    const auto bytes = readFile(dir / "sky.hdr");
    writeFileAtomically(dir / "cut.hdr", bytes.data(), bytes.size() / 2);
    for (const char* out : {"o.hdr", "o.exr", "o.png", "o.pfm", "o.tif"}) {
        const CliRun run =
            lumo(dir, "hdr convert " + quoted(dir / "cut.hdr") + " " + quoted(dir / out));
        EXPECT_EQ(run.exitCode, 1) << out;
        EXPECT_THAT(run.err, HasSubstr("file is truncated")) << out;
    }
    EXPECT_THAT(dir.files(), testing::ElementsAre("cut.hdr", "sky.hdr"));
}

TEST_F(Cli, UsageErrorsExitTwo) {
    EXPECT_EQ(lumo(dir, "hdr convert --no-such-flag a b").exitCode, 2);
    EXPECT_EQ(lumo(dir, "").exitCode, 2);
    EXPECT_EQ(lumo(dir, "hdr convert " + quoted(dir / "sky.hdr") + " " + quoted(dir / "o.png") +
                            " --tonemap sepia")
                  .exitCode,
              2);
    EXPECT_EQ(lumo(dir, "hdr info " + quoted(dir / "missing.hdr")).exitCode, 2);
    EXPECT_EQ(lumo(dir, "hdr convert --help").exitCode, 0);
}

TEST_F(Cli, UnknownOutputExtensionIsAnError) {
    const CliRun run =
        lumo(dir, "hdr convert " + quoted(dir / "sky.hdr") + " " + quoted(dir / "o.xyz"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_THAT(run.err, HasSubstr("cannot tell the output format from the extension"));
    EXPECT_THAT(dir.files(), testing::ElementsAre("sky.hdr"));
}

TEST_F(Cli, CompareReportsMetricsAndWritesAHeatmap) {
    ASSERT_EQ(lumo(dir, "hdr convert --exposure 1 " + quoted(dir / "sky.hdr") + " " +
                            quoted(dir / "bright.exr"))
                  .exitCode,
              0);
    const CliRun same =
        lumo(dir, "compare --json " + quoted(dir / "sky.hdr") + " " + quoted(dir / "sky.hdr"));
    ASSERT_EQ(same.exitCode, 0) << same.err;
    EXPECT_THAT(same.out, HasSubstr("\"rmse\": 0,"));
    const CliRun scaled = lumo(dir, "compare --json --heatmap " + quoted(dir / "heat.png") + " " +
                                        quoted(dir / "bright.exr") + " " + quoted(dir / "sky.hdr"));
    ASSERT_EQ(scaled.exitCode, 0) << scaled.err;
    EXPECT_THAT(scaled.out, HasSubstr("\"best_fit_scale\": 2"));
    EXPECT_EQ(image::readImage(dir / "heat.png").width(), 64);
}

TEST_F(Cli, CompareRejectsImagesOfDifferentSizes) {
    image::writeImage(dir / "small.hdr", image::makeSkyPanorama(32, 16));
    const CliRun run =
        lumo(dir, "compare " + quoted(dir / "small.hdr") + " " + quoted(dir / "sky.hdr"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: images differ in size: A is 32x16, B is 64x32\n");
}

}  // namespace
}  // namespace lumo
