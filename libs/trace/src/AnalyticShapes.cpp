#include "lumo/trace/AnalyticShapes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

namespace lumo::trace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Roots t0 <= t1 of a t^2 + 2 b t + c = 0 given disc = b^2 - a c >= 0 (half-b form), by the
// stable formula: the root that would cancel is taken from the product of the roots, c / a.
void stableRoots(double a, double b, double c, double disc, double& t0, double& t1) {
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    if (q == 0) {
        // b = 0 and disc = 0, so c = 0: a double root at 0.
        t0 = t1 = 0;
        return;
    }
    t0 = q / a;
    t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
}

// The slab |y| <= half along the line: [near, far] and the caps crossed there. False if missed.
bool slabY(const Ray& ray, double half, double& tNear, double& tFar, SurfacePart& nearPart,
           SurfacePart& farPart) {
    const double oy = ray.origin.y, dy = ray.direction.y;
    if (dy == 0) {
        if (std::abs(oy) > half) return false;
        tNear = -kInf;
        tFar = kInf;
        return true;
    }
    const double tBottom = (-half - oy) / dy, tTop = (half - oy) / dy;
    if (dy > 0) {
        tNear = tBottom, tFar = tTop, nearPart = SurfacePart::Bottom, farPart = SurfacePart::Top;
    } else {
        tNear = tTop, tFar = tBottom, nearPart = SurfacePart::Top, farPart = SurfacePart::Bottom;
    }
    return true;
}

glm::dvec3 capNormal(SurfacePart part) {
    return part == SurfacePart::Top ? glm::dvec3(0, 1, 0) : glm::dvec3(0, -1, 0);
}

double longitude(glm::dvec3 p) {
    // s = 0 at -Z, increasing counter-clockwise seen from +Y: -Z, -X, +Z, +X.
    double s = std::atan2(-p.x, -p.z) / (2 * std::numbers::pi);
    if (s < 0) s += 1;
    return s;
}

}  // namespace

