// An Environment's texels as the quadrature samples that SH projection and brute-force
// irradiance sum over (exact texel solid angles, DESIGN.md).
#pragma once

#include "lumo/envmap/Environment.h"
#include "lumo/envmap/SphericalHarmonics.h"

namespace lumo::envmap {

// The function reads `environment`, which must outlive it. Texels outside a disc map have
// solid angle 0 and are skipped by the consumers.
inline ShSampleFunction environmentSamples(const Environment& environment) {
    return [&environment](std::int64_t i) {
        const Texel t = environment.texel(i);
        return ShSample{t.direction, static_cast<double>(t.solidAngle), t.rgb};
    };
}

}  // namespace lumo::envmap
