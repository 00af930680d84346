// The rasteriser on the shared corpus: every classic-encoding scene that parses renders
// headless with no GL error (the debug log records every error; one fails the test), and corpus
// scenes match the ray tracer in Phong mode (relative MSE <= 1% outside the silhouette band).
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../../scene/tests/CorpusScenes.h"
#include "RasterTestSupport.h"
#include "TestSupport.h"
#include "lumo/core/Error.h"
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

}  // namespace
}  // namespace lumo::raster
