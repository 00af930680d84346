// ViewSetup: the camera matrices of one frame, from a RenderScene's Camera exactly as the ray
// tracer's Camera (libs/trace/include/lumo/trace/Camera.h) places its rays: the orientation
// re-orthonormalised keeping the view axis (-Z), fieldOfView spanning the smaller image side
// edge to edge, the near plane at camera.nearDistance (NavigationInfo avatarSize[0] / 2). The
// far plane is visibilityLimit when set (the ray tracer's tMax plane), else just beyond the
// farthest corner of the scene's bounds (the ray tracer's is unbounded; nothing lies beyond).
// Pixel (i, j) of a width x height image, counted from the top-left, has its centre on the ray
// tracer's film position (i + 0.5, j + 0.5).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "lumo/scene/RenderScene.h"

namespace lumo::raster {

// An axis-aligned box in world space; empty when lower > upper.
struct Bounds {
    glm::vec3 lower{1e30f};
    glm::vec3 upper{-1e30f};
    bool empty() const { return lower.x > upper.x; }
    void extend(glm::vec3 p);
};

// World bounds of every shape's mesh and line set (transformed corners of object bounds).
Bounds sceneBounds(const scene::RenderScene& scene);

struct ViewSetup {
    int width = 1;  // pixels
    int height = 1;
    glm::vec3 position{0.0f};  // world
    glm::mat3 worldFromCamera{1.0f};
    glm::mat4 viewFromWorld{1.0f};
    glm::mat4 clipFromView{1.0f};
    glm::mat4 clipFromWorld{1.0f};
    float nearDistance = 0.125f;  // world units along the view axis
    float farDistance = 1.0f;
    // Camera-space units per pixel on the plane z = -1 (Camera.h's unitsPerPixel).
    float unitsPerPixel = 1.0f;
};

// Throws nothing; width and height > 0 (LUMO_CHECK).
ViewSetup makeViewSetup(const scene::Camera& camera, int width, int height, const Bounds& bounds);

}  // namespace lumo::raster
