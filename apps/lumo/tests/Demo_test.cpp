// `lumo demo` end to end and the showroom scene it renders (examples/showroom.wrl, embedded in
// the binary): the images it writes from any working directory, the same picture as `lumo render`
// of the file, and the scene's lights against the procedural sky they stand for.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "LumoProcess.h"
#include "TestSupport.h"
#include "lumo/envmap/PreethamSky.h"
#include "lumo/gl/Context.h"
#include "lumo/image/ImageIO.h"
#include "lumo/scene/SceneGraph.h"

namespace lumo {
namespace {

using test::CliRun;
using test::lumo;
using test::quoted;

// A small render keeps the test short: 160 x 90, one sample per pixel.
const std::string kSmall = " --samples 1";

// The demo draws with OpenGL: without headless GL here, say why and skip.
class Demo : public testing::Test {
protected:
    void SetUp() override {
        const std::string reason = gl::Context::headlessUnavailableReason();
        if (!reason.empty()) GTEST_SKIP() << "no headless OpenGL here: " << reason;
    }
    test::ScratchDir dir;
};

// Runs `lumo demo` with the scratch folder as the working directory, where no scene file is.
CliRun demoIn(const test::ScratchDir& dir, const std::string& args) {
    const std::filesystem::path previous = std::filesystem::current_path();
    std::filesystem::current_path(dir.path());
    const CliRun run = lumo(dir, "demo " + args);
    std::filesystem::current_path(previous);
    return run;
}

TEST_F(Demo, WritesLinearExrAndTonedPngFromAnyFolder) {
    const CliRun run = demoIn(dir, "-o out --width 160" + kSmall);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    // The embedded scene loads without one warning (its sky urls all resolve).
    EXPECT_EQ(run.err, "");
    const image::Image exr = image::readImage(dir / "out" / "demo.exr");
    ASSERT_EQ(exr.width(), 160);
    ASSERT_EQ(exr.height(), 90);
    double sum = 0;
    for (int y = 0; y < exr.height(); ++y)
        for (int x = 0; x < exr.width(); ++x) {
            const float l = image::luminance(exr.rgb(x, y));
            ASSERT_TRUE(std::isfinite(l)) << x << "," << y;
            ASSERT_GE(l, 0.0f) << x << "," << y;
            sum += l;
        }
    // Scene-referred kcd/m^2: sky and sunlit walls of a few to ~20, so the mean is well above 1
    // (a black or unlit render would be ~0).
    const double mean = sum / (exr.width() * exr.height());
    EXPECT_GT(mean, 2.0);
    const image::Image png = image::readImage(dir / "out" / "demo.png");
    ASSERT_EQ(png.width(), 160);
    double pngSum = 0;
    for (int y = 0; y < png.height(); ++y)
        for (int x = 0; x < png.width(); ++x) pngSum += image::luminance(png.rgb(x, y));
    // Tone mapped, decoded back to linear: neither black nor blown out.
    const double pngMean = pngSum / (png.width() * png.height());
    EXPECT_GT(pngMean, 0.05);
    EXPECT_LT(pngMean, 0.8);
    EXPECT_EQ(image::readImage(dir / "out" / "sky.hdr").width(), 1024);
}

// The embedded copy is the file: `lumo render` of examples/showroom.wrl at the demo's size
// gives the demo's linear image (the demo reads back RGBA32F, render RGBA16F: half-float
// rounding, 2^-11 relative, is the only difference allowed).
TEST_F(Demo, EqualsTheRenderOfTheSceneFile) {
    CliRun run = lumo(dir, "demo -o " + quoted(dir / "demo") + " --width 160" + kSmall);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    run = lumo(dir, "render " + quoted(LUMO_SHOWROOM_WRL) + " -o " + quoted(dir / "render.exr") +
                        " --size 160x90");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image demo = image::readImage(dir / "demo" / "demo.exr");
    const image::Image rendered = image::readImage(dir / "render.exr");
    ASSERT_EQ(demo.width(), rendered.width());
    ASSERT_EQ(demo.height(), rendered.height());
    int differing = 0;
    for (int y = 0; y < demo.height(); ++y)
        for (int x = 0; x < demo.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                const float a = demo.rgb(x, y)[c], b = rendered.rgb(x, y)[c];
                differing += std::abs(a - b) > 1e-3f * std::max(1.0f, std::abs(a));
            }
    EXPECT_EQ(differing, 0);
}

// The showroom's DirectionalLights stand for the default sky (PreethamSky.h SkyParameters{}):
// SUN points along the sky's sun direction (0.1 deg) with the disc's irradiance, SKY carries
// half the sky dome's horizontal irradiance from the zenith (showroom.wrl's comments).
TEST(DemoScene, SunAndSkyLightsAgreeWithTheDefaultSky) {
    const scene::LoadedSceneGraph loaded = scene::loadSceneGraph(LUMO_SHOWROOM_WRL);
    ASSERT_TRUE(loaded.parse.ok());
    const envmap::PreethamSky sky{envmap::SkyParameters{}};
    const auto light = [&](const char* name, glm::dvec3& direction, glm::dvec3& irradiance) {
        const scene::NodeHandle handle = loaded.graph.findDef(name);
        ASSERT_FALSE(handle.isNull()) << name;
        const scene::Node& node = loaded.graph.node(handle);
        ASSERT_EQ(node.type->name, "DirectionalLight");
        direction = glm::normalize(glm::dvec3(node.field("direction")->as<glm::vec3>()));
        // VRML's diffuse term has no 1/pi: a white surface facing the light has radiance
        // color x intensity, a Lambertian one under irradiance E has E / pi.
        irradiance = std::numbers::pi * glm::dvec3(node.field("color")->as<glm::vec3>()) *
                     static_cast<double>(node.field("intensity")->as<float>());
    };
    glm::dvec3 sunDirection, sunIrradiance, skyDirection, skyIrradiance;
    light("SUN", sunDirection, sunIrradiance);
    const double angle =
        std::acos(std::clamp(glm::dot(-sunDirection, sky.sunDirection()), -1.0, 1.0));
    EXPECT_LT(angle * 180 / std::numbers::pi, 0.1);
    const glm::dvec3 disc = glm::dvec3(sky.sunRadiance()) * sky.sunSolidAngle();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sunIrradiance[c] / disc[c], 1.0, 0.01) << c;
    light("SKY", skyDirection, skyIrradiance);
    EXPECT_EQ(skyDirection, glm::dvec3(0, -1, 0));
    const glm::dvec3 dome = sky.skyHorizontalIrradiance();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(2 * skyIrradiance[c] / dome[c], 1.0, 0.01) << c;
}

}  // namespace
}  // namespace lumo
