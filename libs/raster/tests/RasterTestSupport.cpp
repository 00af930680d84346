#include "RasterTestSupport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lumo/image/ImageIO.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/raster/ViewSetup.h"
#include "lumo/scene/SceneBuilder.h"
#include "lumo/scene/SceneGraph.h"
#include "lumo/trace/EmbreeScene.h"
#include "lumo/trace/Renderer.h"

namespace lumo::raster::test {

void RasterTest::SetUp() {
    const std::string reason = gl::Context::headlessUnavailableReason();
    if (!reason.empty()) GTEST_SKIP() << "no headless OpenGL here: " << reason;
    context_.emplace(
        gl::Context::createHeadless({.debug = true, .debugPolicy = gl::DebugPolicy::Record}));
    shaders_ = rasterShaderLibrary();
    renderer_.emplace(shaders_);
}

void RasterTest::TearDown() {
    if (!context_) return;
    EXPECT_TRUE(log().errors().empty()) << "GL errors during the test:\n" << log().errorReport();
    renderer_.reset();
    context_.reset();
}

image::Image RasterTest::renderRaster(const scene::RenderScene& scene, int width, int height,
                                      FrameSettings settings, const GpuSceneOptions& upload) {
    const GpuScene gpu(scene, upload);
    const ViewSetup view = makeViewSetup(scene.camera, width, height, gpu.bounds());
    settings.hdrFormat = gl::TextureFormat::RGBA32F;
    renderer_->render(state(), gpu, view, settings);
    return renderer_->readHdr();
}

std::vector<unsigned char> RasterTest::silhouetteBand(const scene::RenderScene& scene, int width,
                                                      int height) {
    const ViewSetup view = makeViewSetup(scene.camera, width, height, sceneBounds(scene));
    const std::vector<float> depth = renderer_->depth().readFloat();
    const float n = view.nearDistance, f = view.farDistance;
    // Window depth -> distance along the view axis; negative where nothing was drawn.
    auto viewDepth = [&](int x, int y) {
        const float d = depth[std::size_t(height - 1 - y) * width + x];
        return d >= 1.0f ? -1.0f : n * f / (f - d * (f - n));
    };
    std::vector<unsigned char> band(std::size_t(width) * height, 0);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float z = viewDepth(x, y);
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= width || qy >= height) continue;
                    const float zq = viewDepth(qx, qy);
                    const bool edge =
                        (z < 0) != (zq < 0) ||
                        (z > 0 && zq > 0 && std::abs(z - zq) > 0.05f * std::min(z, zq));
                    if (edge) band[std::size_t(y) * width + x] = 1;
                }
            }
        }
    }
    return band;
}

double RasterTest::traceRelativeMse(const scene::RenderScene& scene, const std::string& name,
                                    int width, int height, float detailTolerancePixels) {
    const image::Image gl = renderRaster(
        scene, width, height, {.detailTolerancePixels = detailTolerancePixels}, {.mipmaps = false});
    const std::vector<unsigned char> band = silhouetteBand(scene, width, height);
    const image::Image rt = renderTrace(scene, width, height);
    const double mse = relativeMse(gl, rt, band);
    std::printf("relative MSE %-28s %.2e\n", name.c_str(), mse);
    if (const char* dir = std::getenv("LUMO_RASTER_LOOK")) {
        image::writeImage(std::string(dir) + "/" + name + "-gl.png", gl, {});
        image::writeImage(std::string(dir) + "/" + name + "-rt.png", rt, {});
    }
    return mse;
}

namespace {

scene::RenderScene build(const scene::LoadedSceneGraph& loaded) {
    EXPECT_TRUE(loaded.parse.ok());
    std::vector<scene::Diagnostic> diagnostics;
    return scene::buildRenderScene(loaded.graph, scene::SceneBuildOptions{}, diagnostics);
}

}  // namespace

scene::RenderScene sceneFromText(const std::string& text, const std::string& fileName) {
    return build(scene::loadSceneGraphFromText(text, fileName));
}

scene::RenderScene sceneFromFile(const std::string& path) {
    return build(scene::loadSceneGraph(path));
}

image::Image renderTrace(const scene::RenderScene& scene, int width, int height) {
    const trace::EmbreeScene embree(scene, trace::EmbreeScene::Options{true});
    trace::RenderOptions options;
    options.width = width;
    options.height = height;
    options.samplesPerAxis = 1;
    options.jitter = false;
    options.whitted.shadows = false;
    return trace::render(embree, options);
}

double relativeMse(const image::Image& a, const image::Image& b,
                   const std::vector<unsigned char>& band) {
    double error = 0, reference = 0;
    for (int y = 0; y < b.height(); ++y) {
        for (int x = 0; x < b.width(); ++x) {
            if (band[std::size_t(y) * b.width() + x]) continue;
            for (int c = 0; c < 3; ++c) {
                const double d = double(a.at(x, y, c)) - double(b.at(x, y, c));
                error += d * d;
                reference += double(b.at(x, y, c)) * double(b.at(x, y, c));
            }
        }
    }
    return reference > 0 ? error / reference : error;
}

}  // namespace lumo::raster::test
