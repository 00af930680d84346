// lumo render SCENE -o OUT: renders a VRML97 / X3D classic scene with the real-time renderer
// (libs/raster on OpenGL 4.5, headless through EGL), VRML97 lighting per pixel into an HDR
// target, then the GPU tone-mapping pass. HDR outputs (.exr .hdr .pfm .tif) are linear radiance
// times 2^EV; 8-bit ones (.png .jpg) are tone mapped on the GPU with the CPU's curves (--exposure,
// --tonemap). --frames START:END:STEP renders the animation at those world times into numbered
// files (out.png -> out.0000.png, out.0001.png, ...). Any GL error is an error (exit 1).
// --ibl adds image-based lighting from the environment to lit surfaces, beyond VRML97 (default
// off, VRML conformance): sh, the 9-coefficient SH irradiance (E(n) = n^T M n, Ramamoorthi &
// Hanrahan 2001), or sh+ggx, that and the split-sum GGX specular from the prefiltered cube mip
// chain (Karis 2013; roughness from shininess, ibl.glsl). It needs --env FILE or --sky (an error
// otherwise); the lighting is computed once, before the first frame. --sh-order N (default 2)
// sums the SH irradiance of bands l <= N instead of the 9-coefficient matrices
// (ImageLightingOptions::shOrder).
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Commands.h"
#include "RenderContext.h"
#include "SceneInput.h"
#include "ToneMapOptions.h"
#include "lumo/core/Error.h"
#include "lumo/envmap/SphericalHarmonics.h"
#include "lumo/gl/Context.h"
#include "lumo/image/ImageFormat.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ToneMap.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/raster/ImageLighting.h"
#include "lumo/raster/Readback.h"
#include "lumo/raster/Renderer.h"
#include "lumo/raster/Shaders.h"
#include "lumo/raster/ToneMapPass.h"

