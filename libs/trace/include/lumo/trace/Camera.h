// The ray tracer's camera: a RenderScene::Camera (the bound Viewpoint, ISO/IEC 14772-1 6.53) over
// a width x height image, and the pixel sampling pattern.
//
// Film coordinates are in pixels: x right from the image's left edge, y down from its top edge;
// pixel (i, j) covers [i, i+1) x [j, j+1), its centre is (i + 0.5, j + 0.5).
// Perspective: fieldOfView spans the smaller image side (VRML: "the minimum of the width and
// height"), edge to edge: the rays through the midpoints of the two shorter-side edges are
// fieldOfView apart. Orthographic (X3D OrthoViewpoint's idea): parallel rays along the view,
// orthographicSize world units across the smaller side. The orientation is re-orthonormalised
// in double (Gram-Schmidt from the view axis): a float rotation is orthonormal to ~1e-7 only.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lumo/scene/RenderScene.h"
#include "lumo/trace/Ray.h"

namespace lumo::trace {

enum class Projection { Perspective, Orthographic };

struct CameraOptions {
    Projection projection = Projection::Perspective;
    double orthographicSize = 2.0;  // world units across the smaller image side
};

// A primary ray, its direction unit length, and the part of it inside the view volume: from the
// near plane (NavigationInfo avatarSize[0] / 2) to visibilityLimit (0: unbounded), both planes
// perpendicular to the view direction.
using CameraRay = RaySegment;

class Camera {
public:
    Camera(const scene::Camera& camera, int width, int height, CameraOptions options = {});

    CameraRay generateRay(glm::dvec2 film) const;

    glm::dvec3 position() const { return position_; }
    // Unit: the camera's -Z in world space.
    glm::dvec3 viewDirection() const { return worldFromCamera_ * glm::dvec3(0, 0, -1); }
    const glm::dmat3& worldFromCamera() const { return worldFromCamera_; }
    // The inverse rotation (eye space for sphere maps).
    glm::dmat3 cameraFromWorld() const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    glm::dvec3 position_;
    glm::dmat3 worldFromCamera_;
    int width_, height_;
    CameraOptions options_;
    double near_, far_;
    // Camera-space units per pixel on the z = -1 plane (perspective) or in world (orthographic).
    double unitsPerPixel_;
};

// The pixel filter, applied by sample placement so every sample weighs the same (importance
// sampling the filter, as pbrt-v4's FilterSampler does for these separable filters).
// Box: one pixel wide, samples uniform in the pixel. Tent: f(x) = 1 - |x| per axis, radius one
// pixel (support [-1, 1] about the pixel centre), samples warped by the tent's inverse CDF.
enum class PixelFilter { Box, Tent };

// Film position of sample `index` in [0, n^2) of pixel (x, y): strata on an n x n grid
// (n = samplesPerAxis), jittered by u in [0, 1)^2 inside its stratum, then placed by the filter.
glm::dvec2 pixelSample(int x, int y, int index, int samplesPerAxis, glm::dvec2 u,
                       PixelFilter filter);

}  // namespace lumo::trace
