// Counter-based random numbers: every number is a hash of (seed, pixel, sample, dimension), so
// no state is shared between pixels, threads or tiles and an image is the same bit for bit for
// any thread count. Dimensions 0 and 1 of a sample place it in the pixel (Renderer.h); the
// integrators number theirs from kFirstIntegratorDimension.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

namespace lumo::trace {

// A uniform number in [0, 1) from the counter (seed, pixel, sample, dimension): SplitMix64's
// finaliser (Steele et al. 2014) over the key.
double counterRandom(std::uint64_t seed, std::uint64_t pixel, std::uint32_t sample,
                     std::uint32_t dimension);

inline constexpr std::uint32_t kFirstIntegratorDimension = 2;

// The numbers of one sample of one pixel.
struct SampleRandom {
    std::uint64_t seed = 0;
    std::uint64_t pixel = 0;
    std::uint32_t sample = 0;

    double operator()(std::uint32_t dimension) const {
        return counterRandom(seed, pixel, sample, dimension);
    }
    glm::dvec2 pair(std::uint32_t dimension) const {
        return {(*this)(dimension), (*this)(dimension + 1)};
    }
};

}  // namespace lumo::trace