namespace {

std::optional<PartInterval> sphereInterval(const Ray& ray, double radius) {
    const glm::dvec3 o = ray.origin, d = ray.direction;
    const double a = glm::dot(d, d);
    if (a == 0) return std::nullopt;
    const double b = glm::dot(o, d);
    const double c = glm::dot(o, o) - radius * radius;
    // Ray Tracing Gems ch. 7 eq. 10: b^2 - a c = a (r^2 - |o - (b / a) d|^2).
    const glm::dvec3 l = o - (b / a) * d;
    const double disc = a * (radius * radius - glm::dot(l, l));
    if (disc < 0) return std::nullopt;
    double t0, t1;
    stableRoots(a, b, c, disc, t0, t1);
    return PartInterval{{t0, SurfacePart::Side}, {t1, SurfacePart::Side}};
}

constexpr SurfacePart kLowFace[3] = {SurfacePart::Left, SurfacePart::Bottom, SurfacePart::Back};
constexpr SurfacePart kHighFace[3] = {SurfacePart::Right, SurfacePart::Top, SurfacePart::Front};

std::optional<PartInterval> boxInterval(const Ray& ray, glm::dvec3 size) {
    double tEnter = -kInf, tExit = kInf;
    int enterAxis = -1, exitAxis = -1;
    bool enterLow = true, exitLow = true;
    for (int i = 0; i < 3; ++i) {
        const double half = size[i] / 2, o = ray.origin[i], d = ray.direction[i];
        if (d == 0) {
            if (std::abs(o) > half) return std::nullopt;
            continue;
        }
        const double tLow = (-half - o) / d, tHigh = (half - o) / d;
        const bool lowFirst = d > 0;
        const double tNear = lowFirst ? tLow : tHigh, tFar = lowFirst ? tHigh : tLow;
        if (tNear > tEnter) tEnter = tNear, enterAxis = i, enterLow = lowFirst;
        if (tFar < tExit) tExit = tFar, exitAxis = i, exitLow = !lowFirst;
    }
    if (enterAxis < 0 || tEnter > tExit) return std::nullopt;
    return PartInterval{{tEnter, enterLow ? kLowFace[enterAxis] : kHighFace[enterAxis]},
                        {tExit, exitLow ? kLowFace[exitAxis] : kHighFace[exitAxis]}};
}

glm::dvec3 boxNormal(SurfacePart part) {
    glm::dvec3 n(0.0);
    for (int axis = 0; axis < 3; ++axis) {
        if (part == kLowFace[axis]) n[axis] = -1;
        if (part == kHighFace[axis]) n[axis] = 1;
    }
    return n;
}

std::optional<PartInterval> cylinderInterval(const Ray& ray, double radius, double height) {
    const glm::dvec3 o = ray.origin, d = ray.direction;
    // The infinite cylinder x^2 + z^2 <= r^2.
    double s0 = -kInf, s1 = kInf;
    const double a = d.x * d.x + d.z * d.z;
    const double b = o.x * d.x + o.z * d.z;
    const double c = o.x * o.x + o.z * o.z - radius * radius;
    if (a == 0) {
        if (c > 0) return std::nullopt;
    } else {
        const double lx = o.x - (b / a) * d.x, lz = o.z - (b / a) * d.z;
        const double disc = a * (radius * radius - (lx * lx + lz * lz));
        if (disc < 0) return std::nullopt;
        stableRoots(a, b, c, disc, s0, s1);
    }
    double y0, y1;
    SurfacePart p0 = SurfacePart::Bottom, p1 = SurfacePart::Top;
    if (!slabY(ray, height / 2, y0, y1, p0, p1)) return std::nullopt;
    const double tEnter = std::max(s0, y0), tExit = std::min(s1, y1);
    if (tEnter > tExit) return std::nullopt;
    return PartInterval{{tEnter, s0 > y0 ? SurfacePart::Side : p0},
                        {tExit, s1 < y1 ? SurfacePart::Side : p1}};
}

glm::dvec3 cylinderNormal(glm::dvec3 p, SurfacePart part) {
    return part == SurfacePart::Side ? glm::normalize(glm::dvec3(p.x, 0, p.z)) : capNormal(part);
}

std::optional<PartInterval> coneInterval(const Ray& ray, double bottomRadius, double height) {
    // With h' = height/2 - y (depth below the apex) and k = r / height, the solid is
    // x^2 + z^2 <= k^2 h'^2 with 0 <= h' <= height: Q(t) = A t^2 + 2 B t + C <= 0 on the slab.
    const double k = bottomRadius / height, k2 = k * k;
    const glm::dvec3 o = ray.origin, d = ray.direction;
    const double oh = height / 2 - o.y, dh = -d.y;
    const double A = d.x * d.x + d.z * d.z - k2 * dh * dh;
    const double B = o.x * d.x + o.z * d.z - k2 * oh * dh;
    const double C = o.x * o.x + o.z * o.z - k2 * oh * oh;

    double y0, y1;
    SurfacePart p0 = SurfacePart::Bottom, p1 = SurfacePart::Top;
    if (!slabY(ray, height / 2, y0, y1, p0, p1)) return std::nullopt;

    // The pieces of {Q <= 0}: an interval, two half lines, the whole line or nothing.
    struct Piece {
        double t0, t1;
    };
    Piece pieces[2];
    int count = 0;
    const double scale = d.x * d.x + d.z * d.z + k2 * dh * dh;
    if (std::abs(A) <= 1e-12 * scale) {
        // The line is parallel to a generator: Q is linear, 2 B t + C.
        if (B == 0) {
            if (C > 0) return std::nullopt;
            pieces[count++] = {-kInf, kInf};
        } else {
            const double t = -C / (2 * B);
            pieces[count++] = B > 0 ? Piece{-kInf, t} : Piece{t, kInf};
        }
    } else {
        const double disc = B * B - A * C;
        if (disc < 0) {
            if (A > 0) return std::nullopt;
            pieces[count++] = {-kInf, kInf};
        } else {
            double t0, t1;
            stableRoots(A, B, C, disc, t0, t1);
            if (A > 0) {
                pieces[count++] = {t0, t1};
            } else {
                pieces[count++] = {-kInf, t0};
                pieces[count++] = {t1, kInf};
            }
        }
    }
    // On the slab only the lower nappe remains; a piece in the upper nappe touches the slab at
    // the apex at most, so the longest overlap is the solid's interval.
    double best = -1, tEnter = 0, tExit = 0;
    bool enterSide = false, exitSide = false;
    for (int i = 0; i < count; ++i) {
        const double e = std::max(pieces[i].t0, y0), x = std::min(pieces[i].t1, y1);
        if (e > x || x - e <= best) continue;
        best = x - e;
        tEnter = e, tExit = x;
        enterSide = pieces[i].t0 > y0;
        exitSide = pieces[i].t1 < y1;
    }
    if (best < 0) return std::nullopt;
    // Crossing the apex plane (y = +height/2) happens only at the apex itself: part Side.
    auto slabPart = [](SurfacePart part) {
        return part == SurfacePart::Bottom ? part : SurfacePart::Side;
    };
    return PartInterval{{tEnter, enterSide ? SurfacePart::Side : slabPart(p0)},
                        {tExit, exitSide ? SurfacePart::Side : slabPart(p1)}};
}

glm::dvec3 coneNormal(glm::dvec3 p, SurfacePart part, double bottomRadius, double height) {
    if (part == SurfacePart::Bottom) return capNormal(part);
    const double k = bottomRadius / height, k2 = k * k;
    const glm::dvec3 n(p.x, k2 * (height / 2 - p.y), p.z);
    const double len = glm::length(n);
    return len > 0 ? n / len : glm::dvec3(0, 1, 0);  // the apex: along the axis
}

}  // namespace

