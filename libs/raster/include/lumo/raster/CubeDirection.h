// The direction through a point (s, t) of a cube face, the inverse of the ray tracer's cubeFace
// (OpenGL's table, OpenGL 4.5 section 8.13: s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2,
// faces +X, -X, +Y, -Y, +Z, -Z), t = 0 at the face image's top row. Not normalised.
#pragma once

#include <glm/vec3.hpp>

namespace lumo::raster {

glm::vec3 cubeDirection(int face, float s, float t);

}  // namespace lumo::raster
