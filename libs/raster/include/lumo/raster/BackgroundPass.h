// BackgroundPass: what camera rays that hit nothing see, as one full-screen draw behind the
// scene: the scene's HDR environment when it has one (`--env`), else its VRML Background (sky
// and ground colour bands with their angles, the panorama over them), exactly as the ray
// tracer's escaped rays see them (Whitted.cpp, VrmlLighting.h backgroundRadiance). At most
// kMaxBands colours per band set are used.
#pragma once

#include "lumo/gl/Framebuffer.h"
#include "lumo/gl/Program.h"
#include "lumo/gl/StateCache.h"
#include "lumo/gl/VertexArray.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/raster/ViewSetup.h"

namespace lumo::raster {

class BackgroundPass {
public:
    explicit BackgroundPass(const gl::ShaderLibrary& library);

    // Writes every pixel of `target` (no depth test or write).
    void draw(gl::StateCache& cache, const gl::Framebuffer& target, const GpuScene& scene,
              const ViewSetup& view);

    static constexpr int kMaxBands = 16;

private:
    gl::Program program_;
    gl::VertexArray empty_;
};

}  // namespace lumo::raster
