#include "lumo/trace/Camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "lumo/core/Check.h"

namespace lumo::trace {
namespace {

// Inverse CDF of the tent 1 - |x| on [-1, 1] for u in [0, 1).
double sampleTent(double u) {
    return u < 0.5 ? std::sqrt(2 * u) - 1 : 1 - std::sqrt(2 - 2 * u);
}

}  // namespace

Camera::Camera(const scene::Camera& camera, int width, int height, CameraOptions options)
    : position_(camera.position),
      worldFromCamera_(scene::worldFromCameraRotation(camera)),
      width_(width),
      height_(height),
      options_(options),
      near_(camera.nearDistance),
      far_(camera.visibilityLimit > 0 ? camera.visibilityLimit
                                      : std::numeric_limits<double>::infinity()) {
    LUMO_CHECK(width > 0 && height > 0);
    const double smaller = std::min(width, height);
    unitsPerPixel_ = options.projection == Projection::Perspective
                         ? 2 * std::tan(static_cast<double>(camera.fieldOfView) / 2) / smaller
                         : options.orthographicSize / smaller;
}

glm::dmat3 Camera::cameraFromWorld() const {
    return glm::inverse(worldFromCamera_);
}

CameraRay Camera::generateRay(glm::dvec2 film) const {
    const double x = (film.x - width_ / 2.0) * unitsPerPixel_;
    const double y = (height_ / 2.0 - film.y) * unitsPerPixel_;
    CameraRay out;
    if (options_.projection == Projection::Perspective) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(x, y, -1));
        out.ray = Ray{position_, glm::normalize(worldFromCamera_ * d)};
        const double cosView = -d.z;  // distance to a plane z = -D is D / cosView
        out.tMin = near_ / cosView;
        out.tMax = far_ / cosView;
    } else {
        out.ray = Ray{position_ + worldFromCamera_ * glm::dvec3(x, y, 0), viewDirection()};
        out.tMin = near_;
        out.tMax = far_;
    }
    return out;
}

glm::dvec2 pixelSample(int x, int y, int index, int samplesPerAxis, glm::dvec2 u,
                       PixelFilter filter) {
    LUMO_CHECK(samplesPerAxis > 0 && index >= 0 && index < samplesPerAxis * samplesPerAxis);
    const double n = samplesPerAxis;
    const glm::dvec2 stratum((index % samplesPerAxis + u.x) / n,
                             (index / samplesPerAxis + u.y) / n);
    const glm::dvec2 offset = filter == PixelFilter::Box ? stratum
                                                         : glm::dvec2(0.5 + sampleTent(stratum.x),
                                                                      0.5 + sampleTent(stratum.y));
    return glm::dvec2(x, y) + offset;
}

}  // namespace lumo::trace
