// The procedural sky in scenes (SkyInput.h) end to end through `lumo trace`: the urn:lumo:sky:
// images (a sphere map and a cube map of one sky reflect the same sky), unknown names, --sky as
// the environment, and the --sky-* options' usage errors.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "LumoProcess.h"
#include "TestSupport.h"
#include "lumo/image/ImageIO.h"

namespace lumo {
namespace {

using testing::HasSubstr;

using test::CliRun;
using test::lumo;
using test::quoted;

class SkyUrls : public testing::Test {
protected:
    // A mirror sphere of radius 3 in front of the default Viewpoint (at +Z, looking north, -Z:
    // the view the sphere map is made for), unlit (no Material) with `texture` and `mode`.
    void writeMirror(const std::string& name, const std::string& texture, const char* mode) {
        std::ofstream(dir / name) << "#VRML V2.0 utf8\n"
                                     "NavigationInfo { headlight FALSE }\n"
                                     "Shape {\n"
                                     "  appearance Appearance {\n"
                                     "    texture "
                                  << texture
                                  << "\n"
                                     "    texgen TexGen { mode \""
                                  << mode
                                  << "\" }\n"
                                     "  }\n"
                                     "  geometry Sphere { radius 3 }\n"
                                     "}\n";
    }
    CliRun trace(const std::string& scene, const std::string& out, const std::string& args = "") {
        return lumo(dir, "trace " + quoted(dir / scene) + " -o " + quoted(dir / out) +
                             " --size 64x64 --samples 1 " + args);
    }
    test::ScratchDir dir;
};

// Two independent lookups of one sky: TexGen SPHERE_MAP into urn:lumo:sky:spheremap (eye-space
// reflection, Blinn-Newell coordinates) and CUBE_MAP into the six faces (world-space reflection).
// The camera looks north unrotated, so eye and world space agree and so must the pictures, up
// to the maps' different texel sizes. Compared: the upper half of the sphere, which reflects the
// sky (the lower half sees the uniform ground, equal under any mistake of orientation), without
// the sun's glint (above 1000 kcd/m^2) and the rim (beyond 85% of the sphere's image radius),
// where the sphere map squeezes a hemisphere into a thin ring. A map turned or mirrored the wrong
// way moves the glow around the sun, which differs by tens of per cent.
TEST_F(SkyUrls, SphereMapAndCubeMapReflectTheSameSky) {
    writeMirror("sphere.wrl",
                "HDRImageTexture { url \"urn:lumo:sky:spheremap\" repeatS FALSE repeatT FALSE }",
                "SPHERE_MAP");
    writeMirror("cube.wrl",
                "HDRICubeMapTexture { urlright \"urn:lumo:sky:right\" urlleft \"urn:lumo:sky:left\""
                " urltop \"urn:lumo:sky:top\" urlbottom \"urn:lumo:sky:bottom\""
                " urlfront \"urn:lumo:sky:front\" urlback \"urn:lumo:sky:back\" }",
                "CUBE_MAP");
    CliRun run = trace("sphere.wrl", "sphere.exr");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    run = trace("cube.wrl", "cube.exr");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image a = image::readImage(dir / "sphere.exr");
    const image::Image b = image::readImage(dir / "cube.exr");
    // The sphere's image radius: tan(half the default 0.785 rad field of view) spans 32 pixels at
    // distance 10; the sphere's silhouette is at 3 / sqrt(10^2 - 3^2) of that.
    const double radius = 32 * (3 / std::sqrt(91.0)) / std::tan(0.785398 / 2);
    std::vector<double> errors;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            if (std::hypot(x + 0.5 - 32, y + 0.5 - 32) > 0.85 * radius) continue;
            if (y >= 32) continue;  // the lower half reflects the uniform ground
            const float la = image::luminance(a.rgb(x, y)), lb = image::luminance(b.rgb(x, y));
            ASSERT_GT(lb, 0.1f) << x << "," << y;  // every reflection sees sky or ground
            if (la > 1000 || lb > 1000) continue;
            errors.push_back(std::abs(la - lb) / lb);
        }
    ASSERT_GT(errors.size(), 600u);  // of pi (0.85 x 24.3)^2 / 2 = 670
    std::sort(errors.begin(), errors.end());
    const double median = errors[errors.size() / 2];
    const double p95 = errors[errors.size() * 95 / 100];
    EXPECT_LT(median, 1e-3) << "95th percentile " << p95;
    EXPECT_LT(p95, 1e-2) << "median " << median;
}

TEST_F(SkyUrls, UnknownSkyImageIsAWarningNamingTheUrl) {
    writeMirror("bad.wrl", "HDRImageTexture { url \"urn:lumo:sky:nope\" }", "SPHERE_MAP");
    const CliRun run = trace("bad.wrl", "bad.exr");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_THAT(run.err,
                HasSubstr((dir / "bad.wrl").string() +
                          ":5:13: warning: HDRImageTexture: no url could be loaded "
                          "(\"urn:lumo:sky:nope\": lumo's sky has no image \"nope\" (expected "
                          "latlong, spheremap, right, left, top, bottom, front or back))\n"));
}

// --sky puts the sky behind the scene instead of its Background (black here); the --sky-*
// options move the sun.
TEST_F(SkyUrls, SkyFlagIsTheEnvironmentEscapingRaysSee) {
    std::ofstream(dir / "empty.wrl") << "#VRML V2.0 utf8\nBackground { skyColor 0 0 0 }\n";
    CliRun run = trace("empty.wrl", "black.exr");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(image::luminance(image::readImage(dir / "black.exr").rgb(32, 10)), 0.0f);
    run = trace("empty.wrl", "sky.exr", "--sky");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    // Looking north, 10 deg up: a clear sky of a few kcd/m^2 away from the sun.
    const image::Image sky = image::readImage(dir / "sky.exr");
    const glm::vec3 north = sky.rgb(32, 10);
    EXPECT_GT(image::luminance(north), 0.5f);
    EXPECT_LT(image::luminance(north), 50.0f);
    EXPECT_GT(north.b, north.r);  // blue
    // The sun moved into the view (north, 5 deg up): the brightest pixel is the sun's.
    run = trace("empty.wrl", "sun.exr", "--sky --sky-elevation 5 --sky-azimuth 0");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::Image sun = image::readImage(dir / "sun.exr");
    float brightest = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            brightest = std::max(brightest, image::luminance(sun.rgb(x, y)));
    EXPECT_GT(brightest, 100 * image::luminance(north));
}

TEST_F(SkyUrls, SkyOptionsReportUsageErrorsWithTheirNames) {
    std::ofstream(dir / "empty.wrl") << "#VRML V2.0 utf8\n";
    const std::string help = "Run with --help for more information.\n";
    CliRun run = trace("empty.wrl", "x.exr", "--sky-elevation 30");
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.err, "--sky-elevation needs --sky-azimuth\n" + help);
    run = trace("empty.wrl", "x.exr", "--sky-elevation 30 --sky-azimuth 10 --sky-turbidity 12");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: --sky-turbidity must be in [1.7, 10], got 12\n");
    run = trace("empty.wrl", "x.exr", "--sky --env " + quoted(dir / "empty.wrl"));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_THAT(run.err, HasSubstr("--env excludes --sky"));
    EXPECT_THAT(dir.files(), testing::Not(testing::Contains("x.exr")));
}

}  // namespace
}  // namespace lumo
