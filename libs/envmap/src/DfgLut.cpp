// The split-sum DFG table (Karis 2013) and an independent quadrature of it (Convolution.h).
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "ConvolutionSupport.h"
#include "lumo/core/Error.h"
#include "lumo/core/Parallel.h"
#include "lumo/core/Progress.h"
#include "lumo/envmap/Convolution.h"

namespace lumo::envmap {
namespace {

// Smith-Schlick G1 with Karis's IBL k = alpha / 2.
double smithG1(double cosine, double k) {
    return cosine / (cosine * (1.0 - k) + k);
}

// v in the x-z plane at n . v from the normal n = +Z.
glm::dvec3 viewVector(double nDotV) {
    return {std::sqrt(std::max(0.0, 1.0 - nDotV * nDotV)), 0.0, nDotV};
}

void checkDfgArguments(double nDotV, double roughness) {
    if (!(nDotV > 0.0 && nDotV <= 1.0) || !(roughness >= 0.0 && roughness <= 1.0))
        throw Error("dfg: expected n.v in (0, 1] and roughness in [0, 1], got " +
                    std::to_string(nDotV) + " and " + std::to_string(roughness));
}

}  // namespace

glm::dvec2 dfgSampled(double nDotV, double roughness, int samples) {
    checkDfgArguments(nDotV, roughness);
    if (samples < 1) throw Error("dfg: samples must be >= 1, got " + std::to_string(samples));
    const double alpha = roughness * roughness;
    const double k = alpha / 2.0;
    const glm::dvec3 n(0, 0, 1);
    const glm::dvec3 v = viewVector(nDotV);
    glm::dvec2 sum(0.0);
    for (int i = 0; i < samples; ++i) {
        const glm::dvec3 h = detail::sampleGgxHalfVector(
            detail::hammersley(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(samples)),
            alpha, n);
        const double vDotH = glm::dot(v, h);
        const glm::dvec3 l = 2.0 * vDotH * h - v;
        const double nDotL = l.z;
        if (nDotL <= 0.0 || vDotH <= 0.0) continue;
        const double nDotH = h.z;
        // f_spec (n.l) / pdf(l) with pdf(l) = D (n.h) / (4 v.h): the D cancels (Karis 2013).
        const double g = smithG1(nDotV, k) * smithG1(nDotL, k);
        const double gVis = g * vDotH / (nDotH * nDotV);
        const double fc = std::pow(1.0 - vDotH, 5.0);
        sum += glm::dvec2((1.0 - fc) * gVis, fc * gVis);
    }
    return sum / static_cast<double>(samples);
}

glm::dvec2 dfgQuadrature(double nDotV, double roughness, int steps) {
    checkDfgArguments(nDotV, roughness);
    if (steps < 1) throw Error("dfg: steps must be >= 1, got " + std::to_string(steps));
    const double alpha = roughness * roughness;
    const double k = alpha / 2.0;
    const glm::dvec3 v = viewVector(nDotV);
    const double dTheta = 0.5 * std::numbers::pi / steps;
    const double dPhi = std::numbers::pi / steps;
    glm::dvec2 sum(0.0);
    for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) * dTheta;
        const double nDotL = std::cos(theta);
        const double dOmega = std::sin(theta) * dTheta * dPhi;  // sr
        for (int j = 0; j < 2 * steps; ++j) {
            const double phi = (j + 0.5) * dPhi;
            const glm::dvec3 l(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                               nDotL);
            const glm::dvec3 h = glm::normalize(v + l);
            const double vDotH = glm::dot(v, h);
            // f_spec (n . l) = D G / (4 (n . v)), Cook-Torrance without F.
            const double f =
                detail::ggxD(h.z, alpha) * smithG1(nDotV, k) * smithG1(nDotL, k) / (4.0 * nDotV);
            const double fc = std::pow(1.0 - vDotH, 5.0);
            sum += glm::dvec2((1.0 - fc) * f, fc * f) * dOmega;
        }
    }
    return sum;
}

image::Image dfgLut(const DfgOptions& options) {
    if (options.size < 1 || options.size > 4096)
        throw Error("dfg: the table size must be in [1, 4096], got " +
                    std::to_string(options.size));
    if (options.samples < 1)
        throw Error("dfg: samples must be >= 1, got " + std::to_string(options.samples));
    const int size = options.size;
    image::Image out(size, size, 3);
    std::unique_ptr<Progress> bar;
    if (options.progress)
        bar = std::make_unique<Progress>("dfg table", static_cast<std::uint64_t>(size) * size);
    parallelForRange(0, static_cast<std::int64_t>(size) * size, 16,
                     [&](std::int64_t begin, std::int64_t end) {
                         for (std::int64_t i = begin; i < end; ++i) {
                             const int x = static_cast<int>(i % size);
                             const int y = static_cast<int>(i / size);
                             const glm::dvec2 sb =
                                 dfgSampled((x + 0.5) / size, (y + 0.5) / size, options.samples);
                             out.setRgb(x, y, glm::vec3(sb.x, sb.y, 0.0));
                         }
                         if (bar) bar->advance(static_cast<std::uint64_t>(end - begin));
                     });
    if (bar) bar->finish();
    return out;
}

}  // namespace lumo::envmap
