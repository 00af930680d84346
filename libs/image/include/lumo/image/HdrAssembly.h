// HDR assembly from a bracketed stack of 8-bit photographs: camera response recovery
// (Debevec & Malik 1997; Robertson, Borman & Stevenson 2003) and the weighted merge to radiance.
//
// Frames are raw 8-bit code values (CodeImage), not lumo's sRGB-decoded Images: the response
// curve is what maps codes to light. The merged Image is linear radiance up to one global scale
// (exposures are relative, ExposureList.h), in units of "exposure per unit of the stack's
// exposure values".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lumo/image/Image.h"
#include "lumo/image/ResponseCurve.h"

namespace lumo::image {

// An 8-bit image as stored in the file: 1 (grey) or 3 (RGB) channels, interleaved, rows top
// first. Alpha is dropped, grey+alpha becomes grey.
struct CodeImage {
    std::string name;  // for error messages
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<std::uint8_t> codes;

    std::uint8_t at(std::size_t pixel, int channel) const {
        return codes[pixel * static_cast<std::size_t>(channels) + channel];
    }
    std::size_t pixelCount() const { return static_cast<std::size_t>(width) * height; }
};

// Reads an 8-bit PNG, JPEG, BMP, GIF, PPM/PGM or TGA without any decoding curve (16-bit PNGs
// are reduced to 8 bits). Throws lumo::Error naming the file when it cannot be read or exceeds
// kMaxPixels.
CodeImage readCodeImage(const std::filesystem::path& path);

// Frames and their relative exposures (> 0), in any order.
struct ExposureStack {
    std::vector<CodeImage> frames;
    std::vector<double> exposures;
};

// Throws lumo::Error unless the stack has at least one frame, as many exposures as frames,
// every exposure > 0 and finite, and every frame the first frame's size and channel count:
//   "b.png: image is 4x3 with 3 channels, expected 8x6 with 3 channels like a.png".
void checkStack(const ExposureStack& stack);

struct DebevecOptions {
    // Smoothness weight lambda of eq. 3: each second-difference row of the system is
    // lambda * w(z) * (g(z-1) - 2 g(z) + g(z+1)), as in the paper's gsolve. > 0.
    float lambda = 10.0f;
    // Pixel locations sampled for the least-squares fit; N (P - 1) > 255 is needed
    // (Debevec & Malik, section 2.1), so with few frames use more.
    int samples = 100;
};

// Debevec & Malik 1997, eq. 3 and the paper's gsolve: per channel, the linear least-squares
// problem in g(0..255) and ln E_i over the sampled pixels i, with hat weights, second-difference
// smoothness and g(128) = 0, solved by Eigen's dense column-pivoting Householder QR.
// Samples are chosen deterministically: on a regular grid, the candidates whose code in the
// median-exposure frame is nearest each of `samples` evenly spaced levels, preferring flat
// neighbourhoods. Needs at least two distinct exposures. Throws lumo::Error on a bad stack.
ResponseCurve recoverResponseDebevec(const ExposureStack& stack,
                                     const DebevecOptions& options = {});

struct RobertsonOptions {
    int maxIterations = 30;
    // Stop when the curve's largest change in ln X between iterations is below this.
    float tolerance = 1e-4f;
    // Weight mu of a second-difference smoothness prior on ln I (rows weighted by hat(z)/128)
    // applied after each update (RobertsonResponse.cpp says why); 0 gives the paper's
    // unregularised iteration. >= 0.
    float smoothness = 1000.0f;
};

// Robertson, Borman & Stevenson 2003, eq. 7-9: alternately the maximum-likelihood radiance
// E_i = sum_j w_ij t_j I(Z_ij) / sum_j w_ij t_j^2 and the response I(m) = mean of t_j E_i over the
// observations with Z_ij = m, normalised to I(128) = 1; starts from a linear response. Uses the
// hat weight, and every pixel (at most 2^18, on a regular stride). Codes never observed are
// interpolated from their neighbours. Throws lumo::Error on a bad stack.
ResponseCurve recoverResponseRobertson(const ExposureStack& stack,
                                       const RobertsonOptions& options = {});

enum class MergeMethod {
    // Debevec & Malik eq. 6, ln E = sum w (g(Z) - ln dt) / sum w, with w(z) = hat(z) / g'(z)^2:
    // ln X read from code z has a variance of about g'(z)^2 times the code noise, so this is the
    // inverse-variance average (the SNR weighting of Mitsunaga & Nayar 1999). It keeps a camera's
    // black-level floor (Memorial's codes near 18, where g is steep) from biasing dark pixels.
    Debevec,
    // Eq. 6 exactly as printed: w(z) = hat(z).
    DebevecHat,
    // Robertson et al. eq. 8: E = sum w(Z) dt I(Z) / sum w(Z) dt^2, I = exp(g), hat weights.
    Robertson,
};

// Merges the stack with `curve` (as many channels as the frames). A pixel whose every exposure is
// clipped (sum of weights 0) takes its value from the shortest exposure when that is at the top
// code (255) and from the longest otherwise, so the result is always finite and > 0.
// Throws lumo::Error on a bad stack or a curve with the wrong channel count.
Image mergeExposures(const ExposureStack& stack, const ResponseCurve& curve,
                     MergeMethod method = MergeMethod::Debevec);

}  // namespace lumo::image
