// What the raster tests share: a headless debug context that records GL messages and fails the
// test on any GL error (DESIGN.md), skipping, with the reason, only where EGL's surfaceless
// platform is absent; scenes from VRML text; one frame rendered by the rasteriser and by the
// ray tracer (Whitted, no shadows, one sample at each pixel centre); and the comparison metric.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumo/gl/Context.h"
#include "lumo/image/Image.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/raster/Renderer.h"
#include "lumo/raster/Shaders.h"
#include "lumo/raster/ToneMapPass.h"
#include "lumo/scene/RenderScene.h"

namespace lumo::raster::test {

class RasterTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    gl::Context& context() { return *context_; }
    gl::StateCache& state() { return context_->stateCache(); }
    gl::DebugLog& log() { return *context_->debugLog(); }
    const gl::ShaderLibrary& shaders() const { return shaders_; }

    // The rasteriser's radiance (RGBA32F target) of the scene's camera at width x height.
    image::Image renderRaster(const scene::RenderScene& scene, int width, int height,
                              FrameSettings settings = {}, const GpuSceneOptions& upload = {});
    // The same frame's silhouette band: 1 where a pixel or one of its 8 neighbours differs in
    // coverage or lies at a depth more than 5% (of the nearer) away, else 0.
    std::vector<unsigned char> silhouetteBand(const scene::RenderScene& scene, int width,
                                              int height);

    // Phong raster (textures without mipmaps, as the ray tracer samples them) against
    // renderTrace, relativeMse outside silhouetteBand; prints the value
    // ("relative MSE <name> <value>", the numbers of docs/RASTER.md) and, where
    // $LUMO_RASTER_LOOK names a folder, writes <name>-gl.png and <name>-rt.png there. The
    // raster draws the builder's meshes as the ray tracer's --tessellate mode traces them,
    // unless detailTolerancePixels > 0 (FrameSettings: coarser cuts of small primitives).
    double traceRelativeMse(const scene::RenderScene& scene, const std::string& name, int width,
                            int height, float detailTolerancePixels = 0.0f);

    std::optional<Renderer> renderer_;

private:
    std::optional<gl::Context> context_;
    gl::ShaderLibrary shaders_;
};

// Parses and builds VRML97 text (named `fileName` for relative urls); fails the test on parse
// errors.
scene::RenderScene sceneFromText(const std::string& text, const std::string& fileName = "test.wrl");
scene::RenderScene sceneFromFile(const std::string& path);

// The ray tracer's Whitted radiance with shadows off, one sample at each pixel centre.
image::Image renderTrace(const scene::RenderScene& scene, int width, int height);

// sum (a - b)^2 / sum b^2 over RGB of the pixels where band is 0.
double relativeMse(const image::Image& a, const image::Image& b,
                   const std::vector<unsigned char>& band);

}  // namespace lumo::raster::test