AnalyticSolid AnalyticSolid::box(glm::dvec3 size) {
    return {AnalyticKind::Box, 1, 2, size};
}
AnalyticSolid AnalyticSolid::sphere(double radius) {
    return {AnalyticKind::Sphere, radius, 2, glm::dvec3(2.0 * radius)};
}
AnalyticSolid AnalyticSolid::cylinder(double radius, double height) {
    return {AnalyticKind::Cylinder, radius, height, {2.0 * radius, height, 2.0 * radius}};
}
AnalyticSolid AnalyticSolid::cone(double bottomRadius, double height) {
    return {
        AnalyticKind::Cone, bottomRadius, height, {2.0 * bottomRadius, height, 2.0 * bottomRadius}};
}

std::optional<PartInterval> AnalyticSolid::interval(const Ray& ray) const {
    switch (kind) {
        case AnalyticKind::Box:
            return boxInterval(ray, extent);
        case AnalyticKind::Sphere:
            return sphereInterval(ray, radius);
        case AnalyticKind::Cylinder:
            return cylinderInterval(ray, radius, height);
        case AnalyticKind::Cone:
            return coneInterval(ray, radius, height);
    }
    return std::nullopt;
}

glm::dvec3 AnalyticSolid::normal(glm::dvec3 p, SurfacePart part) const {
    switch (kind) {
        case AnalyticKind::Box:
            return boxNormal(part);
        case AnalyticKind::Sphere:
            return glm::normalize(p);
        case AnalyticKind::Cylinder:
            return cylinderNormal(p, part);
        case AnalyticKind::Cone:
            return coneNormal(p, part, radius, height);
    }
    return glm::dvec3(0, 1, 0);
}

std::optional<SolidInterval> AnalyticSolid::intervalWithNormals(const Ray& ray) const {
    const std::optional<PartInterval> i = interval(ray);
    if (!i) return std::nullopt;
    auto withNormal = [&](PartCrossing c) {
        return SurfaceCrossing{c.t, normal(ray.at(c.t), c.part), c.part};
    };
    return SolidInterval{withNormal(i->enter), withNormal(i->exit)};
}

