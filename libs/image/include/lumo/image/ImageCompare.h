// Image comparison: the error metrics behind `lumo compare A B` and every cross-check in lumo
// (GL against the ray tracer, our conversion against a third-party file, ...).
//
// A is the test image, B the reference. Both are linear, scene-referred (Image.h). Only RGB is
// compared: a Y image is replicated into RGB, alpha is ignored. Sums run over the compared pixels
// and their three channels, in double precision, in fixed row chunks added in order, so results
// are bit-identical whatever the thread count.
#pragma once

#include <cstddef>
#include <string>

#include <glm/vec3.hpp>

#include "lumo/image/Image.h"

namespace lumo::image {

struct CompareOptions {
    // Added to the reference in the relative metrics, in the images' units (squared for
    // relativeMse): (a-b)^2 / (b^2 + epsilon) and |a-b| / (|b| + epsilon). Must be > 0.
    float epsilon = 1e-2f;
    // Optional, the images' size; its first channel is read (a 1-channel image is expected).
    // Only pixels whose mask value is > 0.5 are compared.
    const Image* mask = nullptr;
    // Pixels fewer than this many pixels from any image edge are skipped. Must be >= 0.
    int ignoreBorder = 0;
};

// n = comparedPixels; sums and means run over the n pixels and their 3 channels (3n values),
// a = test value, b = reference value.
struct ImageDifference {
    // Pixels inside the mask and border where both images are finite in R, G and B.
    std::size_t comparedPixels = 0;
    // Pixels inside the mask and border skipped because either image has NaN or Inf there.
    std::size_t skippedNonFinite = 0;
    // sqrt(sum (a-b)^2 / 3n), in the images' units.
    double rmse = 0;
    // sum (a-b)^2 / (b^2 + epsilon) / 3n, unitless.
    double relativeMse = 0;
    // 10 log10(peak^2 / rmse^2) in dB, peak = the largest compared reference value (1 where that
    // is <= 0). +inf when rmse is 0; 0 when no pixel was compared.
    double psnr = 0;
    // max |a-b|, in the images' units.
    double maxAbsError = 0;
    // sum |a-b| / (|b| + epsilon) / 3n, unitless.
    double meanRelativeError = 0;
    // Pearson correlation of ln La and ln Lb (Rec.709 luminance) over the compared pixels where
    // both luminances are > 0. NaN when fewer than two such pixels or either log is constant.
    double logLuminanceCorrelation = 0;
    // exp(mean(ln La - ln Lb)) over the same pixels: the geometric-mean scale with a ~ scale * b.
    // 1 when there are no such pixels.
    double bestFitScale = 1;
    // relativeMse and rmse of a / bestFitScale against b, over all compared pixels: the error
    // left once a global exposure difference is taken out.
    double relativeMseScaled = 0;
    double rmseScaled = 0;
};

// Compares test image `a` against reference `b`. Throws lumo::Error when the sizes differ
// ("images differ in size: A is 4x3, B is 5x3"), the mask's size differs, or an option is out
// of range. With no compared pixels all error metrics are 0, psnr is 0 and the correlation NaN.
ImageDifference compareImages(const Image& a, const Image& b, const CompareOptions& options = {});

enum class HeatmapMetric {
    Relative,  // mean over RGB of |a-b| / (|b| + epsilon), unitless
    Absolute,  // mean over RGB of |a-b|, in the images' units
};

// The per-pixel error as a colour-mapped RGB image of the images' size, for looking at.
// Unlike every other Image in lumo its values are NOT linear radiance: they are display values in
// 0..1, already sRGB-encoded. Write it with an 8-bit writer that neither tone maps nor applies the
// sRGB curve again (quantise value * 255 directly).
// Colour map: viridis (dark blue-purple at 0 error, through teal and green, to yellow at
// maxError and above). maxError <= 0 picks the 99th percentile of the compared pixels' errors (the
// largest error if that is 0), so a few outliers do not wash the map out. Pixels where either
// image is NaN or Inf are magenta (1, 0, 1); pixels outside the mask or border are black.
// Throws lumo::Error as compareImages does.
Image errorHeatmap(const Image& a, const Image& b, HeatmapMetric metric, float maxError,
                   const CompareOptions& options = {});

// errorHeatmap's colour map at t in [0, 1] (clamped; NaN gives magenta): sRGB-encoded display
// values, from (68, 1, 84)/255 at 0 to (253, 231, 37)/255 at 1. For legends.
glm::vec3 heatmapColour(float t);

// One JSON object on one line; keys are the field names in snake_case (compared_pixels, rmse,
// relative_mse, psnr, ..., rmse_scaled); Inf and NaN are written as null. Numbers round-trip.
std::string toJson(const ImageDifference& difference);
// One "name  value" line per field, names in snake_case and values aligned, for humans.
std::string toText(const ImageDifference& difference);

}  // namespace lumo::image
