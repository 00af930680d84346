// Exact ray intersection with VRML97's analytic solids in their own frame (ISO/IEC 14772-1: 6.7
// Box, 6.43 Sphere, 6.14 Cylinder, 6.17 Cone; centred at the origin, axis +Y).
//
// Every solid here is convex, so a line meets it in one interval (or not at all). Each function
// returns that interval over the whole line (t may be negative: the caller applies t-min and
// t-max), with the surface crossed at either end: its t, outward unit normal and part. Rays are
// not assumed unit length (Ray.h). The interval is of the closed solid: a shape with a part
// switched off (Cylinder top FALSE) is the same interval with that end's crossing dropped
// (firstCrossing), because a line crosses a convex surface exactly where it enters and leaves.
//
// Numerics: quadratics use the stable form q = -(b + sign(b) sqrt(disc)), t0 = q / a, t1 = c / q
// (Numerical Recipes 5.6) with the discriminant computed from the ray's distance to the axis or
// centre (Ray Tracing Gems, ch. 7, eq. 10), which keeps full precision for far origins.
// Tangent (grazing) rays: a discriminant of exactly 0 is a hit of zero length, enter.t == exit.t,
// reported as one crossing by firstCrossing; a discriminant below 0 is a miss.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lumo/trace/Ray.h"

namespace lumo::trace {

// The part of a solid's surface a crossing lies on. Sphere: Side. Cylinder and Cone: Side, Top
// (y = +height/2, Cylinder only), Bottom (y = -height/2). Box: its six faces.
enum class SurfacePart : std::uint8_t { Side, Top, Bottom, Left, Right, Front, Back };

struct SurfaceCrossing {
    double t = 0;
    glm::dvec3 normal{0.0};  // outward, unit, in the solid's frame
    SurfacePart part = SurfacePart::Side;
};

struct SolidInterval {
    SurfaceCrossing enter;  // enter.t <= exit.t
    SurfaceCrossing exit;
};

// A crossing before its normal is worked out: the normal follows from the point and the part
// (AnalyticSolid::normal), so a closest-hit query that meets many solids computes it once, for
// the crossing it keeps.
struct PartCrossing {
    double t = 0;
    SurfacePart part = SurfacePart::Side;
};

struct PartInterval {
    PartCrossing enter;  // enter.t <= exit.t
    PartCrossing exit;
};

std::optional<SolidInterval> intersectSphere(const Ray& ray, double radius);
// Box of edge lengths size, faces Left (-X), Right (+X), Bottom (-Y), Top (+Y), Back (-Z),
// Front (+Z). Slab method (Kay & Kajiya 1986); a direction component of 0 is handled exactly.
std::optional<SolidInterval> intersectBox(const Ray& ray, glm::dvec3 size);
// Cylinder about +Y, |y| <= height/2, caps Top and Bottom.
std::optional<SolidInterval> intersectCylinder(const Ray& ray, double radius, double height);
// Cone about +Y with apex at y = +height/2 and its base (Bottom) of bottomRadius at -height/2.
std::optional<SolidInterval> intersectCone(const Ray& ray, double bottomRadius, double height);

// Which parts are present (Cylinder and Cone side/top/bottom fields); others are always present.
struct PartMask {
    bool side = true, top = true, bottom = true;
    bool has(SurfacePart part) const;
};

// The nearest crossing of the interval with tMin < t < tMax on a present part, if any.
std::optional<SurfaceCrossing> firstCrossing(const SolidInterval& interval, double tMin,
                                             double tMax, PartMask parts = {});
std::optional<PartCrossing> firstCrossing(const PartInterval& interval, double tMin, double tMax,
                                          PartMask parts = {});

// VRML97 texture coordinates at a point p on a part (6.7, 6.14, 6.17, 6.43). extent is the
// solid's bounding box: Box size, Sphere (2r, 2r, 2r), Cylinder and Cone (2r, height, 2r).
// Sphere and sides: s = 0 at the back (-Z), increasing counter-clockwise seen from above (-Z,
// -X, +Z, +X); t = 1 - polar angle / pi on the sphere, (y + height/2) / height on sides. Caps:
// Top upright when tilted toward +Z (s = x, t = -z), Bottom upright when the top is tilted
// toward -Z (s = x, t = z), both mapped from [-r, r] to [0, 1]. Box: each face shows the whole
// image upright seen from outside with +Y up; Top seen from above with -Z up, Bottom from below
// with +Z up.
enum class AnalyticKind : std::uint8_t { Box, Sphere, Cylinder, Cone };
glm::dvec2 analyticTexCoord(AnalyticKind kind, glm::dvec3 p, SurfacePart part, glm::dvec3 extent);

// One solid of any kind with its dimensions: the intersect functions above, split in two so that
// a closest-hit query pays for normals and texture coordinates only at the hit it keeps.
// interval() is intersectSphere (Box, ...) without the normals; normal() and texCoord() give them
// at a point of a part, bit for bit what the intersect functions and analyticTexCoord return.
struct AnalyticSolid {
    AnalyticKind kind = AnalyticKind::Sphere;
    double radius = 1;       // Sphere, Cylinder; Cone: bottomRadius
    double height = 2;       // Cylinder, Cone
    glm::dvec3 extent{2.0};  // the bounding box size (Box: its size)

    static AnalyticSolid box(glm::dvec3 size);
    static AnalyticSolid sphere(double radius);
    static AnalyticSolid cylinder(double radius, double height);
    static AnalyticSolid cone(double bottomRadius, double height);

    std::optional<PartInterval> interval(const Ray& ray) const;
    // Outward unit normal at a point p on part (p from the ray that gave the crossing).
    glm::dvec3 normal(glm::dvec3 p, SurfacePart part) const;
    glm::dvec2 texCoord(glm::dvec3 p, SurfacePart part) const {
        return analyticTexCoord(kind, p, part, extent);
    }
    // interval() with the normals at both ends.
    std::optional<SolidInterval> intervalWithNormals(const Ray& ray) const;
};

// A solid placed in the world by an affine map, for closest-hit queries that meet many solids
// (EmbreeScene's user-geometry callbacks). nearest() is the nearest crossing's t and part on a
// present part (firstCrossing of interval()), with no normal or texture coordinates;
// surfaceAt() gives those for the one crossing kept. t is the same in both frames (Ray.h).
struct PlacedSolid {
    // The point and its attributes at a crossing: world-space outward unit normal.
    struct Surface {
        glm::dvec3 normal{0.0};
        glm::dvec2 texCoord{0.0};
    };

    AnalyticSolid solid;
    PartMask parts;
    glm::dmat4 solidFromWorld{1.0};
    // Maps solid-frame normals to world normals: a positive multiple of the inverse transpose of
    // worldFromSolid (the result is renormalised).
    glm::dmat3 worldNormalFromSolid{1.0};
    int solidIndex = -1;  // the leaf's index in RenderScene::solids (TraceHit::solid)

    std::optional<PartCrossing> nearest(const Ray& worldRay, double tMin, double tMax) const;
    // texCoord false: Surface::texCoord is left (0, 0), saving the texture mapping (an atan2).
    Surface surfaceAt(const Ray& worldRay, PartCrossing crossing, bool texCoord = true) const;
};

}  // namespace lumo::trace
