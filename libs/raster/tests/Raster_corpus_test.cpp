// The rasteriser on the shared corpus: every classic-encoding scene that parses renders
// headless with no GL error (the debug log records every error; one fails the test), and corpus
// scenes match the ray tracer in Phong mode (relative MSE <= 1% outside the silhouette band).
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../../scene/tests/CorpusScenes.h"
#include "ImageLightingMeasure.h"
#include "RasterTestSupport.h"
#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/image/ImageIO.h"
#include "lumo/scene/SceneBuilder.h"
#include "lumo/scene/SceneGraph.h"

namespace lumo::raster {
namespace {

namespace fs = std::filesystem;

using RasterCorpus = test::RasterTest;

TEST_F(RasterCorpus, EverySceneRendersWithoutAGlError) {
    LUMO_REQUIRE_CORPUS();
    int rendered = 0, unparsed = 0;
    for (const fs::path& file : lumo::test::classicCorpusScenes(lumo::test::corpusDir() / "vrml")) {
        SCOPED_TRACE(file.string());
        scene::RenderScene scene;
        try {
            const scene::LoadedSceneGraph loaded = scene::loadSceneGraph(file);
            // Files whose parse fails on purpose (the corpus's invalid cases) have no scene.
            if (!loaded.parse.ok()) {
                ++unparsed;
                continue;
            }
            std::vector<scene::Diagnostic> diagnostics;
            scene = scene::buildRenderScene(loaded.graph, {}, diagnostics);
        } catch (const Error&) {
            ++unparsed;  // a budget or unreadable file: the scene library's business
            continue;
        }
        renderRaster(scene, 48, 36);
        EXPECT_TRUE(log().errors().empty()) << log().errorReport();
        log().clear();
        ++rendered;
    }
    std::printf("rendered %d corpus scenes, %d did not parse or build\n", rendered, unparsed);
    EXPECT_GT(rendered, 40);
}

// Corpus scenes without what the rasteriser leaves out (mirror reflection; shadows are off in
// both): their Phong images against the ray tracer's. Left out: primitives.x3dv (a dot at this
// size) and castle_with_lights.wrl (a minified high-frequency texture: the two renderers'
// texture coordinates differ in the last float bits, which aliasing turns into 3% rel. MSE).
const char* const kComparedScenes[] = {
    "castle-engine-demo-models/vrml_2/cones.wrl",
    "castle-engine-demo-models/vrml_2/teapot.wrl",
    "castle-engine-demo-models/vrml_2/normals.wrl",
    "castle-engine-demo-models/vrml_2/kings_head.wrl",
    "castle-engine-demo-models/lights_materials/lights.x3dv",
    "castle-engine-demo-models/lights_materials/specular_demo.wrl",
    "castle-engine-demo-models/lights_materials/directional_light_scope.wrl",
    "castle-engine-demo-models/shadow_maps/shadow_spot_simple.wrl",
    "castle-engine-demo-models/background/background_colors.wrl",
    "castle-engine-demo-models/background/background_texture1.wrl",
    "castle-engine-demo-models/x3d/indexed_face_set_colors.x3dv",
    "xj3d/parsetest/Appearance/app-04-TextureTransform.wrl",
    "xj3d/parsetest/Appearance/linear_fog.wrl",
    "xj3d/parsetest/background/combined.wrl",
    "xj3d/parsetest/geometry/ifs-concave.wrl",
    "openvrml/models/snoman.wrl",
    "openvrml/models/pixtex1.wrl",
};

TEST_F(RasterCorpus, PhongMatchesTheRayTracer) {
    LUMO_REQUIRE_CORPUS();
    for (const char* relative : kComparedScenes) {
        SCOPED_TRACE(relative);
        const scene::RenderScene scene =
            test::sceneFromFile((lumo::test::corpusDir() / "vrml" / relative).string());
        EXPECT_LE(traceRelativeMse(scene, fs::path(relative).stem().string(), 96, 72), 0.01);
    }
}

// The same comparison with the curved primitives drawn by their screen-adaptive cuts
// (FrameSettings::detailTolerancePixels at its default, as `lumo render` and the window draw):
// against the ray tracer's builder meshes, still within the 1%.
TEST_F(RasterCorpus, PhongWithScreenAdaptiveDetailMatchesTheRayTracer) {
    LUMO_REQUIRE_CORPUS();
    const float tolerance = FrameSettings{}.detailTolerancePixels;
    ASSERT_GT(tolerance, 0.0f);
    for (const char* relative : kComparedScenes) {
        SCOPED_TRACE(relative);
        const scene::RenderScene scene =
            test::sceneFromFile((lumo::test::corpusDir() / "vrml" / relative).string());
        EXPECT_LE(traceRelativeMse(scene, fs::path(relative).stem().string() + "-detail", 96, 72,
                                   tolerance),
                  0.01);
    }
}

// The SH irradiance of a white sphere under three corpus probes, measured three ways
// (ImageLightingMeasure.h; the table of docs/RASTER.md). GL equals the CPU evaluation of its 9
// coefficients; the path tracer equals the brute-force cosine integral to its noise; and GL is
// as far from the path tracer as the 9-coefficient truncation (CPU SH against brute force at
// the same normals) puts it, plus the reference's noise. Where the truncation allows it
// (uffizi: 1.8% at these normals) the 3% is asserted; on Grace and the ILM stage it is
// out of reach of any 9-coefficient irradiance, so the bound is the measured value with a margin.
class ImageLightingCorpus : public test::ImageLightingTest {
protected:
    void checkProbe(const char* file, double glVsPathBound) {
        const auto environment = std::make_shared<const envmap::Environment>(
            image::readImage(lumo::test::corpusDir() / "hdr" / file));
        const test::SphereIrradianceErrors e = measureSphereIrradiance(file, environment, 256);
        EXPECT_LE(e.glVsCpuShMax, 1e-3);
        EXPECT_LE(e.pathVsBruteForce, e.pathVsPath);
        EXPECT_NEAR(e.glVsPath, e.shVsBruteForce, e.pathVsPath);
        EXPECT_LE(e.glVsPath, glVsPathBound);
    }

