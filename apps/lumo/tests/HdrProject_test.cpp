// `lumo hdr project` end to end: layouts and sizes of the files written, the OpenEXR envmap
// attribute, round trips, and errors (exit codes, messages, no output left behind).
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "LumoProcess.h"
#include "TestSupport.h"
#include "lumo/image/ImageCompare.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/TestPatterns.h"

namespace lumo {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;

using test::CliRun;
using test::lumo;
using test::quoted;

class HdrProject : public testing::Test {
protected:
    void SetUp() override { image::writeImage(dir / "sky.hdr", image::makeSkyPanorama(128, 64)); }
    std::string sky() const { return quoted(dir / "sky.hdr"); }
    test::ScratchDir dir;
};

TEST_F(HdrProject, LatLongToCrossAndBackKeepsTheImage) {
    CliRun run =
        lumo(dir, "hdr project --to cross --size 64 " + sky() + " " + quoted(dir / "c.hdr"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image cross = image::readImage(dir / "c.hdr");
    EXPECT_EQ(cross.width(), 192);
    EXPECT_EQ(cross.height(), 256);
    run = lumo(dir, "hdr project --to latlong --size 128 " + quoted(dir / "c.hdr") + " " +
                        quoted(dir / "back.hdr"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    // Two resamplings blur the sharp sky/ground step (ratio ~100) and the sun disc by about a
    // pixel, which costs log-luminance correlation (measured 0.976 on this 128x64 panorama); a
    // turned or mirrored face would give far less. The smooth-map round trips of
    // Resample_test.cpp measure the accuracy itself.
    const auto diff =
        image::compareImages(image::readImage(dir / "back.hdr"), image::readImage(dir / "sky.hdr"));
    EXPECT_GE(diff.logLuminanceCorrelation, 0.95);
}

TEST_F(HdrProject, FacesWritesSixSuffixedFiles) {
    const CliRun run =
        lumo(dir, "hdr project --to faces --size 8 " + sky() + " " + quoted(dir / "cube.exr"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_THAT(dir.files(), ElementsAre("cube_nx.exr", "cube_ny.exr", "cube_nz.exr", "cube_px.exr",
                                         "cube_py.exr", "cube_pz.exr", "sky.hdr"));
    EXPECT_EQ(image::readImage(dir / "cube_py.exr").width(), 8);
    // Read back as faces: the same environment.
    const CliRun back = lumo(dir, "hdr project --from faces --to latlong --size 32 " +
                                      quoted(dir / "cube.exr") + " " + quoted(dir / "ll.hdr"));
    EXPECT_EQ(back.exitCode, 0) << back.err;
}

TEST_F(HdrProject, ExrOutputsCarryTheEnvmapAttribute) {
    ASSERT_EQ(
        lumo(dir, "hdr project --to exrcube --size 8 " + sky() + " " + quoted(dir / "stack.exr"))
            .exitCode,
        0);
    const image::Image stack = image::readImage(dir / "stack.exr");
    EXPECT_EQ(stack.metadata().envmap, image::EnvmapKind::Cube);
    EXPECT_EQ(stack.height(), 48);
    ASSERT_EQ(lumo(dir, "hdr project --to latlong " + quoted(dir / "stack.exr") + " " +
                            quoted(dir / "ll.exr"))
                  .exitCode,
              0);
    EXPECT_EQ(image::readImage(dir / "ll.exr").metadata().envmap, image::EnvmapKind::LatLong);
}

TEST_F(HdrProject, RotateAndSamplesAreApplied) {
    const CliRun run =
        lumo(dir, "hdr project --to latlong --size 128 --rotate 180,0,0 --samples 2 " + sky() +
                      " " + quoted(dir / "turned.hdr"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image a = image::readImage(dir / "sky.hdr");
    const image::Image b = image::readImage(dir / "turned.hdr");
    // Half a turn about Y shifts a lat-long map by half its width.
    EXPECT_NEAR(b.at(10, 20, 1), a.at(74, 20, 1), 0.05f * a.at(74, 20, 1));
}

TEST_F(HdrProject, SizeThatFitsNoProjectionExitsOneAndWritesNothing) {
    image::writeImage(dir / "odd.hdr", image::Image(30, 20, 3));
    const CliRun run = lumo(
        dir, "hdr project --to cross " + quoted(dir / "odd.hdr") + " " + quoted(dir / "o.hdr"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_THAT(run.err, HasSubstr("cannot tell the projection of a 30x20 image"));
    const CliRun forced = lumo(dir, "hdr project --from latlong --to cross " +
                                        quoted(dir / "odd.hdr") + " " + quoted(dir / "o.hdr"));
    EXPECT_EQ(forced.exitCode, 1);
    EXPECT_EQ(forced.err, "lumo: " + (dir / "odd.hdr").string() +
                              ": a lat-long map must be twice as wide as high, got 30x20\n");
    EXPECT_THAT(dir.files(), ElementsAre("odd.hdr", "sky.hdr"));
}

TEST_F(HdrProject, BadOptionsAreErrors) {
    const CliRun rotate =
        lumo(dir, "hdr project --to cross --rotate 1,2 " + sky() + " " + quoted(dir / "o.hdr"));
    EXPECT_EQ(rotate.exitCode, 1);
    EXPECT_THAT(rotate.err, HasSubstr("--rotate: expected YAW,PITCH,ROLL"));
    EXPECT_EQ(lumo(dir, "hdr project --to sphere " + sky() + " " + quoted(dir / "o.hdr")).exitCode,
              2);
    EXPECT_EQ(lumo(dir, "hdr project " + sky() + " " + quoted(dir / "o.hdr")).exitCode, 2);
    EXPECT_THAT(dir.files(), ElementsAre("sky.hdr"));
}

}  // namespace
}  // namespace lumo
