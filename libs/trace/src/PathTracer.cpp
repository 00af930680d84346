#include "lumo/trace/PathTracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/trace/SurfaceShading.h"
#include "lumo/trace/VrmlLighting.h"

namespace lumo::trace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// Veach's power heuristic with beta = 2 for the strategy of density a against b.
double powerHeuristic(double a, double b) {
    const double a2 = a * a, b2 = b * b;
    return a2 + b2 > 0 ? a2 / (a2 + b2) : 0.0;
}

double maxComponent(glm::dvec3 c) {
    return std::max({c.x, c.y, c.z});
}

}  // namespace

PathIntegrator::PathIntegrator(const EmbreeScene& scene, const Camera& camera, PathOptions options)
    : scene_(scene),
      renderScene_(scene.renderScene()),
      eye_(eyeSpace(camera)),
      options_(options),
      headlights_(headlightIndices(renderScene_)) {
    if (renderScene_.environment)
        environment_ = std::make_unique<EnvironmentSampler>(*renderScene_.environment);
}

glm::dvec3 PathIntegrator::directLight(const scene::Shape& shape, glm::dvec3 p, glm::dvec3 wo,
                                       const PhongBsdf& bsdf, glm::dvec3 origin, double offset,
                                       const SampleRandom& random, std::uint32_t dimension) const {
    glm::dvec3 sum(0.0);
    auto visible = [&](glm::dvec3 toLight, double distance) {
        if (!options_.shadows) return true;
        const double tMax = std::isfinite(distance) ? distance - offset : kInf;
        return !scene_.occluded(Ray{origin, toLight}, 0.0, tMax);
    };
    forEachShapeLight(shape, headlights_, [&](std::uint32_t index) {
        const scene::Light& light = renderScene_.lights[index];
        const std::optional<LightGeometry> g = lightGeometry(light, p);
        if (!g || g->attenuation * g->spot <= 0) return;
        const glm::dvec3 f = bsdf.eval(wo, g->toLight);
        if (maxComponent(f) <= 0) return;
        const double cosTheta = glm::dot(bsdf.normal(), g->toLight);
        if (!visible(g->toLight, g->distance)) return;
        const glm::dvec3 irradiance =
            kPi * double(light.intensity) * g->attenuation * g->spot * glm::dvec3(light.color);
        sum += f * cosTheta * irradiance;
    });
    if (environment_ && options_.strategy != EnvironmentStrategy::BsdfSamplingOnly) {
        const EnvironmentSampler::Sample s = environment_->sample(random.pair(dimension));
        if (s.pdf > 0) {
            const glm::dvec3 f = bsdf.eval(wo, s.direction);
            if (maxComponent(f) > 0 && visible(s.direction, kInf)) {
                const double weight = options_.strategy == EnvironmentStrategy::Mis
                                          ? powerHeuristic(s.pdf, bsdf.pdf(wo, s.direction))
                                          : 1.0;
                sum += f * glm::dot(bsdf.normal(), s.direction) * s.radiance * (weight / s.pdf);
            }
        }
    }
    return sum;
}

glm::dvec3 PathIntegrator::radiance(const CameraRay& cameraRay, const SampleRandom& random) const {
    return radiance(cameraRay, scene_.intersect(cameraRay.ray, cameraRay.tMin, cameraRay.tMax),
                    random);
}

glm::dvec3 PathIntegrator::radiance(const CameraRay& cameraRay,
                                    const std::optional<TraceHit>& firstHit,
                                    const SampleRandom& random) const {
    glm::dvec3 result(0.0), throughput(1.0);
    Ray ray = cameraRay.ray;
    double tMin = cameraRay.tMin, tMax = cameraRay.tMax;
    double bsdfPdf = 0;  // density of the BSDF sample that made `ray` (0: the camera ray)
    std::optional<TraceHit> later;
    for (int vertex = 0;; ++vertex) {
        if (vertex > 0) later = scene_.intersect(ray, tMin, tMax);
        const std::optional<TraceHit>& hit = vertex == 0 ? firstHit : later;
        if (!hit) {
            const glm::dvec3 d = glm::normalize(ray.direction);
            double weight = 1;
            if (vertex > 0 && environment_) {
                switch (options_.strategy) {
                    case EnvironmentStrategy::Mis:
                        weight = powerHeuristic(bsdfPdf, environment_->pdf(d));
                        break;
                    case EnvironmentStrategy::LightSamplingOnly:
                        weight = 0;
                        break;
                    case EnvironmentStrategy::BsdfSamplingOnly:
                        weight = 1;
                        break;
                }
            }
            if (weight > 0) result += throughput * weight * escapedRadiance(renderScene_, d);
            break;
        }
        const scene::Shape& shape = renderScene_.shapes[static_cast<std::size_t>(hit->shape)];
        const scene::Material material = hitMaterial(renderScene_, *hit);
        const SurfaceFrame frame = surfaceFrame(ray.direction, *hit);
        const glm::dvec3 wo = -frame.direction;
        const SurfaceColour colour = surfaceColour(renderScene_, *hit, material, frame, eye_);
        if (!material.lit) {
            result += throughput * colour.colour;
            break;
        }
        // Emitters have no next-event estimation: every path that finds one counts in full.
        result += throughput * glm::dvec3(material.emissiveColor);
        if (vertex > options_.maxBounces) break;

        const PhongBsdf bsdf(diffuseAlbedo(material, colour), glm::dvec3(material.specularColor),
                             double(material.shininess) * 128, frame.normal, frame.geometricNormal);
        const glm::dvec3 p = hit->position;
        const double offset = options_.rayOffset * std::max(1.0, glm::length(p));
        const glm::dvec3 origin = p + offset * frame.geometricNormal;
        const std::uint32_t dimension =
            kFirstIntegratorDimension + static_cast<std::uint32_t>(vertex) * kDimensionsPerVertex;
        result += throughput * directLight(shape, p, wo, bsdf, origin, offset, random, dimension);

        const PhongBsdf::Sample s =
            bsdf.sample(wo, random(dimension + 2), random.pair(dimension + 3));
        if (!(s.pdf > 0)) break;
        throughput *= s.weight;
        if (vertex + 1 >= options_.rouletteDepth) {
            // Survive with probability q = min(1, max throughput), reweighted by 1 / q.
            const double q = std::min(1.0, maxComponent(throughput));
            if (random(dimension + 5) >= q) break;
            throughput /= q;
        }
        if (maxComponent(throughput) <= 0) break;
        ray = Ray{origin, s.direction};
        tMin = 0;
        tMax = kInf;
        bsdfPdf = s.pdf;
    }
    return result;
}

}  // namespace lumo::trace
