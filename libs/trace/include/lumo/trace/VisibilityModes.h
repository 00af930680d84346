// The comparison modes of `lumo trace`, for checking the real-time renderer's screen-space and
// shadow-map approximations against exact visibility.
//
// Ambient occlusion (--mode ao --radius R): at the camera ray's hit, one cosine-weighted
// direction per sample about the shading normal (turned toward the viewer); the value is 1 when
// nothing lies within distance R along it, else 0. The pixel mean is then the cosine-weighted
// unoccluded fraction of the hemisphere within R,
//   AO = (1 / pi) INTEGRAL_hemisphere V_R(w) cos(theta) dw,
// the quantity SSAO estimates. Camera rays that hit nothing give 1.
//
// Shadow (--mode shadow): binary visibility of lights from the camera ray's hit, one shadow ray
// per light (the same ray and offset as Whitted mode's). `light` >= 0 picks one light (an index
// into RenderScene::lights, in the scene's order, headlight last); -1 (the default) takes every
// light that reaches the Shape (its scoped lights and the headlight): 1 when all are visible,
// else 0, and 1 for a Shape no light reaches. Visibility is geometric: a light counts as visible
// whatever its cone, radius or the angle to the surface, so the image shows exactly what a
// shadow map should. Camera rays that hit nothing give 1. Results are grey (R = G = B).
#pragma once

#include <optional>

#include "lumo/trace/Camera.h"
#include "lumo/trace/CounterRandom.h"
#include "lumo/trace/EmbreeScene.h"

namespace lumo::trace {

struct VisibilityOptions {
    double aoRadius = 1.0;  // world units
    int light = -1;         // shadow mode: one light, or -1 for all that reach the Shape
    double rayOffset = 1e-4;
};

// Throws lumo::Error when aoRadius is not positive or `light` is out of range.
void checkVisibilityOptions(const scene::RenderScene& scene, const VisibilityOptions& options);

double ambientOcclusion(const EmbreeScene& scene, const CameraRay& ray,
                        const VisibilityOptions& options, const SampleRandom& random);
double shadowVisibility(const EmbreeScene& scene, const CameraRay& ray,
                        const VisibilityOptions& options);
// The same given firstHit, the camera ray's first hit as scene.intersect(ray.ray, ray.tMin,
// ray.tMax) finds it (or the batch query; texture coordinates are not read).
double ambientOcclusion(const EmbreeScene& scene, const CameraRay& ray,
                        const std::optional<TraceHit>& firstHit, const VisibilityOptions& options,
                        const SampleRandom& random);
double shadowVisibility(const EmbreeScene& scene, const CameraRay& ray,
                        const std::optional<TraceHit>& firstHit, const VisibilityOptions& options);

}  // namespace lumo::trace
