#include "lumo/raster/Shaders.h"

#include "rasterShaders.h"

namespace lumo::raster {

gl::ShaderLibrary rasterShaderLibrary() {
    return gl::ShaderLibrary(gl::shaders::rasterShaders());
}

}  // namespace lumo::raster
