// The real-time renderer's frame cost on one scene, two ways:
//  - headless (default): EGL, an HDR frame (--hdr-format, default RGBA16F; Phong: lighting per
//    pixel) and the GPU tone map (into RGBA32F, over the frame's DrawnRegion) at --size; after
//    --warmup frames, --frames frames with every pass timed between glFinish calls by the wall
//    clock and the process's CPU time (gl::FinishTimer: Renderer's FrameSettings::timePasses, and
//    the same around ToneMapPass; llvmpipe's timestamp queries time one tile). Prints the median
//    wall/CPU milliseconds of each pass, the whole frame's by the wall clock (render + tone map +
//    glFinish), and the process's CPU time per frame (all threads, llvmpipe's included: under
//    load the wall clock also waits for other processes; the CPU time does not).
//  - --window SECONDS: a --size GLFW window (run it under `xvfb-run -a`, as view3dscene's window
//    FPS is measured: ../shared/peers/v3d_fps_interactive.sh), no vsync, each frame the HDR frame,
//    the tone map drawn straight into the window's back buffer (over the frame's DrawnRegion: a
//    one-colour background elsewhere is one clear) and a buffer swap, for SECONDS
//    after --warmup frames. Prints frames per wall-clock second, the figure view3dscene writes
//    into its caption, and CPU ms per frame. Before timing, the window's back buffer is read once
//    and must show the tone-mapped frame.
// Both use a non-debug context (as view3dscene's) and fail on any glGetError at the end.
//   raster_passes SCENE [--sky | --env FILE] [--size 1280x720] [--frames 30] [--warmup 5]
//                 [--window SECONDS] [--shading phong|gouraud|flat] [--hdr-format F]
//                 [--anisotropy N] [--detail-tolerance PIXELS]
// The tone-map parameters (ACES, exposure 0) are resolved once from the first frame.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <CLI/CLI.hpp>

#include "SceneInput.h"
#include "lumo/core/Error.h"
#include "lumo/gl/Context.h"
#include "lumo/gl/FinishTimer.h"
#include "lumo/gl/Framebuffer.h"
#include "lumo/image/ToneMap.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/raster/Readback.h"
#include "lumo/raster/Renderer.h"
#include "lumo/raster/Shaders.h"
#include "lumo/raster/ToneMapPass.h"

namespace {

using namespace lumo;
using Clock = std::chrono::steady_clock;

struct BenchOptions {
    std::string scene;
    std::string size = "1280x720";
    std::string shading = "phong";  // its name, for the report
    std::string hdrFormat = "rgba16f";
    app::SceneCliOptions sceneOptions;
    int frames = 30;
    int warmup = 5;
    double windowSeconds = 0.0;    // 0: headless
    float anisotropy = 16.0f;      // GpuSceneOptions::maxAnisotropy
    float detailTolerance = 1.0f;  // FrameSettings::detailTolerancePixels
};

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void throwOnGlError(const char* where) {
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04X", error);
        throw Error(std::string("GL error ") + code + " " + where);
    }
}

// What both modes draw: the scene uploaded once, its view, the renderer and the tone map.
class Frame {
public:
    // `transfer`: the tone map's encoding (Linear where the target encodes sRGB itself).
    Frame(const scene::RenderScene& scene, int width, int height, raster::ShadingMode shading,
          gl::TextureFormat hdrFormat, const raster::GpuSceneOptions& upload,
          float detailTolerancePixels,
          image::TransferFunction transfer = image::TransferFunction::Srgb)
        : transfer_(transfer),
          shaders_(raster::rasterShaderLibrary()),
          renderer_(shaders_),
          toneMap_(shaders_),
          gpu_(scene, upload),
          view_(raster::makeViewSetup(scene.camera, width, height, gpu_.bounds())) {
        settings_.shading = shading;
        settings_.hdrFormat = hdrFormat;
        settings_.detailTolerancePixels = detailTolerancePixels;
    }

