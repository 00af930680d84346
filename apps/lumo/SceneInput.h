// What the rendering subcommands share: the --size value, the scene options (--env, --sky and
// its --sky-* options, --time) and loading a scene file into RenderScenes at world times, with
// urn:lumo:sky: urls resolved to the sky's images (SkyInput.h) and the environment attached.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "SkyInput.h"
#include "lumo/envmap/Environment.h"
#include "lumo/scene/RenderScene.h"
#include "lumo/scene/SceneBuilder.h"
#include "lumo/scene/SceneGraph.h"

namespace lumo::app {

// "WIDTHxHEIGHT" with positive sizes within image::kMaxPixels; lumo::Error otherwise.
std::pair<int, int> parseImageSize(const std::string& text);

// SCENE (an existing file), -o/--output (required) and --size, as the rendering subcommands
// take them.
void addSceneFileArguments(CLI::App& command, std::string& scene, std::string& output,
                           std::string& size);

struct SceneCliOptions {
    std::string env;      // an HDR environment file instead of the Background
    bool useSky = false;  // the procedural sky instead of the Background
    SkyCliOptions sky;    // also the sky of urn:lumo:sky: urls
    double time = 0.0;    // world time, seconds
};

// Adds --env, --sky, --sky-* and --time; `environmentRole` ends --env's help text.
void addSceneOptions(CLI::App& command, SceneCliOptions& options,
                     const std::string& environmentRole);

// A scene file parsed once, built at any world time.
class SceneFile {
public:
    // Parses `path`, printing the diagnostics on stderr; parse errors are a lumo::Error
    // ("<path>: N parse error(s), nothing rendered"); loads the environment the options name.
    SceneFile(const std::string& path, const SceneCliOptions& options);

    // The scene at `time` seconds (build diagnostics on stderr), with the environment.
    scene::RenderScene build(double time) const;

private:
    scene::LoadedSceneGraph loaded_;
    scene::ImageUrlResolver skyImages_;
    std::shared_ptr<const envmap::Environment> environment_;
};

}  // namespace lumo::app
