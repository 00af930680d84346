#include "lumo/raster/ImageLighting.h"

#include <algorithm>
#include <bit>
#include <span>
#include <string>
#include <vector>

#include "RgbaTexels.h"
#include "lumo/core/Check.h"
#include "lumo/core/Error.h"
#include "lumo/envmap/Convolution.h"
#include "lumo/envmap/EnvironmentSh.h"
#include "lumo/envmap/SphericalHarmonics.h"

namespace lumo::raster {
namespace {

// The chain's level k (GL faces stacked in face order) into mip level k of one cube texture.
gl::Texture uploadChain(const std::vector<image::Image>& chain, int faceSize) {
    gl::Texture cube("ibl prefiltered GGX", {.kind = gl::TextureKind::CubeMap,
                                             .format = gl::TextureFormat::RGBA32F,
                                             .width = faceSize,
                                             .height = faceSize,
                                             .levels = static_cast<int>(chain.size())});
    for (std::size_t level = 0; level < chain.size(); ++level) {
        const std::array<image::Image, 6> faces = envmap::splitFaces(chain[level]);
        for (int f = 0; f < 6; ++f)
            cube.upload({.level = int(level), .layer = f},
                        std::span<const float>(rgbaTexels(faces[std::size_t(f)], false)));
    }
    return cube;
}

// dfgLut's row y (top first) holds roughness (y + 0.5) / size; uploaded unflipped, row y is GL's
// t = (y + 0.5) / size, so the texture is looked up at (n . v, roughness).
gl::Texture uploadDfg(const image::Image& table) {
    gl::Texture dfg(
        "ibl DFG",
        {.format = gl::TextureFormat::RGBA32F, .width = table.width(), .height = table.height()});
    dfg.upload({}, std::span<const float>(rgbaTexels(table, false)));
    return dfg;
}

}  // namespace

ImageLighting::ImageLighting(const envmap::Environment& environment,
                             const ImageLightingOptions& options) {
    if (options.faceSize < envmap::kMinChainFaceSize ||
        !std::has_single_bit(unsigned(options.faceSize)))
        throw Error("image-based lighting: faceSize must be a power of two >= " +
                    std::to_string(envmap::kMinChainFaceSize) + ", got " +
                    std::to_string(options.faceSize));
    if (options.shOrder < 0 || options.shOrder >= envmap::kShMaxBands)
        throw Error("image-based lighting: shOrder must be in [0, " +
                    std::to_string(envmap::kShMaxBands - 1) + "], got " +
                    std::to_string(options.shOrder));
    // One projection for both forms; at order 2 exactly the 3 bands of the matrices.
    const int bands = options.shOrder + 1;
    const envmap::ShCoefficients radiance =
        envmap::projectEnvironmentToSh(std::max(bands, 3), environment);
    irradiance_ = envmap::irradianceMatrices(radiance);
    irradianceSh_ = envmap::convolveClampedCosine(envmap::truncateSh(radiance, bands));
    for (const glm::vec3& e : irradianceSh_.c) irradianceShUniform_.emplace_back(e, 0.0f);
    if (!options.specular) return;

    envmap::GgxOptions ggx;
    ggx.layout = envmap::MapLayout{envmap::Projection::Cube, envmap::CubeLayout::Faces};
    ggx.size = options.faceSize;
    ggx.samples = options.ggxSamples;
    ggx.levels = 0;  // the chain's own rule: down to kMinChainFaceSize-texel faces
    ggx.progress = false;
    prefiltered_ = uploadChain(envmap::ggxPrefilterChain(environment, ggx), options.faceSize);

    dfg_ = uploadDfg(envmap::dfgLut(
        {.size = options.dfgSize, .samples = options.dfgSamples, .progress = false}));

    prefilteredSampler_ = gl::Sampler("ibl prefiltered", {.mipmaps = true});
    dfgSampler_ = gl::Sampler("ibl DFG", {});
}

const gl::Texture& ImageLighting::prefiltered() const {
    LUMO_CHECK(hasSpecular());
    return prefiltered_;
}

const gl::Texture& ImageLighting::dfg() const {
    LUMO_CHECK(hasSpecular());
    return dfg_;
}

}  // namespace lumo::raster