    // The HDR frame and its tone map; the passes timed where `toneMap` is given (the tone map's
    // there).
    const gl::Texture& draw(gl::StateCache& cache, gl::Elapsed* toneMap) {
        const gl::Texture& hdr = renderHdr(cache, toneMap != nullptr);
        const gl::FinishTimer timer(toneMap);
        return toneMap_.apply(cache, hdr, *toneParameters_, &renderer_.drawnRegion());
    }
    // The frame tone-mapped straight into `window` (no intermediate texture, no blit).
    void present(gl::StateCache& cache, const gl::Framebuffer& window) {
        const gl::Texture& hdr = renderHdr(cache, false);
        toneMap_.applyTo(cache, hdr, *toneParameters_, window, &renderer_.drawnRegion());
    }
    const std::optional<raster::PassTimings>& passTimings() const {
        return renderer_.passTimings();
    }
    std::size_t drawnRectangles() const { return renderer_.drawnRegion().rects.size(); }
    std::size_t trianglesDrawn() const { return renderer_.trianglesDrawn(); }
    // Percent of the frame's pixels in its drawn region (what the tone map reads).
    double drawnPercent() const {
        long long pixels = 0;
        for (const gl::Rect& r : renderer_.drawnRegion().rects)
            pixels += (long long)r.width * r.height;
        return 100.0 * double(pixels) / (double(view_.width) * double(view_.height));
    }

private:
    const gl::Texture& renderHdr(gl::StateCache& cache, bool timePasses) {
        settings_.timePasses = timePasses;
        const gl::Texture& hdr = renderer_.render(cache, gpu_, view_, settings_);
        if (!toneParameters_) {
            image::ToneMapSettings toneSettings;
            toneSettings.transfer = transfer_;
            toneParameters_ = image::resolveToneMapParameters(
                toneSettings, image::measureToneMapStatistics(renderer_.readHdr()));
        }
        return hdr;
    }

    image::TransferFunction transfer_;
    gl::ShaderLibrary shaders_;
    raster::Renderer renderer_;
    raster::ToneMapPass toneMap_;
    raster::GpuScene gpu_;
    raster::ViewSetup view_;
    raster::FrameSettings settings_;
    std::optional<image::ToneMapParameters> toneParameters_;
};

// Medians of each pass's wall and CPU milliseconds over frames.
class PassStatistics {
public:
    void add(const std::string& pass, const gl::Elapsed& time) {
        auto it = std::find_if(passes_.begin(), passes_.end(),
                               [&](const auto& p) { return p.first == pass; });
        if (it == passes_.end()) it = passes_.insert(passes_.end(), {pass, {}});
        it->second.wall.push_back(time.wall);
        it->second.cpu.push_back(time.cpu);
    }
    // "pass wall/cpu" for each pass, in the order first added.
    std::string report() const {
        std::string text;
        char item[96];
        for (const auto& [pass, times] : passes_) {
            std::snprintf(item, sizeof item, "%s%s %.2f/%.2f", text.empty() ? "" : ", ",
                          pass.c_str(), median(times.wall), median(times.cpu));
            text += item;
        }
        return text;
    }

private:
    struct Times {
        std::vector<double> wall, cpu;
    };
    std::vector<std::pair<std::string, Times>> passes_;
};

