// `lumo render` end to end on headless OpenGL: a VRML scene to a linear EXR (the sphere lit
// head-on, the sky where nothing is drawn), exposure scaling of HDR output, tone-mapped PNG,
// numbered animation frames, image-based lighting; errors exit 1 with exact messages and no
// output. Skips, saying why, where EGL's surfaceless platform is absent.
#include <cmath>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "CliScenes.h"
#include "LumoProcess.h"
#include "TestSupport.h"
#include "lumo/gl/Context.h"
#include "lumo/image/ImageIO.h"

namespace lumo {
namespace {

using test::CliRun;
using test::lumo;
using test::quoted;

class RenderCli : public testing::Test {
protected:
    void SetUp() override {
        const std::string reason = gl::Context::headlessUnavailableReason();
        if (!reason.empty()) GTEST_SKIP() << "no headless OpenGL here: " << reason;
        std::ofstream(dir / "sphere.wrl") << test::kLitSphereScene;
    }
    CliRun render(const std::string& output, const std::string& extra = "") {
        return lumo(dir, "render " + quoted(dir / "sphere.wrl") + " -o " + quoted(dir / output) +
                             " --size 33x25 " + extra);
    }
    // Exit 1 with exactly `message` on stderr, and no output file.
    void expectErrorWithNoOutput(const std::string& extra, const std::string& message) {
        const CliRun run = render("out.exr", extra);
        EXPECT_EQ(run.exitCode, 1);
        EXPECT_EQ(run.err, message);
        EXPECT_THAT(dir.files(), testing::ElementsAre("sphere.wrl"));
    }
    test::ScratchDir dir;
};

TEST_F(RenderCli, RendersTheSphereLitHeadOnOverTheBackground) {
    const CliRun run = render("out.exr");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image img = image::readImage(dir / "out.exr");
    ASSERT_EQ(img.width(), 33);
    ASSERT_EQ(img.height(), 25);
    // The sky colour exactly (representable in the RGBA16F target).
    EXPECT_EQ(img.rgb(0, 0), glm::vec3(0.25f, 0.5f, 1.0f));
    // The centre pixel's centre lies on the axis: N . L = 1 within the tessellation's normals.
    const glm::vec3 centre = img.rgb(16, 12);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 1.0f, 2e-3f);
}

// The rasteriser has no CSG yet: it says so rather than dropping the shape silently.
TEST_F(RenderCli, CsgShapesAreAWarning) {
    std::ofstream(dir / "csg.wrl") << test::kCsgSphereScene;
    const CliRun run = lumo(dir, "render " + quoted(dir / "csg.wrl") + " -o " +
                                     quoted(dir / "csg.exr") + " --size 9x7");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, (dir / "csg.wrl").string() +
                           ": warning: 1 CSG shape(s) not drawn: the real-time renderer has no CSG "
                           "yet (lumo trace draws them)\n");
}

TEST_F(RenderCli, ExposureScalesHdrOutputByTwoToTheEv) {
    ASSERT_EQ(render("base.exr").exitCode, 0);
    const CliRun run = render("bright.exr", "--exposure 2");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image base = image::readImage(dir / "base.exr");
    const image::Image bright = image::readImage(dir / "bright.exr");
    ASSERT_EQ(base.valueCount(), bright.valueCount());
    for (std::size_t i = 0; i < base.valueCount(); ++i)
        ASSERT_EQ(bright.values()[i], 4.0f * base.values()[i]) << "value " << i;
}

TEST_F(RenderCli, PngIsToneMapped) {
    const CliRun run = render("out.png", "--tonemap clamp");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image img = image::readImage(dir / "out.png");
    // Clamp then sRGB, read back through the sRGB decoder: the sky within 8-bit quantisation.
    const glm::vec3 sky = img.rgb(0, 0);
    EXPECT_NEAR(sky.r, 0.25f, 0.005f);
    EXPECT_NEAR(sky.g, 0.5f, 0.005f);
    EXPECT_NEAR(sky.b, 1.0f, 0.005f);
}

