// Scenes built in code for the trace tests: a big plane, Lambertian materials, lights in every
// Shape's scope, uniform and structured environments.
#pragma once

#include <cstdint>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/image/Image.h"
#include "lumo/scene/RenderScene.h"

namespace lumo::trace::test {

// The plane y = 0, 2 * halfSize across, facing +Y, with material 1.
inline scene::RenderScene planeScene(const scene::Material& material, float halfSize = 100) {
    scene::RenderScene rs;
    rs.materials.push_back(material);
    scene::TriangleMesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.texCoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    rs.meshes.push_back(m);
    scene::Shape plane;
    plane.mesh = 0;
    plane.material = 1;
    // Object z -> world y: rotate -90 degrees about X, then scale.
    plane.worldFromObject = glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(halfSize)),
                                        glm::radians(-90.0f), glm::vec3(1, 0, 0));
    rs.shapes.push_back(plane);
    return rs;
}

// Adds the light to the scene and to every Shape's scope.
inline void addLight(scene::RenderScene& rs, const scene::Light& light) {
    rs.lights.push_back(light);
    for (scene::Shape& s : rs.shapes)
        s.lights.push_back(static_cast<std::uint32_t>(rs.lights.size() - 1));
}

inline scene::Material lambertian(glm::vec3 diffuse, float ambient = 0) {
    scene::Material m;
    m.diffuseColor = diffuse;
    m.ambientIntensity = ambient;
    m.specularColor = glm::vec3(0.0f);
    return m;
}

// A Shape of an exact solid at `centre` with material index `material` (0: the default).
inline void addSolid(scene::RenderScene& rs, const scene::Solid& solid, glm::vec3 centre,
                     int material = 0) {
    rs.solids.push_back(solid);
    scene::Shape shape;
    shape.solid = static_cast<int>(rs.solids.size()) - 1;
    shape.material = material;
    shape.worldFromObject = glm::translate(glm::mat4(1.0f), centre);
    rs.shapes.push_back(shape);
}

inline void addSphere(scene::RenderScene& rs, glm::vec3 centre, float radius, int material = 0) {
    scene::Solid sphere;
    sphere.kind = scene::SolidKind::Sphere;
    sphere.radius = radius;
    addSolid(rs, sphere, centre, material);
}

inline void addBox(scene::RenderScene& rs, glm::vec3 centre, glm::vec3 size, int material = 0) {
    scene::Solid box;
    box.kind = scene::SolidKind::Box;
    box.boxSize = size;
    addSolid(rs, box, centre, material);
}

// The camera at `height` over the origin, looking straight down (-Y) with -Z up in the image.
inline scene::RenderScene lookingDown(scene::RenderScene rs, float height = 5) {
    rs.camera.position = {0, height, 0};
    rs.camera.orientation = glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    return rs;
}

// A width x width/2 lat-long environment of constant radiance.
inline std::shared_ptr<const envmap::Environment> uniformEnvironment(glm::vec3 radiance,
                                                                     int width = 16) {
    image::Image img(width, width / 2, 3);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) img.setRgb(x, y, radiance);
    return std::make_shared<const envmap::Environment>(std::move(img));
}

// A 32 x 16 lat-long sky: a blue-white gradient from the zenith down, a dim ground, and a small
// bright "sun" of 4 x 2 texels (radiance 40) above the horizon toward +X.
inline std::shared_ptr<const envmap::Environment> sunnyEnvironment() {
    image::Image img(32, 16, 3);
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 32; ++x) {
            const float t = static_cast<float>(y) / 15.0f;
            const glm::vec3 sky = glm::mix(glm::vec3(0.2f, 0.3f, 0.8f), glm::vec3(0.9f), t * 2);
            img.setRgb(x, y, y < 8 ? sky : glm::vec3(0.15f, 0.12f, 0.1f));
        }
    }
    for (int y = 4; y < 6; ++y)
        for (int x = 23; x < 27; ++x) img.setRgb(x, y, glm::vec3(40.0f, 38.0f, 30.0f));
    return std::make_shared<const envmap::Environment>(std::move(img));
}

}  // namespace lumo::trace::test
