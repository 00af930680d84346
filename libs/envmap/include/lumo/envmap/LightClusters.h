// Light extraction by clustering, in the spirit of LightGen (Cohen & Debevec 2001): an
// energy-weighted spherical k-means over the texels' unit directions.
//
// Each texel has weight w = max(0, luminance) x dOmega (Rec.709, exact solid angle) and is
// assigned to the centre c maximising dot(d, c) (the smallest angle). A centre is the
// normalised weighted mean direction of its texels (the weighted spherical k-means update,
// maximising sum w dot(d, c)). Initialisation: k-means++ (Arthur & Vassilvitskii 2007): the
// first centre drawn with probability proportional to w, each next one proportional to w D^2,
// D = 1 - dot(d, nearest centre), from a fixed-seed std::mt19937, so results are deterministic
// and independent of the thread count. Lloyd iterations stop when no texel changes cluster or
// after `iterations`. Cost O(texels x lights x iterations).
// Each cluster becomes one DirectionalLight: its centre and power = sum of RGB L dOmega over its
// texels (W m^-2); every texel (zero-energy ones too) belongs to one cluster, so the powers sum to
// the map's integral. Works on any projection (no resampling).
#pragma once

#include <cstdint>
#include <vector>

#include "lumo/envmap/DirectionalLights.h"
#include "lumo/envmap/Environment.h"

namespace lumo::envmap {

struct ClusterOptions {
    int lightCount = 16;     // 1..kMaxLights (MedianCut.h)
    int iterations = 50;     // Lloyd iterations at most, >= 1
    std::uint32_t seed = 1;  // k-means++ seed
};

// Throws lumo::Error for a count out of range: "light clustering: the light count must be from
// 1 to 65536, got 0". Gives fewer lights than asked only when fewer distinct texels carry energy
// or a cluster ends with no texels (it is dropped; it held no power).
std::vector<DirectionalLight> clusterLights(const Environment& environment,
                                            const ClusterOptions& options = {});

}  // namespace lumo::envmap
