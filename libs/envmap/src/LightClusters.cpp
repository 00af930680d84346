#include "lumo/envmap/LightClusters.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <random>
#include <string>

#include "lumo/core/Error.h"
#include "lumo/core/Parallel.h"
#include "lumo/envmap/MedianCut.h"

namespace lumo::envmap {
namespace {

constexpr std::int64_t kGrain = 4096;

struct Samples {
    std::vector<glm::vec3> direction;
    std::vector<double> weight;    // max(0, luminance) dOmega
    std::vector<glm::vec3> power;  // RGB L dOmega
};

Samples gather(const Environment& env) {
    Samples s;
    const std::int64_t n = env.texelCount();
    s.direction.resize(n);
    s.weight.resize(n);
    s.power.resize(n);
    parallelForRange(0, n, kGrain, [&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t i = begin; i < end; ++i) {
            const Texel t = env.texel(i);
            s.direction[i] = t.direction;
            s.weight[i] =
                std::max(0.0f, image::luminance(t.rgb)) * static_cast<double>(t.solidAngle);
            s.power[i] = t.rgb * t.solidAngle;
        }
    });
    return s;
}

// Index drawn with probability proportional to p[i]; -1 when they sum to 0.
std::int64_t draw(const std::vector<double>& p, std::mt19937& random) {
    double total = 0.0;
    for (double v : p) total += v;
    if (!(total > 0.0)) return -1;
    const double target = (random() + 0.5) / 4294967296.0 * total;
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        sum += p[i];
        if (p[i] > 0.0 && sum >= target) return static_cast<std::int64_t>(i);
    }
    for (std::size_t i = p.size(); i-- > 0;)
        if (p[i] > 0.0) return static_cast<std::int64_t>(i);
    return -1;
}

std::vector<glm::vec3> kMeansPlusPlus(const Samples& s, int count, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::vector<glm::vec3> centres;
    std::vector<double> p = s.weight;
    std::vector<double> distance(s.weight.size(), 2.0);  // 1 - cos to the nearest centre
    while (static_cast<int>(centres.size()) < count) {
        const std::int64_t pick = draw(p, random);
        if (pick < 0) break;
        const glm::vec3 c = s.direction[pick];
        centres.push_back(c);
        parallelForRange(0, static_cast<std::int64_t>(p.size()), kGrain,
                         [&](std::int64_t begin, std::int64_t end) {
                             for (std::int64_t i = begin; i < end; ++i) {
                                 const double d = std::max(0.0, 1.0 - glm::dot(s.direction[i], c));
                                 distance[i] = std::min(distance[i], d);
                                 p[i] = s.weight[i] * distance[i] * distance[i];
                             }
                         });
    }
    return centres;
}

int nearest(const std::vector<glm::vec3>& centres, glm::vec3 d) {
    int best = 0;
    float bestDot = -2.0f;
    for (std::size_t c = 0; c < centres.size(); ++c) {
        const float dot = glm::dot(centres[c], d);
        if (dot > bestDot) {
            bestDot = dot;
            best = static_cast<int>(c);
        }
    }
    return best;
}

}  // namespace

std::vector<DirectionalLight> clusterLights(const Environment& environment,
                                            const ClusterOptions& options) {
    if (options.lightCount < 1 || options.lightCount > kMaxLights)
        throw Error("light clustering: the light count must be from 1 to " +
                    std::to_string(kMaxLights) + ", got " + std::to_string(options.lightCount));
    const Samples s = gather(environment);
    const std::int64_t n = static_cast<std::int64_t>(s.weight.size());
    std::vector<glm::vec3> centres = kMeansPlusPlus(s, options.lightCount, options.seed);
    if (centres.empty()) centres.push_back(glm::vec3(0.0f, 1.0f, 0.0f));  // a black map
    const std::size_t k = centres.size();

    std::vector<int> cluster(n, -1);
    for (int iteration = 0; iteration < std::max(1, options.iterations); ++iteration) {
        std::vector<char> changedBlock((n + kGrain - 1) / kGrain, 0);
        parallelForRange(0, n, kGrain, [&](std::int64_t begin, std::int64_t end) {
            for (std::int64_t i = begin; i < end; ++i) {
                const int c = nearest(centres, s.direction[i]);
                if (c != cluster[i]) {
                    cluster[i] = c;
                    changedBlock[i / kGrain] = 1;
                }
            }
        });
        if (std::find(changedBlock.begin(), changedBlock.end(), 1) == changedBlock.end()) break;
        std::vector<glm::dvec3> sum(k, glm::dvec3(0.0));
        for (std::int64_t i = 0; i < n; ++i)
            sum[cluster[i]] += s.weight[i] * glm::dvec3(s.direction[i]);
        for (std::size_t c = 0; c < k; ++c) {
            const double length = glm::length(sum[c]);
            if (length > 0.0) centres[c] = glm::vec3(sum[c] / length);
        }
    }

    std::vector<glm::dvec3> power(k, glm::dvec3(0.0));
    std::vector<std::int64_t> members(k, 0);
    for (std::int64_t i = 0; i < n; ++i) {
        power[cluster[i]] += glm::dvec3(s.power[i]);
        ++members[cluster[i]];
    }
    std::vector<DirectionalLight> lights;
    for (std::size_t c = 0; c < k; ++c)
        if (members[c] > 0) lights.push_back({centres[c], glm::vec3(power[c])});
    return lights;
}

}  // namespace lumo::envmap
