#include "SceneInput.h"

#include <cstdint>
#include <cstdio>
#include <sstream>
#include <vector>

#include "EnvironmentInput.h"
#include "lumo/core/Error.h"
#include "lumo/image/Image.h"

namespace lumo::app {

std::pair<int, int> parseImageSize(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::istringstream s(text);
    if (!(s >> w >> x >> h) || (x != 'x' && x != 'X') || (s >> extra) || w <= 0 || h <= 0 ||
        static_cast<std::int64_t>(w) * h > image::kMaxPixels)
        throw Error("--size: expected WIDTHxHEIGHT with positive sizes, such as 640x480, got \"" +
                    text + "\"");
    return {w, h};
}

void addSceneFileArguments(CLI::App& command, std::string& scene, std::string& output,
                           std::string& size) {
    command.add_option("scene", scene, "Scene file (.wrl, .wrl.gz, .x3dv)")
        ->required()
        ->check(CLI::ExistingFile);
    command
        .add_option("-o,--output", output,
                    "Output image (.exr .hdr .pfm .tif: linear; .png .jpg: tone mapped)")
        ->required();
    command.add_option("--size", size, "Image size WIDTHxHEIGHT")->capture_default_str();
}

void addSceneOptions(CLI::App& command, SceneCliOptions& options,
                     const std::string& environmentRole) {
    CLI::Option* env =
        command.add_option("--env", options.env, "HDR environment " + environmentRole)
            ->check(CLI::ExistingFile);
    command
        .add_flag("--sky", options.useSky,
                  "The procedural sky (--sky-* options, else lumo's default sky) as the "
                  "environment instead of the Background")
        ->excludes(env);
    addSkyOptions(command, options.sky, "sky-");
    command
        .add_option("--time", options.time,
                    "World time in seconds at which TimeSensors, interpolators and ROUTEs are "
                    "evaluated")
        ->check(CLI::Range(-1e12, 1e12));
}

SceneFile::SceneFile(const std::string& path, const SceneCliOptions& options) {
    const envmap::SkyParameters sky = skyParameters(options.sky, SunPosition::DefaultIfAbsent);
    loaded_ = scene::loadSceneGraph(path);
    for (const scene::Diagnostic& d : loaded_.graph.diagnostics)
        std::fprintf(stderr, "%s\n", d.str().c_str());
    if (!loaded_.parse.ok())
        throw Error(path + ": " + std::to_string(loaded_.parse.errors) +
                    " parse error(s), nothing rendered");
    skyImages_ = skyUrlResolver(sky);
    if (!options.env.empty())
        environment_ =
            std::make_shared<const envmap::Environment>(loadEnvironment({options.env, ""}));
    if (options.useSky)
        environment_ = std::make_shared<const envmap::Environment>(skyEnvironment(sky));
}

scene::RenderScene SceneFile::build(double time) const {
    std::vector<scene::Diagnostic> diagnostics;
    scene::SceneBuildOptions options;
    options.time = time;
    options.resolveImageUrl = skyImages_;
    scene::RenderScene built = scene::buildRenderScene(loaded_.graph, options, diagnostics);
    for (const scene::Diagnostic& d : diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
    built.environment = environment_;
    return built;
}

}  // namespace lumo::app
