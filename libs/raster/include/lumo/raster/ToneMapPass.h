// ToneMapPass: the HDR target to display values on the GPU by the CPU's own curves
// (ToneCurves.glsl, lumo::image::ToneMap.h), one full-screen draw. The parameters are uniforms:
// a new exposure or operator reruns this pass only, never the scene. The statistics the global
// operators need (log-average, maximum luminance) come from lumo::image::measureToneMapStatistics
// of the HDR image.
#pragma once

#include <optional>

#include "lumo/gl/Framebuffer.h"
#include "lumo/gl/Program.h"
#include "lumo/gl/StateCache.h"
#include "lumo/gl/Texture.h"
#include "lumo/gl/VertexArray.h"
#include "lumo/image/ToneMap.h"

namespace lumo::raster {

class ToneMapPass {
public:
    explicit ToneMapPass(const gl::ShaderLibrary& library);

    // Encoded display values in [0, 1] (RGB, alpha 1) in an RGBA32F texture of hdr's size.
    const gl::Texture& apply(gl::StateCache& cache, const gl::Texture& hdr,
                             const image::ToneMapParameters& parameters);
    // Linear radiance times `scale` (2^EV), alpha kept: for HDR outputs.
    const gl::Texture& applyLinear(gl::StateCache& cache, const gl::Texture& hdr, float scale);

private:
    const gl::Texture& run(gl::StateCache& cache, const gl::Texture& hdr);
    gl::Program program_;
    gl::VertexArray empty_;
    std::optional<gl::Texture> output_;
    gl::Framebuffer target_;
};

}  // namespace lumo::raster
