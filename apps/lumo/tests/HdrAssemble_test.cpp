// lumo hdr assemble end to end: a synthetic bracketed stack (PPM files holding exact codes),
// exposure sources, response reuse, and the exact error texts for bad input.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "LumoProcess.h"
#include "TestSupport.h"
#include "lumo/core/FileIO.h"
#include "lumo/image/ImageCompare.h"
#include "lumo/image/ImageIO.h"

namespace lumo {
namespace {

using test::CliRun;
using test::lumo;
using test::quoted;

// Radiance 0.02..2 across a 32x16 image (brighter to the right, redder at the top), seen at
// `time` through code = 255 (E t)^(1/2.2), written as a binary PPM.
void writeFrame(const std::filesystem::path& path, double time, int width = 32, int height = 16) {
    std::string bytes = "P6\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double e = 0.02 * std::pow(100.0, (x + 0.5) / width) *
                                 (1.0 - 0.3 * c * (y + 0.5) / height);
                const double code = 255.0 * std::pow(e * time, 1.0 / 2.2);
                bytes.push_back(static_cast<char>(std::lround(std::min(255.0, code))));
            }
    writeFileAtomically(path, bytes.data(), bytes.size());
}

class HdrAssemble : public testing::Test {
protected:
    void SetUp() override {
        for (int j = 0; j < 5; ++j) writeFrame(dir / ("f" + std::to_string(j) + ".ppm"), times[j]);
    }
    std::string frames() const {
        std::string s;
        for (int j = 0; j < 5; ++j) s += quoted(dir / ("f" + std::to_string(j) + ".ppm")) + " ";
        return s;
    }
    test::ScratchDir dir;
    const double times[5] = {0.25, 0.5, 1, 2, 4};
};

TEST_F(HdrAssemble, MergesWithTimesSavesAndReusesTheResponse) {
    const CliRun run =
        lumo(dir, "hdr assemble " + frames() + "--times 0.25,0.5,1,2,4 -o " +
                      quoted(dir / "out.exr") + " --save-response " + quoted(dir / "curve.txt"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image out = image::readImage(dir / "out.exr");
    ASSERT_EQ(out.width(), 32);
    for (float v : out.values()) ASSERT_TRUE(std::isfinite(v) && v > 0);
    // Brighter to the right: radiance grows 100x across the image.
    EXPECT_GT(out.at(31, 8, 1), 30 * out.at(0, 8, 1));
    const CliRun reuse =
        lumo(dir, "hdr assemble " + frames() + "--times 0.25,0.5,1,2,4 -o " +
                      quoted(dir / "again.exr") + " --response " + quoted(dir / "curve.txt"));
    ASSERT_EQ(reuse.exitCode, 0) << reuse.err;
    EXPECT_EQ(image::compareImages(image::readImage(dir / "again.exr"), out).maxAbsError, 0.0);
}

TEST_F(HdrAssemble, AlignLeavesAnAlignedStackAsItIs) {
    const std::string args = "hdr assemble " + frames() + "--times 0.25,0.5,1,2,4 -o ";
    ASSERT_EQ(lumo(dir, args + quoted(dir / "a.exr")).exitCode, 0);
    const CliRun run = lumo(dir, args + quoted(dir / "b.exr") + " --align");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(image::compareImages(image::readImage(dir / "a.exr"), image::readImage(dir / "b.exr"))
                  .maxAbsError,
              0.0);
}

TEST_F(HdrAssemble, ReadsAListAndMergesWithRobertson) {
    std::string list;
    for (int j = 0; j < 5; ++j)
        list += "f" + std::to_string(j) + ".ppm " + std::to_string(times[j]) + "\n";
    writeFileAtomically(dir / "list.txt", list.data(), list.size());
    const CliRun run = lumo(dir, "hdr assemble --list " + quoted(dir / "list.txt") +
                                     " --method robertson -o " + quoted(dir / "out.hdr"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(image::readImage(dir / "out.hdr").height(), 16);
}

TEST_F(HdrAssemble, BadInputExitsOneWithExactMessagesAndNoOutput) {
    const std::string out = " -o " + quoted(dir / "out.hdr");
    CliRun run = lumo(dir, "hdr assemble " + frames() + "--times 1,2,4" + out);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: --times: got 3 exposure times for 5 images\n");

    run = lumo(dir, "hdr assemble " + frames() + "--times 0.25,0.5,0,2,4" + out);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err,
              "lumo: --times: value 3 is \"0\", expected an exposure time in seconds > 0\n");

    writeFrame(dir / "small.ppm", 1, 16, 16);
    run = lumo(dir, "hdr assemble " + quoted(dir / "f0.ppm") + " " + quoted(dir / "small.ppm") +
                        " --times 1,2" + out);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: " + (dir / "small.ppm").string() +
                           ": image is 16x16 with 3 channels, expected 32x16 with 3 channels "
                           "like " +
                           (dir / "f0.ppm").string() + "\n");

    // Without --times the exposure comes from EXIF, which lumo's own JPEGs do not carry.
    image::writeImage(dir / "plain.jpg", image::Image(8, 8, 3));
    run = lumo(dir, "hdr assemble " + quoted(dir / "plain.jpg") + out);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: " + (dir / "plain.jpg").string() +
                           ": no EXIF data to take the exposure time from; give --times or "
                           "--list\n");

    const std::string list = "f0.ppm 1\nf1.ppm -2\n";
    writeFileAtomically(dir / "list.txt", list.data(), list.size());
    run = lumo(dir, "hdr assemble --list " + quoted(dir / "list.txt") + out);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: " + (dir / "list.txt").string() +
                           ":2:8: exposure time in seconds must be > 0, got -2\n");

    run = lumo(dir, "hdr assemble" + out);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: no images: give --list FILE or IMAGES... with --times\n");

    run = lumo(dir,
               "hdr assemble " + frames() + "--times 0.25,0.5,1,2,4 -o " + quoted(dir / "out.png"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: " + (dir / "out.png").string() +
                           ": an assembled HDR image needs an HDR output: expected .hdr, .exr or "
                           ".pfm\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "out.hdr"));
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

TEST_F(HdrAssemble, UsageErrorsExitTwo) {
    EXPECT_EQ(lumo(dir, "hdr assemble " + frames() + "--method magic -o x.hdr").exitCode, 2);
    EXPECT_EQ(lumo(dir, "hdr assemble " + frames() + "--lambda -1 -o x.hdr").exitCode, 2);
    EXPECT_EQ(lumo(dir, "hdr assemble " + frames()).exitCode, 2);
}

}  // namespace
}  // namespace lumo
