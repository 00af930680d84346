// The raster library's GLSL sources (libs/raster/shaders, plus ToneCurves.glsl from libs/image
// and VrmlLightingModel.glsl from libs/scene), embedded at build time.
#pragma once

#include "lumo/gl/ShaderLibrary.h"

namespace lumo::raster {

gl::ShaderLibrary rasterShaderLibrary();

}  // namespace lumo::raster