std::optional<SolidInterval> intersectSphere(const Ray& ray, double radius) {
    return AnalyticSolid::sphere(radius).intervalWithNormals(ray);
}

std::optional<SolidInterval> intersectBox(const Ray& ray, glm::dvec3 size) {
    return AnalyticSolid::box(size).intervalWithNormals(ray);
}

std::optional<SolidInterval> intersectCylinder(const Ray& ray, double radius, double height) {
    return AnalyticSolid::cylinder(radius, height).intervalWithNormals(ray);
}

std::optional<SolidInterval> intersectCone(const Ray& ray, double bottomRadius, double height) {
    return AnalyticSolid::cone(bottomRadius, height).intervalWithNormals(ray);
}

bool PartMask::has(SurfacePart part) const {
    switch (part) {
        case SurfacePart::Side:
            return side;
        case SurfacePart::Top:
            return top;
        case SurfacePart::Bottom:
            return bottom;
        default:
            return true;
    }
}

namespace {

// The entry if it lies in (tMin, tMax) on a present part, else the exit if it does.
template <typename Interval>
auto firstOf(const Interval& interval, double tMin, double tMax, PartMask parts)
    -> std::optional<decltype(interval.enter)> {
    for (const auto* c : {&interval.enter, &interval.exit}) {
        if (c->t > tMin && c->t < tMax && parts.has(c->part)) return *c;
    }
    return std::nullopt;
}

}  // namespace

std::optional<SurfaceCrossing> firstCrossing(const SolidInterval& interval, double tMin,
                                             double tMax, PartMask parts) {
    return firstOf(interval, tMin, tMax, parts);
}

std::optional<PartCrossing> firstCrossing(const PartInterval& interval, double tMin, double tMax,
                                          PartMask parts) {
    return firstOf(interval, tMin, tMax, parts);
}

std::optional<PartCrossing> PlacedSolid::nearest(const Ray& worldRay, double tMin,
                                                 double tMax) const {
    const std::optional<PartInterval> i = solid.interval(transformRay(solidFromWorld, worldRay));
    if (!i) return std::nullopt;
    return firstCrossing(*i, tMin, tMax, parts);
}

PlacedSolid::Surface PlacedSolid::surfaceAt(const Ray& worldRay, PartCrossing crossing,
                                            bool texCoord) const {
    const glm::dvec3 p = transformRay(solidFromWorld, worldRay).at(crossing.t);
    return {glm::normalize(worldNormalFromSolid * solid.normal(p, crossing.part)),
            texCoord ? solid.texCoord(p, crossing.part) : glm::dvec2(0.0)};
}

glm::dvec2 analyticTexCoord(AnalyticKind kind, glm::dvec3 p, SurfacePart part, glm::dvec3 extent) {
    const double radius = extent.x / 2;
    if (kind == AnalyticKind::Box) {
        const glm::dvec3 q = p / extent + 0.5;  // [0, 1] across each face
        switch (part) {
            case SurfacePart::Front:
                return {q.x, q.y};
            case SurfacePart::Back:
                return {1 - q.x, q.y};
            case SurfacePart::Right:
                return {1 - q.z, q.y};
            case SurfacePart::Left:
                return {q.z, q.y};
            case SurfacePart::Top:
                return {q.x, 1 - q.z};
            default:
                return {q.x, q.z};  // Bottom
        }
    }
    if (kind == AnalyticKind::Sphere) {
        const double cosPolar = std::clamp(p.y / radius, -1.0, 1.0);
        return {longitude(p), 1 - std::acos(cosPolar) / std::numbers::pi};
    }
    if (part == SurfacePart::Top) return {(p.x / radius + 1) / 2, (-p.z / radius + 1) / 2};
    if (part == SurfacePart::Bottom) return {(p.x / radius + 1) / 2, (p.z / radius + 1) / 2};
    return {longitude(p), p.y / extent.y + 0.5};
}

}  // namespace lumo::trace
