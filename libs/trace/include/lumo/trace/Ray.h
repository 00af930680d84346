// lumo::trace::Ray: a half line origin + t * direction. The direction need not be unit length:
// analytic shapes and CSG transform rays into their own frames without renormalising, so one t
// names the same point in every frame (t is in units of |direction|, world units when the
// direction is unit length). Double precision: the analytic intersections solve quadratics whose
// coefficients cancel badly in float for rays that start far from the shape.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace lumo::trace {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

// A ray and the open interval tMin < t < tMax of it that a query looks at.
struct RaySegment {
    Ray ray;
    double tMin = 0;
    double tMax = 0;
};

// The ray in another frame by an affine map: origin as a point, direction as a vector (not
// renormalised). The sums are grouped as GLM's mat4 * vec4, (c0 x + c1 y) + (c2 z + c3 w), so the
// result is GLM's to the bit, without its fourth row and the direction's zero translation.
inline Ray transformRay(const glm::dmat4& toFromFrom, const Ray& ray) {
    const glm::dvec3 c0(toFromFrom[0]), c1(toFromFrom[1]), c2(toFromFrom[2]), c3(toFromFrom[3]);
    const glm::dvec3 o = ray.origin, d = ray.direction;
    return Ray{(c0 * o.x + c1 * o.y) + (c2 * o.z + c3), (c0 * d.x + c1 * d.y) + c2 * d.z};
}

}  // namespace lumo::trace
