#include "ConvolutionSupport.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "lumo/core/Error.h"
#include "lumo/core/Parallel.h"
#include "lumo/core/Progress.h"

namespace lumo::envmap::detail {

void checkOutputSize(const MapLayout& layout, int size) {
    if (size <= 0 || size > 65536)
        throw Error("convolution: output size must be in [1, 65536], got " + std::to_string(size));
    if (layout.projection == Projection::LatLong && size % 2 != 0)
        throw Error("convolution: a lat-long width must be even, got " + std::to_string(size));
    const glm::ivec2 wh = mapImageSize(layout, size);
    if (static_cast<std::int64_t>(wh.x) * wh.y > image::kMaxPixels)
        throw Error("convolution: output of " + std::to_string(wh.x) + "x" + std::to_string(wh.y) +
                    " pixels is larger than the limit of " + std::to_string(image::kMaxPixels));
}

image::Image mapTexels(const MapLayout& layout, int size, const char* label, bool progress,
                       const std::function<glm::vec3(const glm::vec3&)>& fn) {
    checkOutputSize(layout, size);
    const glm::ivec2 wh = mapImageSize(layout, size);
    const MapGeometry geometry(layout, wh.x, wh.y);
    image::Image out(wh.x, wh.y, 3);
    const std::int64_t count = static_cast<std::int64_t>(wh.x) * wh.y;
    std::unique_ptr<Progress> bar;
    if (progress) bar = std::make_unique<Progress>(label, static_cast<std::uint64_t>(count));
    parallelForRange(0, count, 16, [&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t i = begin; i < end; ++i) {
            const int x = static_cast<int>(i % wh.x);
            const int y = static_cast<int>(i / wh.x);
            const auto d = geometry.direction(glm::vec2(x + 0.5f, y + 0.5f));
            if (d) out.setRgb(x, y, fn(*d));
        }
        if (bar) bar->advance(static_cast<std::uint64_t>(end - begin));
    });
    if (bar) bar->finish();
    if (layout.projection == Projection::LatLong && layout.latLong == LatLongConvention::OpenExr)
        out.metadata().envmap = image::EnvmapKind::LatLong;
    else if (layout.projection == Projection::Cube && layout.cube == CubeLayout::ExrStack)
        out.metadata().envmap = image::EnvmapKind::Cube;
    return out;
}

glm::dvec2 hammersley(std::uint32_t i, std::uint32_t n) {
    std::uint32_t bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {static_cast<double>(i) / n, bits * 2.3283064365386963e-10};  // 2^-32
}

double ggxD(double nDotH, double alpha) {
    const double a2 = alpha * alpha;
    const double t = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (std::numbers::pi * t * t);
}

glm::dvec3 sampleGgxHalfVector(glm::dvec2 u, double alpha, const glm::dvec3& n) {
    const double a2 = alpha * alpha;
    const double phi = 2.0 * std::numbers::pi * u.x;
    const double cosTheta = std::sqrt((1.0 - u.y) / (1.0 + (a2 - 1.0) * u.y));
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    const glm::dvec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
    // An orthonormal frame about n (Karis's TangentX/TangentY).
    const glm::dvec3 up = std::abs(n.z) < 0.999 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    const glm::dvec3 tx = glm::normalize(glm::cross(up, n));
    const glm::dvec3 ty = glm::cross(n, tx);
    return glm::normalize(tx * h.x + ty * h.y + n * h.z);
}

}  // namespace lumo::envmap::detail
