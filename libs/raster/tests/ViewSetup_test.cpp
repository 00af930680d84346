// ViewSetup against the ray tracer's Camera: the ray through a pixel centre, projected by the
// GL matrices, lands on that pixel's centre in window coordinates.
#include "lumo/raster/ViewSetup.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "lumo/trace/Camera.h"

namespace lumo::raster {
namespace {

TEST(ViewSetup, PixelCentresProjectWhereTheRayTracerShootsThem) {
    scene::Camera camera;
    camera.position = {1.0f, 2.0f, 8.0f};
    camera.orientation = glm::mat3(glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0.3f, 1.0f, 0.2f)));
    camera.fieldOfView = 0.9f;
    Bounds bounds;
    bounds.extend({-5, -5, -5});
    bounds.extend({5, 5, 5});
    for (auto [w, h] : {std::pair{96, 72}, std::pair{50, 120}}) {
        const ViewSetup view = makeViewSetup(camera, w, h, bounds);
        const trace::Camera rays(camera, w, h);
        for (auto [px, py] : {std::pair{0, 0}, std::pair{w - 1, h - 1}, std::pair{w / 3, h / 2}}) {
            const trace::CameraRay ray = rays.generateRay({px + 0.5, py + 0.5});
            const glm::dvec3 p = ray.ray.origin + 3.0 * ray.ray.direction;
            const glm::vec4 clip = view.clipFromWorld * glm::vec4(glm::vec3(p), 1.0f);
            const double wx = (clip.x / clip.w + 1) / 2 * w, wy = (clip.y / clip.w + 1) / 2 * h;
            EXPECT_NEAR(wx, px + 0.5, 1e-3) << w << "x" << h;
            EXPECT_NEAR(wy, h - (py + 0.5), 1e-3) << w << "x" << h;  // GL's rows run upward
        }
        EXPECT_FLOAT_EQ(view.nearDistance, camera.nearDistance);
    }
}

TEST(ViewSetup, FarPlaneIsVisibilityLimitOrJustBeyondTheBounds) {
    scene::Camera camera;  // at (0, 0, 10) looking along -Z
    Bounds bounds;
    bounds.extend({-1, -1, -1});
    bounds.extend({1, 1, 1});
    EXPECT_NEAR(makeViewSetup(camera, 8, 8, bounds).farDistance, 11 * 1.01 + 1e-3, 1e-4);
    camera.visibilityLimit = 7.5f;
    EXPECT_FLOAT_EQ(makeViewSetup(camera, 8, 8, bounds).farDistance, 7.5f);
}

}  // namespace
}  // namespace lumo::raster
