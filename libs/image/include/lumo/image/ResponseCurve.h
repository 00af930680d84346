// A camera response curve: for each channel and 8-bit code z, g(z) = ln(X), where X = E * dt
// is the exposure that produced z (Debevec & Malik 1997, eq. 2: g = ln f^-1). Curves are defined
// up to an additive constant; lumo fixes g(128) = 0 (so X(128) = 1).
//
// Text format (saveResponseCurve / loadResponseCurve), one curve per file:
//
//   # any comment lines
//   lumo-response-curve 1 CHANNELS
//   0 g_0(0) [g_1(0) g_2(0)]
//   1 g_0(1) ...
//   ...                           (256 lines, codes 0..255 in order)
//   255 g_0(255) ...
//
// Values are natural logarithms, written with enough digits to round-trip a float.
#pragma once

#include <array>
#include <filesystem>
#include <vector>

namespace lumo::image {

inline constexpr int kCodeCount = 256;

struct ResponseCurve {
    // logExposure[channel][z] = g(z); 1 or 3 channels.
    std::vector<std::array<float, kCodeCount>> logExposure;

    int channels() const { return static_cast<int>(logExposure.size()); }
};

// Debevec & Malik's hat weight (section 2.1): z for z <= 127, 255 - z above; zero at 0 and 255,
// where a pixel is clipped and says nothing about its exposure.
inline float hatWeight(int z) {
    return static_cast<float>(z <= 127 ? z : 255 - z);
}

// Writes atomically; throws lumo::Error when the file cannot be written.
void saveResponseCurve(const std::filesystem::path& path, const ResponseCurve& curve);
// Throws lumo::Error with file:line:column for a malformed file: a wrong header, a missing or
// out-of-order code, a value that is not a finite number. Monotonicity is not required.
ResponseCurve loadResponseCurve(const std::filesystem::path& path);

}  // namespace lumo::image
