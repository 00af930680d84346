#include "lumo/trace/EnvironmentSampler.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lumo::trace {
namespace {

double luminance(glm::vec3 c) {
    // Rec.709 luminance weights, by magnitude (the map may hold negative values).
    return std::abs(0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b);
}

std::vector<double> pixelWeights(const envmap::Environment& environment) {
    const image::Image& img = environment.image();
    const envmap::MapGeometry& geometry = environment.geometry();
    const int w = img.width(), h = img.height();
    const bool wrapX = environment.layout().projection == envmap::Projection::LatLong;
    std::vector<double> lum(static_cast<std::size_t>(w) * h);
    double mean = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            lum[static_cast<std::size_t>(y) * w + x] = luminance(img.rgb(x, y));
            mean += lum[static_cast<std::size_t>(y) * w + x];
        }
    }
    mean /= static_cast<double>(lum.size());
    std::vector<double> weights(lum.size(), 0.0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const double solidAngle = geometry.solidAngle(x, y);
            if (solidAngle <= 0) continue;
            double peak = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                const int yy = std::clamp(y + dy, 0, h - 1);
                for (int dx = -1; dx <= 1; ++dx) {
                    int xx = x + dx;
                    xx = wrapX ? (xx + w) % w : std::clamp(xx, 0, w - 1);
                    peak = std::max(peak, lum[static_cast<std::size_t>(yy) * w + xx]);
                }
            }
            weights[static_cast<std::size_t>(y) * w + x] = (peak + 0.01 * mean) * solidAngle;
        }
    }
    return weights;
}

}  // namespace

EnvironmentSampler::EnvironmentSampler(const envmap::Environment& environment)
    : environment_(environment),
      distribution_(pixelWeights(environment), environment.image().width(),
                    environment.image().height()) {}

EnvironmentSampler::Sample EnvironmentSampler::sample(glm::dvec2 u) const {
    const Distribution2D::Sample s = distribution_.sample(u);
    const envmap::MapGeometry& geometry = environment_.geometry();
    const glm::dvec2 pixel(s.uv.x * geometry.width(), s.uv.y * geometry.height());
    const std::optional<glm::dvec3> d = geometry.directionPrecise(pixel);
    Sample out;
    if (!d) return out;
    const double jacobian = geometry.pixelSolidAngleAt(*d);
    if (!(jacobian > 0)) return out;
    out.direction = *d;
    // pdf per unit area of [0,1)^2 -> per pixel -> per steradian.
    const double pixelCount = static_cast<double>(geometry.width()) * geometry.height();
    out.pdf = s.pdf / pixelCount / jacobian;
    out.radiance = glm::dvec3(environment_.radiance(glm::vec3(*d)));
    return out;
}

double EnvironmentSampler::pdf(glm::dvec3 direction) const {
    const envmap::MapGeometry& geometry = environment_.geometry();
    const double jacobian = geometry.pixelSolidAngleAt(direction);
    if (!(jacobian > 0)) return 0;
    const glm::ivec2 texel = geometry.texelOf(glm::vec3(direction));
    const glm::dvec2 uv((texel.x + 0.5) / geometry.width(), (texel.y + 0.5) / geometry.height());
    const double pixelCount = static_cast<double>(geometry.width()) * geometry.height();
    return distribution_.pdf(uv) / pixelCount / jacobian;
}

}  // namespace lumo::trace
