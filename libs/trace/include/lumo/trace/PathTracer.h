// The reference renderer: unbiased path tracing (Kajiya 1986) with next-event estimation to
// every VRML light and to the HDR environment, the environment's samples and the BSDF's combined
// by multiple importance sampling with the power heuristic (Veach & Guibas 1995, beta = 2),
// Russian roulette (Arvo & Kirk 1990) after `rouletteDepth` bounces.
//
// Radiometry of VRML lights in path mode (they are delta lights, reached only by next-event
// estimation): a light of colour C and intensity I, at attenuation_i and spot_i as VRML computes
// them (VrmlLighting.h lightGeometry), gives a surface facing it the irradiance
//   E_perp = pi I C attenuation_i spot_i        [W / m^2, per unit of the scene's radiance]
// and so E = E_perp cos(theta) at incidence theta. The factor pi makes a Lambertian plane of
// albedo a under a DirectionalLight at normal incidence show a E / pi = a I C: VRML's diffuse
// term (Whitted mode) and the path tracer's direct light agree on Lambertian surfaces. PointLight
// and SpotLight keep VRML's attenuation 1 / max(a0 + a1 d + a2 d^2, 1) in place of the inverse
// square law (attenuation 0 0 1 is the physical falloff) and their radius. Lights' ambient
// intensity is left out: indirect light replaces it. Light scoping (Shape.lights, headlights)
// is VRML's, as in Whitted mode.
//
// Surfaces: PhongBsdf.h (Lambert with diffuseColor, the texture or the vertex colour as in
// Whitted mode, plus the normalised Phong lobe of specularColor and shininess * 128);
// emissiveColor is emitted radiance (both sides), found by camera and BSDF rays only; an unlit
// Shape (Material.lit false) emits its colour and reflects nothing. Not modelled in path mode:
// transparency, the reflectivity and indexOfRefraction extensions, and fog (all opaque, unfogged).
// Rays that escape see the environment where one is set, else the Background; the Background is
// reached by BSDF sampling alone.
//
// Bounces: vertex 0 is the camera ray's hit. maxBounces = 0 is direct light only (emission,
// lights and the environment seen from vertex 0); maxBounces = k adds light that reflects off k
// more surfaces. Random dimensions per vertex: kDimensionsPerVertex from
// kFirstIntegratorDimension + vertex * kDimensionsPerVertex (CounterRandom.h).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "lumo/scene/RenderScene.h"
#include "lumo/trace/Camera.h"
#include "lumo/trace/CounterRandom.h"
#include "lumo/trace/EmbreeScene.h"
#include "lumo/trace/EnvironmentSampler.h"
#include "lumo/trace/PhongBsdf.h"
#include "lumo/trace/TexGen.h"

namespace lumo::trace {

// How the environment's light is gathered: both strategies with MIS (the default), or one of
// them alone (for tests: all three converge to the same image).
enum class EnvironmentStrategy { Mis, LightSamplingOnly, BsdfSamplingOnly };

struct PathOptions {
    int maxBounces = 5;
    int rouletteDepth = 3;  // vertices before Russian roulette may end a path
    bool shadows = true;    // false: lights and environment samples are never occluded
    EnvironmentStrategy strategy = EnvironmentStrategy::Mis;
    // As WhittedOptions::rayOffset: along the geometric normal, times max(1, |p|), world units.
    double rayOffset = 1e-4;
};

class PathIntegrator {
public:
    static constexpr std::uint32_t kDimensionsPerVertex = 6;

    PathIntegrator(const EmbreeScene& scene, const Camera& camera, PathOptions options = {});

    // Radiance along a camera ray, one path; linear RGB.
    glm::dvec3 radiance(const CameraRay& ray, const SampleRandom& random) const;
    // The same given firstHit, the camera ray's first hit as scene.intersect(ray.ray, ray.tMin,
    // ray.tMax) finds it (or the batch query; texture coordinates are read on textured Shapes
    // only).
    glm::dvec3 radiance(const CameraRay& ray, const std::optional<TraceHit>& firstHit,
                        const SampleRandom& random) const;

private:
    glm::dvec3 directLight(const scene::Shape& shape, glm::dvec3 p, glm::dvec3 wo,
                           const PhongBsdf& bsdf, glm::dvec3 origin, double offset,
                           const SampleRandom& random, std::uint32_t dimension) const;

    const EmbreeScene& scene_;
    const scene::RenderScene& renderScene_;
    EyeSpace eye_;
    PathOptions options_;
    std::vector<std::uint32_t> headlights_;
    std::unique_ptr<EnvironmentSampler> environment_;  // null without an environment
};

}  // namespace lumo::trace
