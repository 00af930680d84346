// GGX prefiltered environment maps by filtered importance sampling (Convolution.h).
#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "ConvolutionSupport.h"
#include "CubeMipChain.h"
#include "lumo/core/Error.h"
#include "lumo/envmap/Convolution.h"
#include "lumo/envmap/Resample.h"

namespace lumo::envmap {
namespace {

constexpr int kDefaultGgxSize = 64;

// The source as a Faces cube at a power-of-two face edge about its own texel count, with its
// mips: the prefiltered source that filtered importance sampling reads.
detail::CubeMipChain sourceMips(const Environment& source) {
    const MapLayout faces{Projection::Cube, CubeLayout::Faces};
    const int match = matchingSize(faces, source.texelCount());
    ResampleOptions options;
    options.layout = faces;
    options.size = static_cast<int>(std::bit_floor(static_cast<unsigned>(std::max(match, 1))));
    options.progress = false;
    // 2 x 2 sub-samples: the base has about the source's texel count, so each sub-sample is
    // about a source texel; 4 x 4 changed no level's error by more than 1e-4 (Grace, scored as
    // bench/ggx_vs_cmgen.sh scores) at 3x the cost.
    options.samples = 2;
    return detail::CubeMipChain(resample(source, options));
}

// A sample of the GGX lobe about the local normal (0, 0, 1), the same for every texel (with
// N = V the lobe depends on the normal only through this frame): the direction l, its weight
// n . l / sum (n . l) and the mip level it reads, `level` + `blend` between level and level + 1.
struct LobeSample {
    glm::vec3 l;
    float weight;
    int level;
    float blend;
};

std::vector<LobeSample> lobeSamples(double alpha, int samples, const detail::CubeMipChain& mips) {
    std::vector<LobeSample> lobe;
    // Solid angle of a base-level texel, the average 4 pi / (6 s^2) (sr).
    const double omegaP =
        4.0 * std::numbers::pi / (6.0 * mips.baseSize() * static_cast<double>(mips.baseSize()));
    const double maxLod = mips.levelCount() - 1;
    double weightSum = 0.0;
    for (int k = 0; k < samples; ++k) {
        const glm::dvec3 h = detail::sampleGgxHalfVector(
            detail::hammersley(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(samples)),
            alpha, glm::dvec3(0, 0, 1));
        const double nDotH = h.z;
        const double nDotL = 2.0 * nDotH * nDotH - 1.0;  // l = 2 (v.h) h - v with v = n
        if (nDotL <= 0.0) continue;
        // pdf(l) = D (n.h) / (4 v.h) = D / 4 (sr^-1); Colbert & Krivanek 2007 eq. 12-13.
        const double pdf = detail::ggxD(nDotH, alpha) / 4.0;
        const double omegaS = 1.0 / (samples * pdf);
        const double lod = std::clamp(0.5 * std::log2(omegaS / omegaP), 0.0, maxLod);
        const int level = std::min(static_cast<int>(lod), mips.levelCount() - 1);
        const glm::dvec3 l(2.0 * nDotH * h.x, 2.0 * nDotH * h.y, nDotL);
        lobe.push_back({glm::vec3(l), static_cast<float>(nDotL), level,
                        level + 1 < mips.levelCount() ? static_cast<float>(lod - level) : 0.0f});
        weightSum += nDotL;
    }
    // Karis 2013: weighting by n . l; h = n always passes, so weightSum > 0.
    for (LobeSample& s : lobe) s.weight = static_cast<float>(s.weight / weightSum);
    return lobe;
}

constexpr int kDefaultGgxSamples = 256;
constexpr int kDefaultChainSamples = 128;

// Samples per texel at level i >= 1 of a chain (GgxOptions::samples).
int chainSamples(int samples, int level) {
    return (samples > 0 ? samples : kDefaultChainSamples) << std::min(level - 1, 20);
}

void checkGgx(double roughness, const GgxOptions& options) {
    if (!(roughness >= 0.0 && roughness <= 1.0))
        throw Error("ggx prefilter: roughness must be in [0, 1], got " + std::to_string(roughness));
    if (options.samples < 0)
        throw Error("ggx prefilter: samples must be >= 0, got " + std::to_string(options.samples));
}

// One map at roughness > 0 from the source mips.
image::Image prefilterSampled(const detail::CubeMipChain& mips, double roughness, int samples,
                              const MapLayout& layout, int size, bool progress) {
    const std::vector<LobeSample> lobe = lobeSamples(roughness * roughness, samples, mips);
    return detail::mapTexels(layout, size, "ggx prefilter", progress, [&](const glm::vec3& n) {
        const glm::vec3 up = std::abs(n.z) < 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
        const glm::vec3 tx = glm::normalize(glm::cross(up, n));
        const glm::vec3 ty = glm::cross(n, tx);
        glm::vec3 sum(0.0f);
        for (const LobeSample& s : lobe) {
            const detail::CubePoint p = detail::cubePoint(tx * s.l.x + ty * s.l.y + n * s.l.z);
            glm::vec3 c = mips.bilinear(s.level, p);
            if (s.blend > 0.0f) c += s.blend * (mips.bilinear(s.level + 1, p) - c);
            sum += s.weight * c;
        }
        return sum;
    });
}

MapLayout ggxLayout(const GgxOptions& options) {
    return options.layout.value_or(MapLayout{Projection::Cube, CubeLayout::VerticalCross});
}

}  // namespace

image::Image ggxPrefilter(const Environment& source, double roughness, const GgxOptions& options) {
    checkGgx(roughness, options);
    const MapLayout layout = ggxLayout(options);
    const int size = options.size > 0 ? options.size : kDefaultGgxSize;
    detail::checkOutputSize(layout, size);
    if (roughness == 0.0) {
        // The lobe is a delta: the map is the source itself.
        ResampleOptions resampleOptions;
        resampleOptions.layout = layout;
        resampleOptions.size = size;
        resampleOptions.progress = options.progress;
        return resample(source, resampleOptions);
    }
    return prefilterSampled(sourceMips(source), roughness,
                            options.samples > 0 ? options.samples : kDefaultGgxSamples, layout,
                            size, options.progress);
}

std::vector<image::Image> ggxPrefilterChain(const Environment& source, const GgxOptions& options) {
    checkGgx(0.0, options);
    const MapLayout layout = ggxLayout(options);
    if (layout.projection != Projection::Cube)
        throw Error("ggx prefilter chain: the output must be a cube map, got " +
                    layoutName(layout));
    const int size = options.size > 0 ? options.size : kDefaultGgxSize;
    detail::checkOutputSize(layout, size);
    const int maxLevels = std::bit_width(static_cast<unsigned>(size));  // floor(log2 size) + 1
    // By default the chain stops at kMinChainFaceSize-pixel faces: a bilinear lookup in smaller
    // faces cannot follow even the roughest lobe (docs/BENCHMARKS.md, GGX chain: 24% mean error
    // at 2 pixels, 53% at 1 on a full 64-pixel chain of uffizi), and cmgen stops at 16 too.
    const int minLevelSize = std::min(size, kMinChainFaceSize);
    const int levels = options.levels > 0
                           ? options.levels
                           : std::bit_width(static_cast<unsigned>(size / minLevelSize));
    if (levels > maxLevels)
        throw Error("ggx prefilter chain: a face of " + std::to_string(size) +
                    " pixels has at most " + std::to_string(maxLevels) + " mip levels, got " +
                    std::to_string(levels));
    const detail::CubeMipChain mips = sourceMips(source);
    std::vector<image::Image> chain;
    for (int i = 0; i < levels; ++i) {
        const int levelSize = size >> i;
        if (i == 0) {
            // Roughness 0: the source itself, read from the mips' base when the sizes agree.
            if (levelSize == mips.baseSize()) {
                chain.push_back(detail::mapTexels(
                    layout, levelSize, "ggx prefilter", options.progress,
                    [&](const glm::vec3& d) { return mips.bilinear(0, detail::cubePoint(d)); }));
            } else {
                chain.push_back(ggxPrefilter(source, 0.0, options));
            }
            continue;
        }
        const double roughness = static_cast<double>(i) / (levels - 1);
        chain.push_back(prefilterSampled(mips, roughness, chainSamples(options.samples, i), layout,
                                         levelSize, options.progress));
    }
    return chain;
}

}  // namespace lumo::envmap
