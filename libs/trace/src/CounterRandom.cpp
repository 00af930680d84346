#include "lumo/trace/CounterRandom.h"

namespace lumo::trace {
namespace {

std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

}  // namespace

double counterRandom(std::uint64_t seed, std::uint64_t pixel, std::uint32_t sample,
                     std::uint32_t dimension) {
    std::uint64_t h = mix64(seed + 0x9E3779B97F4A7C15ull);
    h = mix64(h ^ (pixel + 0x9E3779B97F4A7C15ull));
    h = mix64(h ^ ((static_cast<std::uint64_t>(sample) << 32 | dimension) + 0x9E3779B97F4A7C15ull));
    return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace lumo::trace