namespace lumo::app {
namespace {

struct RenderCliOptions {
    std::string scene;
    std::string output;
    std::string size = "640x480";
    std::string shading = "phong";
    std::string specular = "blinn";
    std::string ibl = "off";
    int shOrder = raster::kMatrixShOrder;
    SceneCliOptions sceneOptions;
    std::string frames;  // START:END:STEP, seconds
    ToneMapCliOptions toneMap;
};

struct FrameTimes {
    std::vector<double> times;
    bool numbered = false;
};

FrameTimes parseFrames(const std::string& text, double time) {
    if (text.empty()) return {{time}, false};
    double start = 0, end = 0, step = 0;
    char c1 = 0, c2 = 0;
    int consumed = 0;
    if (std::sscanf(text.c_str(), "%lf%c%lf%c%lf%n", &start, &c1, &end, &c2, &step, &consumed) !=
            5 ||
        c1 != ':' || c2 != ':' || consumed != int(text.size()) || !(step > 0) || !(end >= start) ||
        !std::isfinite(start) || !std::isfinite(end))
        throw Error(
            "--frames: expected START:END:STEP in seconds with END >= START and STEP > 0, "
            "such as 0:2:0.5, got \"" +
            text + "\"");
    const double count = std::floor((end - start) / step + 1e-9) + 1;
    if (count > 100000) throw Error("--frames: more than 100000 frames in \"" + text + "\"");
    FrameTimes frames{{}, true};
    for (int i = 0; i < int(count); ++i) frames.times.push_back(start + i * step);
    return frames;
}

// out.png, frame 3 -> out.0003.png.
std::string numberedPath(const std::string& output, int frame) {
    const std::size_t slash = output.find_last_of('/');
    const std::size_t dot = output.find_last_of('.');
    char number[16];
    std::snprintf(number, sizeof number, ".%04d", frame);
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return output + number;
    return output.substr(0, dot) + number + output.substr(dot);
}

raster::ImageBasedLighting imageBasedLighting(const std::string& name) {
    if (name == "sh") return raster::ImageBasedLighting::Irradiance;
    if (name == "sh+ggx") return raster::ImageBasedLighting::IrradianceAndSpecular;
    return raster::ImageBasedLighting::Off;
}

raster::ShadingMode shadingMode(const std::string& name) {
    if (name == "flat") return raster::ShadingMode::Flat;
    if (name == "gouraud") return raster::ShadingMode::Gouraud;
    return raster::ShadingMode::Phong;
}

// CSG shapes have no mesh: only the ray tracer draws them.
void warnAboutCsg(const scene::RenderScene& scene, const std::string& path) {
    std::size_t csg = 0;
    for (const scene::Shape& shape : scene.shapes) csg += shape.solid >= 0 && shape.mesh < 0;
    if (csg > 0)
        std::fprintf(stderr,
                     "%s: warning: %zu CSG shape(s) not drawn: the real-time renderer has no "
                     "CSG yet (lumo trace draws them)\n",
                     path.c_str(), csg);
}

void runRender(const RenderCliOptions& options) {
    const auto outputFormat = image::requireOutputFormat(options.output);
    const auto [width, height] = parseImageSize(options.size);
    const FrameTimes frames = parseFrames(options.frames, options.sceneOptions.time);
    const raster::ImageBasedLighting ibl = imageBasedLighting(options.ibl);
    if (ibl != raster::ImageBasedLighting::Off && options.sceneOptions.env.empty() &&
        !options.sceneOptions.useSky)
        throw Error("--ibl " + options.ibl +
                    " lights the scene from its environment: give --env FILE or --sky");
    const SceneFile file(options.scene, options.sceneOptions);

    gl::Context context = createRenderContext();
    const gl::ShaderLibrary shaders = raster::rasterShaderLibrary();
    raster::Renderer renderer(shaders);
    raster::ToneMapPass toneMap(shaders);
    raster::FrameSettings settings;
    settings.shading = shadingMode(options.shading);
    settings.specular =
        options.specular == "phong" ? raster::SpecularModel::Phong : raster::SpecularModel::Blinn;
    settings.ibl = ibl;
    std::optional<raster::ImageLighting> imageLighting;  // one environment for every frame
    const image::ToneMapSettings toneSettings = options.toneMap.settings();
    // The GPU pass has done the tone mapping: the writer only quantises.
    image::WriteOptions write;
    write.toneMap.op = image::ToneMapOperator::Clamp;
    write.toneMap.transfer = image::TransferFunction::Linear;

    for (std::size_t frame = 0; frame < frames.times.size(); ++frame) {
        const scene::RenderScene scene = file.build(frames.times[frame]);
        if (frame == 0) warnAboutCsg(scene, options.scene);
        if (ibl != raster::ImageBasedLighting::Off && !imageLighting) {
            // --ibl sh reads the SH irradiance only: no GGX chain or DFG table for it.
            imageLighting.emplace(
                *scene.environment,
                raster::ImageLightingOptions{
                    .specular = ibl == raster::ImageBasedLighting::IrradianceAndSpecular,
                    .shOrder = options.shOrder});
            settings.imageLighting = &*imageLighting;
        }
        const raster::GpuScene gpu(scene);
        const raster::ViewSetup view =
            raster::makeViewSetup(scene.camera, width, height, gpu.bounds());
        const gl::Texture& hdr = renderer.render(context.stateCache(), gpu, view, settings);
        image::Image result;
        if (image::isHdrFormat(outputFormat)) {
            result = raster::readImage(
                toneMap.applyLinear(context.stateCache(), hdr, std::exp2(toneSettings.exposureEv)));
        } else {
            const image::ToneMapParameters parameters = image::resolveToneMapParameters(
                toneSettings, image::measureToneMapStatistics(renderer.readHdr()));
            // Only the drawn part of the frame goes through the GPU curve; a one-colour background
            // elsewhere is one clear to its tone-mapped colour (ToneMapPass.h).
            result = raster::readImage(
                toneMap.apply(context.stateCache(), hdr, parameters, &renderer.drawnRegion()));
        }
        throwOnGlErrors(context);
        const std::string path =
            frames.numbered ? numberedPath(options.output, int(frame)) : options.output;
        image::writeImage(path, result, write);
    }
}

}  // namespace

void addRenderCommand(CLI::App& app) {
    auto options = std::make_shared<RenderCliOptions>();
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render a VRML97 / X3D classic scene with OpenGL (headless EGL): VRML97 lighting in HDR");
    addSceneFileArguments(*cmd, options->scene, options->output, options->size);
    cmd->add_option("--shading", options->shading,
                    "flat: face normals; gouraud: lighting per vertex; phong: per pixel")
        ->check(CLI::IsMember({"flat", "gouraud", "phong"}))
        ->capture_default_str();
    cmd->add_option("--specular", options->specular,
                    "Specular term: blinn (VRML's half vector) or phong (mirror vector)")
        ->check(CLI::IsMember({"blinn", "phong"}))
        ->capture_default_str();
    cmd->add_option("--ibl", options->ibl,
                    "Image-based lighting from --env or --sky, beyond VRML: off, sh (SH "
                    "irradiance) or sh+ggx (and GGX prefiltered specular)")
        ->check(CLI::IsMember({"off", "sh", "sh+ggx"}))
        ->capture_default_str();
    cmd->add_option("--sh-order", options->shOrder,
                    "Highest SH band l of the --ibl irradiance, 0.." +
                        std::to_string(envmap::kShMaxBands - 1) +
                        " (2: the 9-coefficient matrices E(n) = n^T M n; 6: within 3% of the "
                        "path tracer on the corpus probes, docs/RASTER.md)")
        ->check(CLI::Range(0, envmap::kShMaxBands - 1))
        ->capture_default_str();
    addSceneOptions(*cmd, options->sceneOptions,
                    "drawn behind the scene instead of the Background");
    cmd->add_option("--frames", options->frames,
                    "START:END:STEP world times (seconds) of an animation, written to numbered "
                    "files OUT.0000.EXT, OUT.0001.EXT, ...");
    addToneMapOptions(*cmd, options->toneMap);
    cmd->callback([options] { runRender(*options); });
}

}  // namespace lumo::app
