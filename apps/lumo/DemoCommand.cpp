// lumo demo: renders the showroom (examples/showroom.wrl, embedded in the binary:
// ShowroomScene.h) with the real-time renderer under lumo's default procedural sky (SkyInput.h) to
// DIR/demo.exr (linear radiance) and DIR/demo.png (tone mapped), and writes the sky itself as
// DIR/sky.hdr (lat-long). No file is read: the scene's images are the sky's urn:lumo:sky: urls.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"
#include "RenderContext.h"
#include "ShowroomScene.h"
#include "SkyInput.h"
#include "lumo/core/Error.h"
#include "lumo/envmap/SkyMap.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ImageOps.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/raster/Renderer.h"
#include "lumo/raster/Shaders.h"
#include "lumo/scene/SceneBuilder.h"
#include "lumo/scene/SceneGraph.h"

namespace lumo::app {
namespace {

struct DemoOptions {
    std::string outputDir = "out";
    int width = 960;  // the height is 9/16 of it
    int samples = 2;  // supersampling per axis
};

// Exposure of demo.png in stops, scale 1/32: the sunlit back wall (~10 kcd/m^2) comes out light,
// the sunlit floor (~5) mid-grey.
constexpr float kDemoExposureEv = -5.0f;

// The demo's renderer: the real-time one (libs/raster on OpenGL 4.5, headless through EGL),
// Phong shading, as `lumo render SCENE --size WxH` draws it. The rasteriser has no other
// anti-aliasing, so with `samples` n > 1 the frame is drawn n times wider and higher and
// area-filtered down (n x n supersampling).
image::Image renderShowroom(const scene::RenderScene& scene, int width, int height, int samples) {
    gl::Context context = createRenderContext();
    const gl::ShaderLibrary shaders = raster::rasterShaderLibrary();
    raster::Renderer renderer(shaders);
    const raster::GpuScene gpu(scene);
    const raster::ViewSetup view =
        raster::makeViewSetup(scene.camera, width * samples, height * samples, gpu.bounds());
    raster::FrameSettings settings;
    settings.hdrFormat = gl::TextureFormat::RGBA32F;
    renderer.render(context.stateCache(), gpu, view, settings);
    image::Image frame = renderer.readHdr();
    throwOnGlErrors(context);
    if (samples == 1) return frame;
    return image::resize(frame, width, height);
}

void runDemo(const DemoOptions& options) {
    const int height = options.width * 9 / 16;
    const envmap::SkyParameters sky;  // lumo's default sky, the one showroom.wrl is lit for

    const scene::LoadedSceneGraph loaded =
        scene::loadSceneGraphFromText(showroomSceneText(), kShowroomSceneName);
    std::vector<scene::Diagnostic> diagnostics = loaded.graph.diagnostics;
    scene::SceneBuildOptions build;
    build.resolveImageUrl = skyUrlResolver(sky);
    const scene::RenderScene built = scene::buildRenderScene(loaded.graph, build, diagnostics);
    // The embedded scene is the project's own: any diagnostic is a bug to fix, so say it.
    for (const scene::Diagnostic& d : diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
    if (!loaded.parse.ok())
        throw Error(std::string(kShowroomSceneName) + ": the embedded scene does not parse");

    const image::Image picture = renderShowroom(built, options.width, height, options.samples);

    const std::filesystem::path dir = options.outputDir;
    std::filesystem::create_directories(dir);
    image::WriteOptions write;
    write.toneMap.exposureEv = kDemoExposureEv;
    image::writeImage(dir / "demo.exr", picture, write);
    image::writeImage(dir / "demo.png", picture, write);
    image::writeImage(dir / "sky.hdr", envmap::defaultSkyLatLong(kSkyLatLongWidth));
    for (const char* name : {"demo.exr", "demo.png", "sky.hdr"})
        std::printf("wrote %s\n", (dir / name).c_str());
}

}  // namespace

void addDemoCommand(CLI::App& app) {
    auto options = std::make_shared<DemoOptions>();
    CLI::App* demo = app.add_subcommand(
        "demo",
        "Render the embedded showroom scene under the procedural sky to demo.exr (linear) and "
        "demo.png, and write the sky as sky.hdr");
    demo->add_option("-o,--output", options->outputDir, "Output folder")->capture_default_str();
    demo->add_option("--width", options->width, "Image width in pixels (the height is 9/16 of it)")
        ->check(CLI::Range(16, 7680))
        ->capture_default_str();
    demo->add_option("--samples", options->samples,
                     "Supersampling: samples per pixel along each axis (n x n)")
        ->check(CLI::Range(1, 16))
        ->capture_default_str();
    demo->callback([options] { runDemo(*options); });
}

}  // namespace lumo::app
