// HDR Shop's Phong-lobe convolution by brute force (Convolution.h).
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "ConvolutionSupport.h"
#include "lumo/core/Error.h"
#include "lumo/core/Parallel.h"
#include "lumo/envmap/Convolution.h"

namespace lumo::envmap {
namespace {

struct PhongTexel {
    glm::vec3 direction;  // unit
    float solidAngle;     // sr
    glm::vec3 rgb;        // radiance
};

std::vector<PhongTexel> collectTexels(const Environment& source) {
    std::vector<PhongTexel> all(static_cast<std::size_t>(source.texelCount()));
    parallelForRange(0, source.texelCount(), 4096, [&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t i = begin; i < end; ++i) {
            const Texel t = source.texel(i);
            all[i] = {t.direction, t.solidAngle, t.rgb};
        }
    });
    std::erase_if(all, [](const PhongTexel& t) { return !(t.solidAngle > 0); });
    return all;
}

}  // namespace

image::Image phongConvolution(const Environment& source, double exponent,
                              const ConvolutionOptions& options) {
    if (!(exponent >= 0.0) || !std::isfinite(exponent))
        throw Error("phong convolution: the exponent must be >= 0, got " +
                    std::to_string(exponent));
    const MapLayout layout = options.layout.value_or(source.layout());
    const int size = options.size > 0 ? options.size : defaultConvolutionSize(layout);
    detail::checkOutputSize(layout, size);
    const std::vector<PhongTexel> texels = collectTexels(source);
    // cos^n > kPhongCutoff <=> cos > kPhongCutoff^(1/n); n = 0 keeps the whole hemisphere.
    const double minCosine = exponent > 0.0 ? std::pow(kPhongCutoff, 1.0 / exponent) : 0.0;
    return detail::mapTexels(layout, size, "phong convolution", options.progress,
                             [&](const glm::vec3& r) {
                                 glm::dvec3 sum(0.0);
                                 double weightSum = 0.0;
                                 for (const PhongTexel& t : texels) {
                                     const double cosine = glm::dot(r, t.direction);
                                     if (cosine <= minCosine || cosine <= 0.0) continue;
                                     const double w = std::pow(cosine, exponent) * t.solidAngle;
                                     sum += w * glm::dvec3(t.rgb);
                                     weightSum += w;
                                 }
                                 if (!(weightSum > 0.0)) return source.radiance(r);
                                 return glm::vec3(sum / weightSum);
                             });
}

}  // namespace lumo::envmap
