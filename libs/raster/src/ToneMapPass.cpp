#include "lumo/raster/ToneMapPass.h"

#include <array>

#include "lumo/gl/Draw.h"

namespace lumo::raster {

ToneMapPass::ToneMapPass(const gl::ShaderLibrary& library)
    : program_(gl::Program::build(library, "tone map",
                                  {{gl::ShaderStage::Vertex, "fullscreen.vert.glsl"},
                                   {gl::ShaderStage::Fragment, "tonemap.frag.glsl"}})),
      empty_("tone map (no attributes)") {}

const gl::Texture& ToneMapPass::apply(gl::StateCache& cache, const gl::Texture& hdr,
                                      const image::ToneMapParameters& p) {
    program_.setUniform("uLinearOutput", 0);
    program_.setUniform("uOperator", p.op);
    program_.setUniform("uScale", p.scale);
    program_.setUniform("uLogAverage", p.logAverage);
    program_.setUniform("uKey", p.key);
    program_.setUniform("uWhiteLuminance", p.whiteLuminance);
    program_.setUniform("uMaxLuminance", p.maxLuminance);
    program_.setUniform("uDragoBias", p.dragoBias);
    program_.setUniform("uTransfer", p.transfer);
    program_.setUniform("uGamma", p.gamma);
    return run(cache, hdr);
}

const gl::Texture& ToneMapPass::applyLinear(gl::StateCache& cache, const gl::Texture& hdr,
                                            float scale) {
    program_.setUniform("uLinearOutput", 1);
    program_.setUniform("uScale", scale);
    return run(cache, hdr);
}

const gl::Texture& ToneMapPass::run(gl::StateCache& cache, const gl::Texture& hdr) {
    const int w = hdr.desc().width, h = hdr.desc().height;
    if (!output_ || output_->desc().width != w || output_->desc().height != h) {
        output_.emplace(
            "tone mapped",
            gl::TextureDesc{.format = gl::TextureFormat::RGBA32F, .width = w, .height = h});
        target_ = gl::Framebuffer("tone map target");
        target_.attachColour(0, *output_);
        target_.check();
    }
    gl::PipelineState state;
    state.depthTest = false;
    state.depthWrite = false;
    state.cull = gl::CullMode::None;
    const std::array<gl::TextureBinding, 1> textures{{{.unit = 0, .texture = &hdr}}};
    gl::draw(cache, target_, state, program_, empty_, {.count = 3}, {.textures = textures});
    return *output_;
}

}  // namespace lumo::raster
