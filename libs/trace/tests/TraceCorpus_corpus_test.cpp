// Every classic-encoding scene of the corpus renders in Whitted mode at 32 x 24 without a crash
// and with finite values; textures and Inlines that cannot be loaded are warnings, never errors.
// Files the parser rejects (the corpus keeps deliberately broken ones and VRML 1.0) are counted
// and skipped: `lumo trace` stops before rendering those, with exit 1.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "../../scene/tests/CorpusScenes.h"
#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/scene/SceneBuilder.h"
#include "lumo/scene/SceneGraph.h"
#include "lumo/trace/EmbreeScene.h"
#include "lumo/trace/Renderer.h"

namespace lumo::trace {
namespace {

TEST(TraceCorpus, EveryClassicSceneRendersInWhittedMode) {
    LUMO_REQUIRE_CORPUS();
    int rendered = 0, rejected = 0, unloadedWarnings = 0;
    for (const std::filesystem::path& file :
         test::classicCorpusScenes(test::corpusDir() / "vrml")) {
        SCOPED_TRACE(file.string());
        scene::LoadedSceneGraph loaded;
        try {
            loaded = scene::loadSceneGraph(file);
        } catch (const Error&) {
            ++rejected;
            continue;
        }
        if (!loaded.parse.ok()) {
            ++rejected;
            continue;
        }
        std::vector<scene::Diagnostic> diagnostics;
        const scene::RenderScene built =
            scene::buildRenderScene(loaded.graph, scene::SceneBuildOptions{}, diagnostics);
        for (const scene::Diagnostic& d : diagnostics) {
            if (d.message.find("could be loaded") == std::string::npos) continue;
            EXPECT_EQ(d.severity, scene::Diagnostic::Severity::Warning) << d.str();
            ++unloadedWarnings;
        }
        const EmbreeScene scene(built);
        RenderOptions options;
        options.width = 32;
        options.height = 24;
        options.whitted.maxDepth = 3;
        const image::Image img = render(scene, options);
        int nonFinite = 0;
        for (float v : img.values()) nonFinite += !std::isfinite(v);
        EXPECT_EQ(nonFinite, 0);
        ++rendered;
    }
    std::printf("rendered %d corpus scenes, %d rejected by the parser, %d unloaded-url warnings\n",
                rendered, rejected, unloadedWarnings);
    EXPECT_GT(rendered, 40);
}

}  // namespace
}  // namespace lumo::trace
