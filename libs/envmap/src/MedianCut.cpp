#include "lumo/envmap/MedianCut.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>
#include <utility>

#include "lumo/core/Error.h"
#include "lumo/envmap/Resample.h"

namespace lumo::envmap {
namespace {

// Summed-area table of texel energy, (W + 1) x (H + 1), S(x, y) = sum over [0, x) x [0, y).
class EnergyTable {
public:
    explicit EnergyTable(const Environment& env) : width_(env.image().width()) {
        const image::Image& image = env.image();
        const int h = image.height();
        sums_.assign(static_cast<std::size_t>(width_ + 1) * (h + 1), 0.0);
        for (int y = 0; y < h; ++y) {
            const double omega = env.geometry().solidAngle(0, y);
            double row = 0.0;
            for (int x = 0; x < width_; ++x) {
                row += std::max(0.0f, image::luminance(image.rgb(x, y))) * omega;
                at(x + 1, y + 1) = at(x + 1, y) + row;
            }
        }
    }
    double energy(int x0, int y0, int x1, int y1) const {
        return at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0);
    }

private:
    double& at(int x, int y) { return sums_[static_cast<std::size_t>(y) * (width_ + 1) + x]; }
    double at(int x, int y) const { return sums_[static_cast<std::size_t>(y) * (width_ + 1) + x]; }
    int width_;
    std::vector<double> sums_;
};

// The cut position in (lo, hi) whose lower part's energy is closest to half; the middle when
// the region has none. `below(s)` is the energy of [lo, s).
template <typename Below>
int medianCutPosition(int lo, int hi, double total, Below below) {
    if (!(total > 0.0)) return (lo + hi) / 2;
    int best = lo + 1;
    double bestError = std::abs(below(best) - 0.5 * total);
    for (int s = lo + 2; s < hi; ++s) {
        const double e = std::abs(below(s) - 0.5 * total);
        if (e < bestError) {
            best = s;
            bestError = e;
        }
        if (below(s) >= 0.5 * total) break;
    }
    return best;
}

// Cuts r (more than one texel) in two across its longer angular side at the energy median.
std::pair<MapRegion, MapRegion> cut(const EnergyTable& table, int height, const MapRegion& r) {
    const int w = r.x1 - r.x0;
    const int h = r.y1 - r.y0;
    // Angular extents: longitude span x cos(central latitude) against the latitude span.
    const double latitude = std::numbers::pi * (0.5 - 0.5 * (r.y0 + r.y1) / height);
    const double width = w * std::cos(latitude);  // W = 2H: every pixel spans pi / H both ways
    const bool cutColumns = h == 1 || (w > 1 && width >= static_cast<double>(h));
    const double total = table.energy(r.x0, r.y0, r.x1, r.y1);
    MapRegion a = r;
    MapRegion b = r;
    if (cutColumns) {
        a.x1 = b.x0 = medianCutPosition(r.x0, r.x1, total,
                                        [&](int x) { return table.energy(r.x0, r.y0, x, r.y1); });
    } else {
        a.y1 = b.y0 = medianCutPosition(r.y0, r.y1, total,
                                        [&](int y) { return table.energy(r.x0, r.y0, r.x1, y); });
    }
    return {a, b};
}

std::int64_t area(const MapRegion& r) {
    return std::int64_t{r.x1 - r.x0} * (r.y1 - r.y0);
}

void split(const EnergyTable& table, int height, const MapRegion& r, int rounds,
           std::vector<MapRegion>& out) {
    if (rounds == 0 || area(r) == 1) {
        out.push_back(r);
        return;
    }
    const auto [a, b] = cut(table, height, r);
    split(table, height, a, rounds - 1, out);
    split(table, height, b, rounds - 1, out);
}

DirectionalLight regionLight(const Environment& env, const MapRegion& r) {
    const MapGeometry& geometry = env.geometry();
    glm::dvec3 power(0.0);
    glm::dvec3 centroid(0.0);
    for (int y = r.y0; y < r.y1; ++y) {
        const double omega = geometry.solidAngle(0, y);
        for (int x = r.x0; x < r.x1; ++x) {
            const glm::dvec3 rgb(env.image().rgb(x, y));
            power += rgb * omega;
            const double energy =
                std::max(0.0, static_cast<double>(image::luminance(glm::vec3(rgb)))) * omega;
            if (energy > 0.0)
                centroid += energy * glm::dvec3(*geometry.direction({x + 0.5f, y + 0.5f}));
        }
    }
    DirectionalLight light;
    light.power = glm::vec3(power);
    const double length = glm::length(centroid);
    light.direction = length > 0.0
                          ? glm::vec3(centroid / length)
                          : *geometry.direction({0.5f * (r.x0 + r.x1), 0.5f * (r.y0 + r.y1)});
    return light;
}

}  // namespace

MedianCutResult medianCut(const Environment& latLong, int lightCount) {
    if (lightCount < 1 || lightCount > kMaxLights || (lightCount & (lightCount - 1)) != 0)
        throw Error("median cut: the light count must be a power of two from 1 to " +
                    std::to_string(kMaxLights) + ", got " + std::to_string(lightCount));
    if (latLong.layout().projection != Projection::LatLong)
        throw Error("median cut needs a lat-long map, got " + layoutName(latLong.layout()));
    const int rounds = std::countr_zero(static_cast<unsigned>(lightCount));
    const EnergyTable table(latLong);
    const int w = latLong.image().width();
    const int h = latLong.image().height();
    MedianCutResult result;
    split(table, h, MapRegion{0, 0, w, h}, rounds, result.regions);
    // Regions that reached one texel early left the count short: make it up by cutting the
    // largest regions once more.
    const std::size_t target = std::min<std::size_t>(lightCount, static_cast<std::size_t>(w) * h);
    while (result.regions.size() < target) {
        const auto largest = std::max_element(
            result.regions.begin(), result.regions.end(),
            [](const MapRegion& p, const MapRegion& q) { return area(p) < area(q); });
        const auto [a, b] = cut(table, h, *largest);
        *largest = a;
        result.regions.insert(largest + 1, b);
    }
    result.lights.reserve(result.regions.size());
    for (const MapRegion& r : result.regions) result.lights.push_back(regionLight(latLong, r));
    return result;
}

Environment latLongEnvironment(const Environment& environment) {
    if (environment.layout().projection == Projection::LatLong)
        return Environment(environment.image().clone(), environment.layout());
    ResampleOptions options;
    options.layout = MapLayout{Projection::LatLong};
    options.size = matchingSize(options.layout, environment.texelCount());
    options.progress = false;
    return Environment(resample(environment, options), options.layout);
}

}  // namespace lumo::envmap
