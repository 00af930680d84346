#include "lumo/raster/ViewSetup.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "lumo/core/Check.h"

namespace lumo::raster {
namespace {

void extendTransformed(Bounds& bounds, const Bounds& object, const glm::mat4& worldFromObject) {
    if (object.empty()) return;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? object.upper.x : object.lower.x,
                          (corner & 2) ? object.upper.y : object.lower.y,
                          (corner & 4) ? object.upper.z : object.lower.z);
        bounds.extend(glm::vec3(worldFromObject * glm::vec4(p, 1.0f)));
    }
}

template <typename Points>
Bounds pointBounds(const Points& points) {
    Bounds b;
    for (const glm::vec3& p : points) b.extend(p);
    return b;
}

}  // namespace

void Bounds::extend(glm::vec3 p) {
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
}

Bounds sceneBounds(const scene::RenderScene& scene) {
    Bounds bounds;
    for (const scene::Shape& shape : scene.shapes) {
        if (shape.mesh >= 0 && static_cast<std::size_t>(shape.mesh) < scene.meshes.size())
            extendTransformed(bounds, pointBounds(scene.meshes[std::size_t(shape.mesh)].positions),
                              shape.worldFromObject);
        if (shape.lines >= 0 && static_cast<std::size_t>(shape.lines) < scene.lineSets.size())
            extendTransformed(bounds,
                              pointBounds(scene.lineSets[std::size_t(shape.lines)].positions),
                              shape.worldFromObject);
    }
    return bounds;
}

ViewSetup makeViewSetup(const scene::Camera& camera, int width, int height, const Bounds& bounds) {
    LUMO_CHECK(width > 0 && height > 0);
    ViewSetup view;
    view.width = width;
    view.height = height;
    view.position = camera.position;
    const glm::dmat3 worldFromCamera = scene::worldFromCameraRotation(camera);
    view.worldFromCamera = glm::mat3(worldFromCamera);
    const glm::dmat3 cameraFromWorld = glm::transpose(worldFromCamera);
    const glm::dvec3 position(camera.position);
    glm::dmat4 viewFromWorld(cameraFromWorld);
    viewFromWorld[3] = glm::dvec4(-(cameraFromWorld * position), 1.0);
    view.viewFromWorld = glm::mat4(viewFromWorld);

    const double smaller = std::min(width, height);
    const double unitsPerPixel =
        2 * std::tan(static_cast<double>(camera.fieldOfView) / 2) / smaller;
    view.unitsPerPixel = static_cast<float>(unitsPerPixel);
    const double nearDistance = camera.nearDistance > 0 ? camera.nearDistance : 0.125;
    double farDistance = camera.visibilityLimit;
    if (!(farDistance > 0)) {
        // The farthest corner's distance along the view axis, with a margin.
        double farthest = 0;
        if (!bounds.empty()) {
            const glm::dvec3 viewAxis = worldFromCamera * glm::dvec3(0, 0, -1);
            for (int corner = 0; corner < 8; ++corner) {
                const glm::dvec3 p((corner & 1) ? bounds.upper.x : bounds.lower.x,
                                   (corner & 2) ? bounds.upper.y : bounds.lower.y,
                                   (corner & 4) ? bounds.upper.z : bounds.lower.z);
                farthest = std::max(farthest, glm::dot(p - position, viewAxis));
            }
        }
        farDistance = farthest * 1.01 + 1e-3;
    }
    farDistance = std::max(farDistance, nearDistance * 2);
    view.nearDistance = static_cast<float>(nearDistance);
    view.farDistance = static_cast<float>(farDistance);
    const double right = nearDistance * unitsPerPixel * width / 2;
    const double top = nearDistance * unitsPerPixel * height / 2;
    const glm::dmat4 clipFromView =
        glm::frustum(-right, right, -top, top, nearDistance, farDistance);
    view.clipFromView = glm::mat4(clipFromView);
    view.clipFromWorld = glm::mat4(clipFromView * viewFromWorld);
    return view;
}

}  // namespace lumo::raster
