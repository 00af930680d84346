// The ambient cube of Half-Life 2 (McTaggart 2004, "Half-Life 2 / Valve Source Shading"): six
// colours, one per axis direction, blended by the squared components of the normal.
//
// Definition used here, for axis n_i in +X, -X, +Y, -Y, +Z, -Z (face order, Projection.h):
//   C_i = sum_texels w_i(d) L(d) dOmega / sum_texels w_i(d) dOmega,  w_i(d) = max(0, n_i . d)^2,
// a weighted average of radiance (same unit as L; the continuous normaliser is
// integral of max(0, n . d)^2 dOmega = 2 pi / 3). Evaluation (McTaggart's shader):
//   A(n) = n.x^2 C_{+X or -X} + n.y^2 C_{+Y or -Y} + n.z^2 C_{+Z or -Z},
// picking the face by the sign of each component. Since sum n.c^2 = 1 for a unit n, a
// constant environment L = c gives C_i = c exactly and A(n) = c for every n.
#pragma once

#include <array>

#include <glm/vec3.hpp>

#include "lumo/envmap/Environment.h"

namespace lumo::envmap {

using AmbientCube = std::array<glm::vec3, 6>;  // +X, -X, +Y, -Y, +Z, -Z

AmbientCube ambientCube(const Environment& environment);
// A(n) for a unit normal n.
glm::vec3 evalAmbientCube(const AmbientCube& cube, glm::vec3 n);

}  // namespace lumo::envmap
