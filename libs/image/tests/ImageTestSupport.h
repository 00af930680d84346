// Helpers shared by the image codec tests: images full of values codecs get wrong, bit-exact
// comparison, and the text of the lumo::Error a decoder throws.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumo/core/Error.h"
#include "lumo/image/Image.h"
#include "lumo/image/ImageIO.h"

namespace lumo::test {

using image::Image;
using image::ReadOptions;

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Values a float format must keep bit for bit: signed zeros, NaN, infinities, denormals,
// extremes, the half range's edge.
inline const std::vector<float> kSpecialValues = {0.0f,
                                                  -0.0f,
                                                  1.0f,
                                                  -1.0f,
                                                  kNaN,
                                                  kInf,
                                                  -kInf,
                                                  std::numeric_limits<float>::denorm_min(),
                                                  -1e-40f,
                                                  1e-39f,
                                                  std::numeric_limits<float>::max(),
                                                  -std::numeric_limits<float>::max(),
                                                  std::numeric_limits<float>::min(),
                                                  65504.0f,
                                                  65520.0f,
                                                  1e20f,
                                                  -3.5f,
                                                  0.1f};

// Special values first, then random values over many magnitudes (deterministic).
inline Image makeTestImage(int width, int height, int channels, unsigned seed = 1) {
    Image image(width, height, channels);
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
    std::uniform_int_distribution<int> exponent(-30, 30);
    auto values = image.values();
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = i < kSpecialValues.size() ? kSpecialValues[i]
                                              : std::ldexp(mantissa(random), exponent(random));
    return image;
}

inline void expectBitExact(const Image& actual, const Image& expected) {
    ASSERT_EQ(actual.width(), expected.width());
    ASSERT_EQ(actual.height(), expected.height());
    ASSERT_EQ(actual.channels(), expected.channels());
    for (std::size_t i = 0; i < expected.valueCount(); ++i) {
        std::uint32_t a, e;
        std::memcpy(&a, actual.data() + i, 4);
        std::memcpy(&e, expected.data() + i, 4);
        ASSERT_EQ(a, e) << "value " << i << ": " << actual.data()[i] << " vs "
                        << expected.data()[i];
    }
}

// Expects `decode` to throw lumo::Error (not another exception) and returns its message.
template <typename Decode>
std::string decodeErrorOf(Decode decode, std::span<const std::uint8_t> bytes,
                          const std::string& name, const ReadOptions& options = {}) {
    try {
        decode(bytes, name, options);
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << name << ": not a lumo::Error: " << e.what();
        return {};
    }
    ADD_FAILURE() << name << ": decoded without error";
    return {};
}

}  // namespace lumo::test