TEST_F(RenderCli, FramesWriteNumberedFilesAtEachTime) {
    std::ofstream(dir / "moving.wrl") << test::kMovingSphereScene;
    const CliRun run = lumo(dir, "render " + quoted(dir / "moving.wrl") + " -o " +
                                     quoted(dir / "frame.exr") + " --size 33x25 --frames 0:5:5");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_THAT(dir.files(), testing::ElementsAre("frame.0000.exr", "frame.0001.exr", "moving.wrl",
                                                  "sphere.wrl"));
    // t = 0: the sphere is far to the left, the centre shows the sky; t = 5: the sphere.
    EXPECT_EQ(image::readImage(dir / "frame.0000.exr").rgb(16, 12), glm::vec3(0.25f, 0.5f, 1.0f));
    EXPECT_NEAR(image::readImage(dir / "frame.0001.exr").rgb(16, 12).g, 1.0f, 2e-3f);
}

// --ibl sh adds the sky's irradiance to the lit sphere: its centre, 1 from the head-on light
// alone (RendersTheSphereLitHeadOnOverTheBackground), gets brighter in every channel.
TEST_F(RenderCli, IblAddsTheEnvironmentsIrradianceToLitSurfaces) {
    const CliRun run = render("sh.exr", "--sky --ibl sh");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const glm::vec3 centre = image::readImage(dir / "sh.exr").rgb(16, 12);
    for (int c = 0; c < 3; ++c) EXPECT_GT(centre[c], 1.01f) << "channel " << c;
}

// --sh-order 6 sums bands l <= 6 instead of the 9-coefficient matrices: the sphere's centre
// keeps the sky's irradiance (brighter than the light alone) and moves by the truncation of
// bands 3..6, a few percent (the sky's 9-coefficient error is 4.8% mean, docs/RASTER.md).
TEST_F(RenderCli, ShOrderChangesTheIblIrradianceByTheTruncation) {
    const CliRun nine = render("sh2.exr", "--sky --ibl sh");
    const CliRun higher = render("sh6.exr", "--sky --ibl sh --sh-order 6");
    ASSERT_EQ(nine.exitCode, 0) << nine.err;
    ASSERT_EQ(higher.exitCode, 0) << higher.err;
    const glm::vec3 sky2 = image::readImage(dir / "sh2.exr").rgb(16, 12) - 1.0f;
    const glm::vec3 sky6 = image::readImage(dir / "sh6.exr").rgb(16, 12) - 1.0f;
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(sky6[c], 0.01f) << "channel " << c;
        const float change = std::abs(sky6[c] - sky2[c]) / sky2[c];
        EXPECT_GT(change, 1e-3f) << "channel " << c;
        EXPECT_LT(change, 0.1f) << "channel " << c;
    }
}

TEST_F(RenderCli, ShOrderOutsideTheBandsIsAUsageErrorWithNoOutput) {
    const CliRun run = render("out.exr", "--sky --ibl sh --sh-order 9");
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_THAT(run.err, testing::HasSubstr("--sh-order: Value 9 not in range 0 to 8"));
    EXPECT_THAT(dir.files(), testing::ElementsAre("sphere.wrl"));
}

TEST_F(RenderCli, IblWithoutAnEnvironmentIsAnErrorWithNoOutput) {
    expectErrorWithNoOutput("--ibl sh+ggx",
                            "lumo: --ibl sh+ggx lights the scene from its environment: give "
                            "--env FILE or --sky\n");
}

TEST_F(RenderCli, BadFramesIsAnErrorWithNoOutput) {
    expectErrorWithNoOutput("--frames 2:1:0.5",
                            "lumo: --frames: expected START:END:STEP in seconds with END >= "
                            "START and STEP > 0, such as 0:2:0.5, got \"2:1:0.5\"\n");
}

}  // namespace
}  // namespace lumo
