// Importance sampling of an HDR environment (envmap::Environment) by its radiance, for the path
// tracer's next-event estimation: a Distribution2D over the map's pixels, each weighted by its
// luminance times its exact solid angle (MapGeometry::solidAngle), so directions are drawn
// nearly in proportion to L(w) dw (pbrt-v4 ImageInfiniteLight; Pharr et al., 4th ed., 12.5.3).
//
// Sampling: a pixel from the distribution, a point uniform in it, its direction through the
// map's projection. The density per steradian is then
//   pdf(w) = P(pixel) / J(w),   J(w) = MapGeometry::pixelSolidAngleAt(w)
// (P the pixel's probability, J the solid angle per unit pixel area at w), and pdf(direction)
// returns the same value for any direction, so MIS weights agree with the samples.
// Support: Environment::radiance is bilinear, so a direction can see up to half a texel of a
// neighbour. Each pixel is weighted by the largest luminance in its 3 x 3 neighbourhood (rows
// wrap for lat-long maps), plus 1% of the map's mean luminance, so the density is positive
// wherever the looked-up radiance can be. Pixels that show no direction (outside a light probe's
// disc, empty cross tiles) have weight 0; samples that land outside a disc are returned with
// pdf 0 (the caller skips them).
#pragma once

#include <glm/vec3.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/trace/Distribution2D.h"

namespace lumo::trace {

class EnvironmentSampler {
public:
    // Keeps a reference: the environment must outlive the sampler.
    explicit EnvironmentSampler(const envmap::Environment& environment);

    struct Sample {
        glm::dvec3 direction{0.0};  // unit, world space
        glm::dvec3 radiance{0.0};   // Environment::radiance(direction)
        double pdf = 0;             // per steradian; 0: no sample
    };
    // u in [0, 1)^2.
    Sample sample(glm::dvec2 u) const;
    // Density per steradian of sample() producing the unit direction d.
    double pdf(glm::dvec3 direction) const;

    const Distribution2D& distribution() const { return distribution_; }

private:
    const envmap::Environment& environment_;
    Distribution2D distribution_;
};

}  // namespace lumo::trace
