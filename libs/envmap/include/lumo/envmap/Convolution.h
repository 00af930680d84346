// Convolutions of an environment (`lumo hdr convolve`): HDR Shop's diffuse and Phong-lobe
// convolutions by brute force over every source texel, the GGX prefiltered cube mip chain and the
// split-sum DFG table (Karis 2013, "Real Shading in Unreal Engine 4"), with filtered importance
// sampling (Colbert & Krivanek 2007, GPU Gems 3 ch. 20).
//
// Every map is computed texel by texel of the output (lumo::parallelForRange over output
// texels); each texel's sum runs in a fixed order on one thread, so results are bit-identical
// whatever the thread count. Output pixels that show no direction (outside a disc, empty cross
// tiles) are 0. The OpenEXR envmap attribute is set as resample() sets it.
//
// Units: inputs are radiance (whatever the map holds, W sr^-1 m^-2); every map written is a
// radiance too (a constant environment L gives L everywhere).
#pragma once

#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/envmap/Projection.h"
#include "lumo/image/Image.h"

namespace lumo::envmap {

// Output map of a diffuse or Phong convolution.
struct ConvolutionOptions {
    // Default: the source's layout.
    std::optional<MapLayout> layout;
    // As ResampleOptions::size (lat-long width, disc diameter, cube face edge), > 0; 0 picks a
    // small map: 64 (lat-long 64 x 32, discs 64 x 64), cube faces 16.
    int size = 0;
    // Diffuse only. 0: sum over every source texel (exact, HDR Shop's). N > 0: first resample
    // the source (area-filtered, ResampleOptions' default 4 x 4) to an N-wide lat-long and sum
    // over that. Irradiance is a cosine-blurred, smooth function, so a source of a few degrees
    // per texel loses little (bench/irradiance_vs_cmgen.sh: 0.42% mean error at 128, 64-px cube,
    // on Grace) at a fraction of the cost ((output texels) x N^2 / 2). Even.
    int sourceSize = 0;
    bool progress = true;
};

// The size ConvolutionOptions::size = 0 picks for `layout`.
int defaultConvolutionSize(const MapLayout& layout);

// HDR Shop's diffuse convolution, brute force (IrradianceReference): every output texel with
// direction n holds E(n) / pi, where E(n) = sum_i L(w_i) max(0, n . w_i) dOmega_i over every
// source texel (W m^-2). E / pi is the radiance a white Lambertian surface with normal n
// reflects, so a constant environment L gives L. Cost: (output texels) x (source texels).
image::Image diffuseConvolution(const Environment& source, const ConvolutionOptions& options = {});

// HDR Shop's Phong (specular) convolution with exponent n >= 0: for a reflection direction r,
//   P(r) = sum_i L(w_i) max(0, r . w_i)^n dOmega_i / sum_i max(0, r . w_i)^n dOmega_i,
// the lobe-weighted mean radiance. The denominator is the discrete form of 2 pi / (n + 1), the
// integral of cos^n over the hemisphere, so P = (n + 1) / (2 pi) sum_i L cos^n dOmega in the
// limit, and a constant map stays exactly constant at every n and source size. Texels whose
// weight cos^n is below kPhongCutoff are skipped: the skipped part of the lobe integral is
// c^((n+1)/n) <= 1e-4 of the whole with c = kPhongCutoff, relative, for a map of uniform
// radiance (more where the skipped texels are brighter than the lobe's mean). Where a lobe is so
// narrow that no texel centre passes the cut-off, the bilinear radiance at r is used.
inline constexpr double kPhongCutoff = 1e-4;
image::Image phongConvolution(const Environment& source, double exponent,
                              const ConvolutionOptions& options = {});

// GGX prefiltering (Karis 2013, split sum, first sum): for a direction r, with N = V = r,
//   P(r) = sum_k L(l_k) (n . l_k) / sum_k (n . l_k)   over samples with n . l_k > 0,
// h_k drawn from D_GGX(h) (n . h) by the Hammersley point k of `samples` (deterministic),
// l_k = 2 (v . h_k) h_k - v. D_GGX(h) = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2) with a = roughness^2
// (Karis's "alpha = roughness^2"). Each sample reads a mip level of the source cube (filtered
// importance sampling, Colbert & Krivanek 2007 eq. 13, here without their bias of +1):
//   lod = max(0, 1/2 log2(Omega_s / Omega_p)),  Omega_s = 1 / (samples * pdf(l)),
//   pdf(l) = D(h) (n . h) / (4 (v . h)) = D(h) / 4 for N = V,  Omega_p = 4 pi / (6 s^2),
// s the base face edge (the power of two at or below the source's texel count), trilinear
// between levels; each level is the solid-angle-weighted 2 x 2 mean of the one above, every face
// with a one-texel border from its neighbours (seamless bilinear). The bias of +1 (cmgen's, and
// lumo's before 2026-12-15) reads texels of 4 Omega_s: with 512 or more samples per texel the
// extra blur costs more than the aliasing it removes (on bench/ggx_vs_cmgen.sh's Grace map,
// scored as there, 128-px faces at roughness 0.25, 256 samples: mean error 0.050 without it,
// 0.123 with it).
inline constexpr int kMinChainFaceSize = 16;

struct GgxOptions {
    // Default: the vertical cross (HDR Shop); any layout works (directions are per texel).
    std::optional<MapLayout> layout;
    // Cube face edge (or ResampleOptions::size for other layouts) of the output, or of level 0
    // of a chain; > 0. 0 picks 64.
    int size = 0;
    // Importance samples per texel, >= 0. One map: `samples` (0 picks 256). Chains: level 1
    // takes `samples` (0 picks 128) and every further level twice as many as the one before, as
    // cmgen does: its faces have a quarter of the texels and its wider lobe reads coarser mips,
    // so each level costs half the one before (bench/ggx_vs_cmgen.sh on Grace: 256 samples at
    // every level with the +1 mip bias gave a mean level error of 0.101, 0.109 at roughness 1).
    int samples = 0;
    // Chains: number of levels, level i at size >> i with roughness i / (levels - 1). 0 picks
    // every level down to a kMinChainFaceSize-pixel face (or only level 0 when size is smaller);
    // at most log2(size) + 1 (down to 1 pixel).
    int levels = 0;
    bool progress = true;
};

// One prefiltered map at `roughness` in [0, 1]. Roughness 0 is resample() of the source (the
// GGX lobe is a delta). Throws lumo::Error for an option out of range.
image::Image ggxPrefilter(const Environment& source, double roughness,
                          const GgxOptions& options = {});
// The mip chain: element i is level i (ggxPrefilter at roughness i / (levels - 1), size >> i);
// one level: roughness 0 only.
std::vector<image::Image> ggxPrefilterChain(const Environment& source,
                                            const GgxOptions& options = {});

// Split-sum DFG table (Karis 2013, second sum): the specular reflectance of GGX with Fresnel
// F = F0 + (1 - F0) (1 - v.h)^5 (Schlick) is F0 * scale + bias, with
//   scale = 1/N sum_k (1 - Fc) G_vis,  bias = 1/N sum_k Fc G_vis,   Fc = (1 - v . h_k)^5,
//   G_vis = G(v, l) (v . h) / ((n . h) (n . v)),
// h_k GGX-distributed (Hammersley), samples with n . l <= 0 counted as 0, and G the Smith-
// Schlick term G1(x) = x / (x (1 - k) + k), k = a / 2, a = roughness^2 (Karis's IBL choice).
// Dimensionless; both in [0, 1].
struct DfgOptions {
    int size = 128;  // width = height, >= 1
    int samples = 512;
    bool progress = true;
};
// A size x size RGB image: R = scale, G = bias, B = 0. Column x holds n . v = (x + 0.5) / size,
// row y (top first) roughness = (y + 0.5) / size.
image::Image dfgLut(const DfgOptions& options = {});
// One entry by Hammersley sampling as dfgLut does: (scale, bias).
glm::dvec2 dfgSampled(double nDotV, double roughness, int samples);
// The same two integrals by midpoint quadrature over the hemisphere of l,
//   scale = int (1 - Fc) f_spec(v, l) (n . l) dl, bias = int Fc f_spec (n . l) dl,
//   f_spec = D(h) G(v, l) / (4 (n . l) (n . v)),
// with `steps` steps in theta and 2 * steps in phi: an independent check of dfgSampled.
glm::dvec2 dfgQuadrature(double nDotV, double roughness, int steps = 512);

}  // namespace lumo::envmap
