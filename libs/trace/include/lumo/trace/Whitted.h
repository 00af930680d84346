// Whitted ray tracing (Whitted 1980) with VRML97's local lighting (VrmlLighting.h).
//
// At each hit: the local colour L_local by the VRML equation over the Shape's lights (one shadow
// ray per light unless disabled; occluders are opaque whatever their transparency), then
//   L = (1 - T) L_local + R L(reflected) + T L(refracted)
// with T = Material.transparency (times 1 - texture alpha), R = Material.reflectivity, mirror
// reflection about the shading normal and Snell refraction with indexOfRefraction (the outside
// is vacuum, index 1; total internal reflection sends the T share along the reflected ray).
// Rays that escape see RenderScene::environment (radiance(direction)) when set, else the
// Background. Recursion stops at maxDepth (depth 0 is the camera ray; no more secondary rays at
// maxDepth) and where a ray's weight falls below minWeight.
//
// Fog (VrmlLighting.h fogFactor) blends each hit's local colour by the length of the ray that
// reached it (the viewer distance for camera rays); the Background is not fogged.
// Surfaces are two-sided: the normal is turned toward the incoming ray. Unlit shapes
// (Material.lit false) show the texture, the vertex colour or white.
// Textures: Image2D at the hit's texture coordinates through Shape.textureTransform, times the
// exposure; an RGB(A) texture replaces diffuseColor, a 1-channel one multiplies it (VRML 4.14.4
// table). TexGen SphereMap: the eye-space reflection vector into the image (Blinn-Newell,
// OpenGL GL_SPHERE_MAP); TexGen CubeMap, or any CubeMap texture: the world reflection vector
// into its faces.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "lumo/scene/RenderScene.h"
#include "lumo/trace/Camera.h"
#include "lumo/trace/EmbreeScene.h"
#include "lumo/trace/Ray.h"
#include "lumo/trace/TexGen.h"

namespace lumo::trace {

struct WhittedOptions {
    int maxDepth = 5;
    bool shadows = true;
    double minWeight = 1e-4;
    // Secondary and shadow rays start this far along the geometric normal off the surface,
    // scaled by max(1, |p|) (world units): float Embree hits are good to about 1e-7 relative.
    double rayOffset = 1e-4;
};

class WhittedIntegrator {
public:
    // camera: for the eye space of sphere maps and the fog's viewer distance.
    WhittedIntegrator(const EmbreeScene& scene, const Camera& camera, WhittedOptions options = {});

    // Radiance along a ray, linear RGB.
    glm::vec3 radiance(const CameraRay& ray) const;
    // The same given firstHit, the camera ray's first hit as scene.intersect(ray.ray, ray.tMin,
    // ray.tMax) finds it (or the batch query; texture coordinates are read on textured Shapes
    // only).
    glm::vec3 radiance(const CameraRay& ray, const std::optional<TraceHit>& firstHit) const;
    glm::vec3 radiance(const Ray& ray, double tMin, double tMax, int depth, double weight) const;

private:
    glm::dvec3 escaped(glm::dvec3 direction) const;
    glm::dvec3 shade(const Ray& ray, const TraceHit& hit, int depth, double weight) const;

    const EmbreeScene& scene_;
    const scene::RenderScene& renderScene_;
    EyeSpace eye_;
    WhittedOptions options_;
    std::vector<std::uint32_t> headlights_;
};

}  // namespace lumo::trace
