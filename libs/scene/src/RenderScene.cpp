#include "lumo/scene/RenderScene.h"

#include <glm/geometric.hpp>

namespace lumo::scene {

glm::dmat3 worldFromCameraRotation(const Camera& camera) {
    const glm::mat3& m = camera.orientation;
    const glm::dvec3 z = glm::normalize(glm::dvec3(m[2]));
    const glm::dvec3 x0(m[0]);
    const glm::dvec3 x = glm::normalize(x0 - glm::dot(x0, z) * z);
    return glm::dmat3(x, glm::cross(z, x), z);
}

SceneStatistics RenderScene::statistics() const {
    SceneStatistics stats;
    stats.shapes = shapes.size();
    for (const Shape& shape : shapes) {
        if (shape.mesh >= 0)
            stats.triangles += meshes[static_cast<std::size_t>(shape.mesh)].triangleCount();
    }
    for (const Light& light : lights) {
        if (!light.isHeadlight) ++stats.lights;
    }
    stats.textures = textures.size();
    return stats;
}

}  // namespace lumo::scene
