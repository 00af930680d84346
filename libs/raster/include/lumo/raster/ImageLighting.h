// ImageLighting: image-based lighting from an HDR environment, beyond VRML97, computed once per
// environment (not per frame) and read by the scene shader's ibl.glsl:
//  - diffuse: the 9-coefficient SH irradiance (Ramamoorthi & Hanrahan 2001) as three symmetric
//    4x4 matrices M (eq. 12, one per channel, envmap::irradianceMatrices), so that the shader
//    evaluates E(n) = (n, 1)^T M (n, 1) (W m^-2 for radiance in W sr^-1 m^-2); or, at an SH
//    order other than 2 (ImageLightingOptions::shOrder), the irradiance coefficients
//    E_lm = Â_l L_lm of bands l <= order (envmap::convolveClampedCosine), which the shader sums
//    as sum_lm E_lm Y_lm(n) (shBasis.glsl, libs/envmap's basis);
//  - specular: the GGX prefiltered cube mip chain of the HDR toolkit (envmap::ggxPrefilterChain,
//    level k at roughness k / (levels - 1), face edge faceSize >> k) as ONE mipmapped cube
//    texture, and the split-sum DFG table (envmap::dfgLut, Karis 2013) as a 2D texture.
// Both textures are RGBA32F: the sun of the Preetham sky (about 1e6 kcd m^-2) overflows half
// floats. Needs a current context; destroy it before the context.
#pragma once

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/envmap/SphericalHarmonics.h"
#include "lumo/gl/Sampler.h"
#include "lumo/gl/Texture.h"

namespace lumo::raster {

// The SH order ImageLighting keeps as R&H's three 4x4 matrices (bands l <= 2, 9 coefficients);
// every other order is a series of coefficients (ImageLightingOptions::shOrder).
inline constexpr int kMatrixShOrder = 2;

struct ImageLightingOptions {
    // Build the specular part (the GGX chain and the DFG table) that
    // ImageBasedLighting::IrradianceAndSpecular reads; false: the SH irradiance alone (what
    // Irradiance reads), which skips the chain's prefiltering.
    bool specular = true;
    // Face edge of the prefiltered chain's level 0 (roughness 0), texels; a power of two >=
    // envmap::kMinChainFaceSize. The chain stops at 16-texel faces (ggxPrefilterChain's rule:
    // smaller faces cannot follow the roughest lobe), so 128 gives 4 levels at roughness 0, 1/3,
    // 2/3, 1. Throws lumo::Error otherwise.
    int faceSize = 128;
    // Importance samples per texel of level 1, doubled at each further level (GgxOptions).
    int ggxSamples = 128;
    // DFG table edge (texels) and samples per entry (DfgOptions).
    int dfgSize = 64;
    int dfgSamples = 512;
    // Highest SH band l of the diffuse irradiance, 0..envmap::kShMaxBands - 1 (8). 2: the
    // 9-coefficient matrices of R&H 2001 eq. 12 (the default, the E(n) = n^T M n);
    // otherwise (order + 1)^2 coefficients summed in the shader, which follow small bright
    // sources more closely (bands l <= 6 come within 3% of the path tracer on the corpus
    // probes, where 9 coefficients miss by up to 6.4%). Throws lumo::Error outside 0..8.
    int shOrder = kMatrixShOrder;
};

class ImageLighting {
public:
    explicit ImageLighting(const envmap::Environment& environment,
                           const ImageLightingOptions& options = {});

    // R&H 2001 eq. 12 matrices ([0] red, [1] green, [2] blue) from bands l <= 2 of the
    // environment's SH projection (envmap::projectEnvironmentToSh, exact texel solid angles).
    const std::array<glm::mat4, 3>& irradianceMatrices() const { return irradiance_; }
    // ImageLightingOptions::shOrder: 2 reads irradianceMatrices, any other irradianceSh.
    int shOrder() const { return irradianceSh_.bands - 1; }
    // E_lm = Â_l L_lm for bands l <= shOrder (from the same projection as the matrices; W m^-2),
    // so that E(n) = sum_lm E_lm Y_lm(n) (envmap::evalSh).
    const envmap::ShCoefficients& irradianceSh() const { return irradianceSh_; }
    // irradianceSh as the shader's uIrradianceSh array: RGB per coefficient, w = 0.
    const std::vector<glm::vec4>& irradianceShUniform() const { return irradianceShUniform_; }
    // Whether the specular textures below exist (ImageLightingOptions::specular); reading them
    // otherwise is a programming error (LUMO_CHECK).
    bool hasSpecular() const { return prefiltered_.id() != 0; }
    // The GGX chain: mip level k holds roughness k / (levels - 1) (Karis's roughness, GGX
    // alpha = roughness^2), faces in GL order and orientation.
    const gl::Texture& prefiltered() const;
    int prefilteredLevels() const { return prefiltered().desc().levels; }
    // R = scale, G = bias of the split sum; s = n . v, t = roughness.
    const gl::Texture& dfg() const;
    // Trilinear for the chain (seamless cube filtering is on in every context), bilinear
    // clamped for the table.
    const gl::Sampler& prefilteredSampler() const { return prefilteredSampler_; }
    const gl::Sampler& dfgSampler() const { return dfgSampler_; }

private:
    std::array<glm::mat4, 3> irradiance_{};
    envmap::ShCoefficients irradianceSh_;
    std::vector<glm::vec4> irradianceShUniform_;
    gl::Texture prefiltered_;
    gl::Texture dfg_;
    gl::Sampler prefilteredSampler_;
    gl::Sampler dfgSampler_;
};

}  // namespace lumo::raster