void runHeadless(const BenchOptions& options, const scene::RenderScene& scene, int width,
                 int height, raster::ShadingMode shading, gl::TextureFormat hdrFormat) {
    gl::Context context = gl::Context::createHeadless({.debug = false});
    Frame frame(scene, width, height, shading, hdrFormat, {.maxAnisotropy = options.anisotropy},
                options.detailTolerance);
    gl::Elapsed tone;
    for (int i = 0; i < options.warmup; ++i) frame.draw(context.stateCache(), &tone);
    PassStatistics statistics;
    std::vector<double> wall;
    const double cpuStart = gl::processCpuMilliseconds();
    for (int i = 0; i < options.frames; ++i) {
        const Clock::time_point start = Clock::now();
        frame.draw(context.stateCache(), &tone);
        glFinish();
        wall.push_back(millisecondsSince(start));
        const raster::PassTimings& t = *frame.passTimings();
        statistics.add("background", t.background);
        statistics.add("opaque", t.opaque);
        statistics.add("lines", t.lines);
        statistics.add("transparent", t.transparent);
        statistics.add("tone map", tone);
        gl::Elapsed sum = t.total();
        sum += tone;
        statistics.add("sum", sum);
    }
    const double cpuPerFrame = (gl::processCpuMilliseconds() - cpuStart) / options.frames;
    throwOnGlError("while rendering");
    std::printf(
        "%s %dx%d %s (%s, %s, %gx anisotropy), median of %d frames, ms per pass wall/CPU "
        "(glFinish to glFinish): %s; frame wall ms %.2f (%.1f frames/s); CPU ms per frame %.2f; "
        "drawn region %.0f%% of the frame in %zu rectangles; %zu triangles drawn\n",
        options.scene.c_str(), width, height, context.renderer().c_str(), options.shading.c_str(),
        options.hdrFormat.c_str(), double(options.anisotropy), options.frames,
        statistics.report().c_str(), median(wall), 1000.0 / median(wall), cpuPerFrame,
        frame.drawnPercent(), frame.drawnRectangles(), frame.trianglesDrawn());
}

// Whether the window's back buffer is sRGB-encoded: then, with GL_FRAMEBUFFER_SRGB on (the
// StateCache's setting), the blit encodes linear values and the tone map must not.
bool windowEncodesSrgb() {
    GLint encoding = GL_LINEAR;
    glGetNamedFramebufferAttachmentParameteriv(0, GL_BACK_LEFT,
                                               GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &encoding);
    return encoding == GL_SRGB;
}

// The window shows the frame: its back buffer after `present` against the tone-mapped texture
// (sRGB-encoded here where the window encodes), to within 8-bit quantisation.
template <typename Present>
void checkWindowShowsFrame(const gl::Texture& picture, const Present& present, int width,
                           int height, bool srgbWindow) {
    present();
    std::vector<unsigned char> window(std::size_t(width) * std::size_t(height) * 4);
    glNamedFramebufferReadBuffer(0, GL_BACK);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadnPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(window.size()),
                  window.data());
    const image::Image expected = raster::readImage(picture, 3);  // top row first
    float worst = 0.0f;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = (std::size_t(height - 1 - y) * width + x) * 4 + c;
                const float value = expected.at(x, y, c);
                const float shown = srgbWindow ? image::srgbEncode(value) : value;
                worst = std::max(worst, std::abs(window[i] / 255.0f - shown));
            }
    if (worst > 1.0f / 255.0f)
        throw Error("the window does not show the frame: a value differs by " +
                    std::to_string(worst));
}

