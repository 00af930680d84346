#include "lumo/envmap/AmbientCube.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace lumo::envmap {

AmbientCube ambientCube(const Environment& environment) {
    std::array<glm::dvec3, 6> sum{};
    std::array<double, 6> weight{};
    environment.forEachTexel([&](glm::vec3 d, float solidAngle, glm::vec3 rgb) {
        for (int axis = 0; axis < 3; ++axis) {
            const double c = d[axis];
            const int face = 2 * axis + (c < 0.0 ? 1 : 0);
            const double w = c * c * solidAngle;
            sum[face] += w * glm::dvec3(rgb);
            weight[face] += w;
        }
    });
    AmbientCube cube{};
    for (int f = 0; f < 6; ++f)
        cube[f] = weight[f] > 0.0 ? glm::vec3(sum[f] / weight[f]) : glm::vec3(0.0f);
    return cube;
}

glm::vec3 evalAmbientCube(const AmbientCube& cube, glm::vec3 n) {
    const glm::vec3 n2 = n * n;
    return n2.x * cube[n.x < 0.0f ? 1 : 0] + n2.y * cube[n.y < 0.0f ? 3 : 2] +
           n2.z * cube[n.z < 0.0f ? 5 : 4];
}

}  // namespace lumo::envmap
