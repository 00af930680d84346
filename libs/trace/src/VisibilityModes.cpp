#include "lumo/trace/VisibilityModes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "lumo/core/Error.h"
#include "lumo/trace/PhongBsdf.h"
#include "lumo/trace/SurfaceShading.h"
#include "lumo/trace/VrmlLighting.h"

namespace lumo::trace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double offsetAt(const VisibilityOptions& options, glm::dvec3 p) {
    return options.rayOffset * std::max(1.0, glm::length(p));
}

}  // namespace

void checkVisibilityOptions(const scene::RenderScene& scene, const VisibilityOptions& options) {
    if (!(options.aoRadius > 0))
        throw Error("trace: --radius must be > 0, got " + std::to_string(options.aoRadius));
    if (options.light < -1 || options.light >= static_cast<int>(scene.lights.size()))
        throw Error("trace: --light must be -1 or a light index below " +
                    std::to_string(scene.lights.size()) + ", got " + std::to_string(options.light));
}

double ambientOcclusion(const EmbreeScene& scene, const CameraRay& ray,
                        const VisibilityOptions& options, const SampleRandom& random) {
    return ambientOcclusion(scene, ray, scene.intersect(ray.ray, ray.tMin, ray.tMax), options,
                            random);
}

double ambientOcclusion(const EmbreeScene& scene, const CameraRay& ray,
                        const std::optional<TraceHit>& hit, const VisibilityOptions& options,
                        const SampleRandom& random) {
    if (!hit) return 1;
    const SurfaceFrame frame = surfaceFrame(ray.ray.direction, *hit);
    const glm::dvec3 d = cosineHemisphere(frame.normal, random.pair(kFirstIntegratorDimension));
    if (glm::dot(d, frame.geometricNormal) <= 0) return 0;  // into the surface itself
    const double offset = offsetAt(options, hit->position);
    const Ray probe{hit->position + offset * frame.geometricNormal, d};
    return scene.occluded(probe, 0.0, options.aoRadius) ? 0 : 1;
}

double shadowVisibility(const EmbreeScene& scene, const CameraRay& ray,
                        const VisibilityOptions& options) {
    return shadowVisibility(scene, ray, scene.intersect(ray.ray, ray.tMin, ray.tMax), options);
}

double shadowVisibility(const EmbreeScene& scene, const CameraRay& ray,
                        const std::optional<TraceHit>& hit, const VisibilityOptions& options) {
    if (!hit) return 1;
    const scene::RenderScene& rs = scene.renderScene();
    const SurfaceFrame frame = surfaceFrame(ray.ray.direction, *hit);
    const glm::dvec3 p = hit->position;
    const double offset = offsetAt(options, p);
    auto visible = [&](std::uint32_t index) {
        const scene::Light& light = rs.lights[index];
        glm::dvec3 toLight;
        double distance = kInf;
        if (light.type == scene::LightType::Directional) {
            toLight = -glm::normalize(glm::dvec3(light.direction));
        } else {
            const glm::dvec3 offsetToLight = glm::dvec3(light.position) - p;
            distance = glm::length(offsetToLight);
            if (distance <= 0) return true;
            toLight = offsetToLight / distance;
        }
        const Ray shadow{p + offset * frame.geometricNormal, toLight};
        return !scene.occluded(shadow, 0.0, std::isfinite(distance) ? distance - offset : kInf);
    };
    if (options.light >= 0) return visible(static_cast<std::uint32_t>(options.light)) ? 1 : 0;
    bool all = true;
    forEachShapeLight(rs.shapes[static_cast<std::size_t>(hit->shape)], headlightIndices(rs),
                      [&](std::uint32_t index) { all = all && visible(index); });
    return all ? 1 : 0;
}

}  // namespace lumo::trace