void runWindow(const BenchOptions& options, const scene::RenderScene& scene, int width, int height,
               raster::ShadingMode shading, gl::TextureFormat hdrFormat) {
    gl::Context context = gl::Context::createWindow(
        {.width = width, .height = height, .title = "raster_passes", .vsync = false},
        {.debug = false});
    int pixelsWide = 0, pixelsHigh = 0;
    context.framebufferSize(pixelsWide, pixelsHigh);
    const bool srgbWindow = windowEncodesSrgb();
    Frame frame(scene, pixelsWide, pixelsHigh, shading, hdrFormat,
                {.maxAnisotropy = options.anisotropy}, options.detailTolerance,
                srgbWindow ? image::TransferFunction::Linear : image::TransferFunction::Srgb);
    const gl::Framebuffer window = gl::Framebuffer::windowTarget(pixelsWide, pixelsHigh);
    const auto draw = [&] { frame.present(context.stateCache(), window); };
    const auto present = [&] {
        draw();
        context.swapBuffers();
    };
    for (int i = 0; i < options.warmup; ++i) present();
    checkWindowShowsFrame(frame.draw(context.stateCache(), nullptr), draw, pixelsWide, pixelsHigh,
                          srgbWindow);
    const double cpuStart = gl::processCpuMilliseconds();
    const Clock::time_point start = Clock::now();
    int frames = 0;
    double elapsedMs = 0.0;
    while (elapsedMs < 1000.0 * options.windowSeconds) {
        present();
        ++frames;
        elapsedMs = millisecondsSince(start);
    }
    const double cpuPerFrame = (gl::processCpuMilliseconds() - cpuStart) / frames;
    throwOnGlError("while presenting");
    std::printf(
        "%s window %dx%d (%s) %s (%s, %s, %gx anisotropy): %d frames in %.2f s = %.2f frames/s "
        "(%.1f ms/frame, CPU "
        "%.1f ms/frame)\n",
        options.scene.c_str(), pixelsWide, pixelsHigh, srgbWindow ? "sRGB" : "linear",
        context.renderer().c_str(), options.shading.c_str(), options.hdrFormat.c_str(),
        double(options.anisotropy), frames, elapsedMs / 1000.0, 1000.0 * frames / elapsedMs,
        elapsedMs / frames, cpuPerFrame);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app("Milliseconds per pass and frames/s of lumo's real-time renderer on one scene");
    BenchOptions options;
    app.add_option("scene", options.scene, "Scene file")->required()->check(CLI::ExistingFile);
    app.add_option("--size", options.size, "Frame (or window) size WIDTHxHEIGHT")
        ->capture_default_str();
    const std::map<std::string, raster::ShadingMode> shadings{
        {"flat", raster::ShadingMode::Flat},
        {"gouraud", raster::ShadingMode::Gouraud},
        {"phong", raster::ShadingMode::Phong}};
    app.add_option("--shading", options.shading, "flat, gouraud or phong (per pixel)")
        ->check(CLI::IsMember(shadings))
        ->capture_default_str();
    const std::map<std::string, gl::TextureFormat> hdrFormats{
        {"rgba16f", gl::TextureFormat::RGBA16F}, {"rgba32f", gl::TextureFormat::RGBA32F}};
    app.add_option("--hdr-format", options.hdrFormat, "HDR target: rgba16f or rgba32f")
        ->check(CLI::IsMember(hdrFormats))
        ->capture_default_str();
    app.add_option("--frames", options.frames, "Timed frames (headless)")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    app.add_option("--warmup", options.warmup, "Frames drawn before timing")
        ->check(CLI::Range(0, 100000))
        ->capture_default_str();
    app.add_option("--anisotropy", options.anisotropy,
                   "Most anisotropy of mipmapped textures (1: trilinear only)")
        ->check(CLI::Range(1.0f, 16.0f))
        ->capture_default_str();
    app.add_option("--detail-tolerance", options.detailTolerance,
                   "Pixels a curved primitive's cut may stray from its outline (0: the scene "
                   "builder's meshes)")
        ->check(CLI::Range(0.0f, 100.0f))
        ->capture_default_str();
    app.add_option("--window", options.windowSeconds,
                   "Seconds of frames in a window (under xvfb-run) instead of headless")
        ->check(CLI::Range(0.1, 3600.0));
    app::addSceneOptions(app, options.sceneOptions, "drawn behind the scene");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;  // --help: 0; usage errors: 2, as lumo's
    }
    try {
        const auto [width, height] = app::parseImageSize(options.size);
        const app::SceneFile file(options.scene, options.sceneOptions);
        const scene::RenderScene scene = file.build(options.sceneOptions.time);
        const raster::ShadingMode shading = shadings.at(options.shading);
        const gl::TextureFormat hdrFormat = hdrFormats.at(options.hdrFormat);
        if (options.windowSeconds > 0)
            runWindow(options, scene, width, height, shading, hdrFormat);
        else
            runHeadless(options, scene, width, height, shading, hdrFormat);
    } catch (const Error& e) {
        std::fprintf(stderr, "raster_passes: %s\n", e.what());
        return 1;
    }
    return 0;
}
