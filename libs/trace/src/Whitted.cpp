#include "lumo/trace/Whitted.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/trace/SurfaceShading.h"
#include "lumo/trace/VrmlLighting.h"

namespace lumo::trace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

glm::dvec3 reflect(glm::dvec3 d, glm::dvec3 n) {
    return d - 2 * glm::dot(d, n) * n;
}

// Snell refraction of unit d through unit n (n against d), eta = n_from / n_to. False on total
// internal reflection.
bool refract(glm::dvec3 d, glm::dvec3 n, double eta, glm::dvec3& out) {
    const double cosI = -glm::dot(d, n);
    const double k = 1 - eta * eta * (1 - cosI * cosI);
    if (k < 0) return false;
    out = eta * d + (eta * cosI - std::sqrt(k)) * n;
    return true;
}

}  // namespace

WhittedIntegrator::WhittedIntegrator(const EmbreeScene& scene, const Camera& camera,
                                     WhittedOptions options)
    : scene_(scene),
      renderScene_(scene.renderScene()),
      eye_(eyeSpace(camera)),
      options_(options),
      headlights_(headlightIndices(renderScene_)) {}

glm::vec3 WhittedIntegrator::radiance(const CameraRay& ray) const {
    return radiance(ray.ray, ray.tMin, ray.tMax, 0, 1.0);
}

glm::vec3 WhittedIntegrator::radiance(const CameraRay& ray,
                                      const std::optional<TraceHit>& firstHit) const {
    if (!firstHit) return glm::vec3(escaped(ray.ray.direction));
    return glm::vec3(shade(ray.ray, *firstHit, 0, 1.0));
}

glm::vec3 WhittedIntegrator::radiance(const Ray& ray, double tMin, double tMax, int depth,
                                      double weight) const {
    const std::optional<TraceHit> hit = scene_.intersect(ray, tMin, tMax);
    if (!hit) return glm::vec3(escaped(ray.direction));
    return glm::vec3(shade(ray, *hit, depth, weight));
}

glm::dvec3 WhittedIntegrator::escaped(glm::dvec3 direction) const {
    return escapedRadiance(renderScene_, direction);
}

glm::dvec3 WhittedIntegrator::shade(const Ray& ray, const TraceHit& hit, int depth,
                                    double weight) const {
    const scene::Shape& shape = renderScene_.shapes[static_cast<std::size_t>(hit.shape)];
    const scene::Material material = hitMaterial(renderScene_, hit);
    const SurfaceFrame frame = surfaceFrame(ray.direction, hit);
    const glm::dvec3 d = frame.direction, ng = frame.geometricNormal, n = frame.normal;
    const bool backFace = frame.backFace;
    const glm::dvec3 v = -d;
    const glm::dvec3 reflected = reflect(d, n);

    // The surface's colours: texture or vertex colour replacing diffuseColor.
    SurfaceColours surface{glm::dvec3(material.diffuseColor), glm::dvec3(material.specularColor),
                           material.ambientIntensity, material.shininess};
    const SurfaceColour textured = surfaceColour(renderScene_, hit, material, frame, eye_);
    const bool coloured = textured.coloured;
    const glm::dvec3 colour = textured.colour;
    const double alpha = textured.alpha;

    const glm::dvec3 p = hit.position;
    const double offset = options_.rayOffset * std::max(1.0, glm::length(p));
    glm::dvec3 local(0.0);
    if (!material.lit) {
        local = colour;
    } else {
        if (coloured) surface.diffuse = colour;
        local = glm::dvec3(material.emissiveColor);
        auto addLight = [&](std::uint32_t index) {
            const scene::Light& light = renderScene_.lights[index];
            const std::optional<LightGeometry> g = lightGeometry(light, p);
            if (!g) return;
            bool shadowed = false;
            if (options_.shadows && glm::dot(n, g->toLight) > 0) {
                const Ray shadow{p + offset * ng, g->toLight};
                shadowed = scene_.occluded(
                    shadow, 0.0, std::isfinite(g->distance) ? g->distance - offset : kInf);
            }
            local += lightContribution(light, *g, surface, n, v, shadowed);
        };
        forEachShapeLight(shape, headlights_, addLight);
        const double f0 = fogFactor(renderScene_.fog, hit.t * glm::length(ray.direction));
        local = glm::dvec3(renderScene_.fog.color) * (1 - f0) + f0 * local;
    }

    const double transparency = std::clamp(1 - (1 - material.transparency) * alpha, 0.0, 1.0);
    double reflectivity = material.reflectivity;
    glm::dvec3 result = (1 - transparency) * local;
    if (depth >= options_.maxDepth) return result;

    double transmit = transparency;
    if (transmit > 0 && weight * transmit >= options_.minWeight) {
        // Entering when the ray meets the outward side; the outside is index 1.
        const double ior = material.indexOfRefraction > 0 ? material.indexOfRefraction : 1.0;
        const double eta = backFace ? ior : 1 / ior;
        glm::dvec3 t;
        if (refract(d, n, eta, t)) {
            const Ray next{p - offset * ng, glm::normalize(t)};
            result +=
                transmit * glm::dvec3(radiance(next, 0.0, kInf, depth + 1, weight * transmit));
        } else {
            reflectivity += transmit;  // total internal reflection
        }
    }
    if (reflectivity > 0 && weight * reflectivity >= options_.minWeight) {
        const Ray next{p + offset * ng, reflected};
        result +=
            reflectivity * glm::dvec3(radiance(next, 0.0, kInf, depth + 1, weight * reflectivity));
    }
    return result;
}

}  // namespace lumo::trace
