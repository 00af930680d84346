// Shared by the convolutions (Convolution.h): the per-texel output loop and GGX sampling.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lumo/envmap/Projection.h"
#include "lumo/image/Image.h"

namespace lumo::envmap::detail {

// An RGB map of `layout` at `size` (mapImageSize) whose texel with centre direction d holds
// fn(d); pixels without a direction are 0. Runs over texels in parallel with a progress bar
// named `label` when `progress`. Sets the OpenEXR envmap attribute as resample() does.
image::Image mapTexels(const MapLayout& layout, int size, const char* label, bool progress,
                       const std::function<glm::vec3(const glm::vec3&)>& fn);

// Throws lumo::Error unless 0 < size and the image is within image::kMaxPixels.
void checkOutputSize(const MapLayout& layout, int size);

// Hammersley point i of n in [0, 1)^2: (i / n, radical inverse base 2 of i).
glm::dvec2 hammersley(std::uint32_t i, std::uint32_t n);

// GGX normal distribution D(h) = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2), a = alpha (sr^-1).
double ggxD(double nDotH, double alpha);

// The half vector of Hammersley point u sampled from D(h) (n . h) about the unit normal n
// (Karis 2013, ImportanceSampleGGX): cos theta = sqrt((1 - u1) / (1 + (a^2 - 1) u1)),
// phi = 2 pi u0. Returns a unit vector in the frame of n.
glm::dvec3 sampleGgxHalfVector(glm::dvec2 u, double alpha, const glm::dvec3& n);

}  // namespace lumo::envmap::detail
