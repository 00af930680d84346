// A RenderScene built from scene text, with every diagnostic of loading and building as
// `lumo parse` prints them (one per line): for tests that check a build's result and messages.
#pragma once

#include <string>
#include <vector>

#include "lumo/scene/SceneBuilder.h"

namespace lumo::scene::test {

struct SceneTextBuild {
    RenderScene scene;
    std::string messages;
};

inline SceneTextBuild buildSceneText(const std::string& text, const std::string& fileName) {
    const LoadedSceneGraph loaded = loadSceneGraphFromText(text, fileName);
    std::vector<Diagnostic> diagnostics = loaded.graph.diagnostics;
    SceneTextBuild built;
    built.scene = buildRenderScene(loaded.graph, {}, diagnostics);
    for (const Diagnostic& d : diagnostics) built.messages += d.str() + "\n";
    return built;
}

}  // namespace lumo::scene::test