    // Bands l <= 4 and l <= 6 (ImageLightingOptions::shOrder, the series of shBasis.glsl)
    // against one path reference: GL equals the CPU evaluation of its coefficients, GL is off
    // the path tracer by the truncation at that order plus the reference's noise, and at l <= 6
    // within the 3%.
    void checkProbeHigherOrders(const char* file) {
        const auto environment = std::make_shared<const envmap::Environment>(
            image::readImage(lumo::test::corpusDir() / "hdr" / file));
        for (const test::SphereIrradianceErrors& e :
             measureSphereIrradianceOrders(file, environment, 256, {4, 6})) {
            SCOPED_TRACE("order " + std::to_string(e.shOrder));
            EXPECT_LE(e.glVsCpuShMax, 1e-3);
            EXPECT_NEAR(e.glVsPath, e.shVsBruteForce, e.pathVsPath);
            if (e.shOrder == 6) {
                EXPECT_LE(e.glVsPath, 0.03);
            }
        }
    }
};

TEST_F(ImageLightingCorpus, UffiziShIrradianceIsWithin3PercentOfThePathTracer) {
    LUMO_REQUIRE_CORPUS();
    checkProbe("uffizi_latlong_256x128.hdr", 0.03);  // measured 0.020
}

TEST_F(ImageLightingCorpus, GraceShIrradianceIsOffThePathTracerByTheTruncation) {
    LUMO_REQUIRE_CORPUS();
    checkProbe("grace_latlong_512x256.hdr", 0.075);  // measured 0.064
}

TEST_F(ImageLightingCorpus, StageShIrradianceIsOffThePathTracerByTheTruncation) {
    LUMO_REQUIRE_CORPUS();
    checkProbe("StageEnvLatLong.exr", 0.055);  // measured 0.043
}

TEST_F(ImageLightingCorpus, UffiziShIrradianceUpToBand6IsWithin3PercentOfThePathTracer) {
    LUMO_REQUIRE_CORPUS();
    checkProbeHigherOrders("uffizi_latlong_256x128.hdr");
}

TEST_F(ImageLightingCorpus, GraceShIrradianceUpToBand6IsWithin3PercentOfThePathTracer) {
    LUMO_REQUIRE_CORPUS();
    checkProbeHigherOrders("grace_latlong_512x256.hdr");
}

TEST_F(ImageLightingCorpus, StageShIrradianceUpToBand6IsWithin3PercentOfThePathTracer) {
    LUMO_REQUIRE_CORPUS();
    checkProbeHigherOrders("StageEnvLatLong.exr");
}

}  // namespace
}  // namespace lumo::raster
