// HDR assembly on synthetic stacks: a known radiance image photographed through a known response
// with noise and quantisation must come back, and so must the response.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "lumo/core/Error.h"
#include "lumo/image/HdrAssembly.h"
#include "lumo/image/ImageCompare.h"

namespace lumo::image {
namespace {

// The camera: X = E t, code = 255 X^(1/2.2) + noise, rounded and clamped to [0, 255]: the noise
// comes before the clip, as in a sensor, so a pixel far above white reads 255 in every frame.
constexpr double kGamma = 2.2;
constexpr double kNoiseCodes = 0.5;  // standard deviation of the added noise, in codes

double trueExposure(int z) {
    return std::pow(z / 255.0, kGamma);
}

// True g(z) = ln X(z) - ln X(128) (g(128) = 0, ResponseCurve.h).
double trueLogExposure(int z) {
    return std::log(trueExposure(z) / trueExposure(128));
}

// Radiance log-uniform in [0.01, 4], blocks of 2x2 equal pixels, channels scaled differently.
Image makeRadiance(int width, int height, int channels) {
    Image radiance(width, height, channels);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int y = 0; y < height; y += 2)
        for (int x = 0; x < width; x += 2) {
            const double e = 0.01 * std::pow(400.0, uniform(random));
            for (int c = 0; c < channels; ++c)
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx)
                        radiance.at(x + dx, y + dy, c) = static_cast<float>(e * (1.0 - 0.2 * c));
        }
    return radiance;
}

ExposureStack photograph(const Image& radiance, const std::vector<double>& times) {
    std::mt19937 random(11);
    std::normal_distribution<double> noise(0.0, kNoiseCodes);
    ExposureStack stack;
    for (std::size_t j = 0; j < times.size(); ++j) {
        CodeImage frame;
        frame.name = "frame" + std::to_string(j) + ".png";
        frame.width = radiance.width();
        frame.height = radiance.height();
        frame.channels = radiance.channels();
        for (float e : radiance.values()) {
            const double x = e * times[j];
            const double code = 255.0 * std::pow(x, 1.0 / kGamma) + noise(random);
            frame.codes.push_back(
                static_cast<std::uint8_t>(std::clamp(std::round(code), 0.0, 255.0)));
        }
        stack.frames.push_back(std::move(frame));
        stack.exposures.push_back(times[j]);
    }
    return stack;
}

const std::vector<double> kTimes = {1.0 / 8, 1.0 / 4, 1.0 / 2, 1, 2, 4, 8, 16};

// Largest |X_recovered(z) / X_true(z) - 1| over z in [24, 250]: below 24 one code step is more
// than 9% of exposure and few samples land there; above 250 the clip at 255 biases the noise.
double curveError(const ResponseCurve& curve, int channel) {
    double worst = 0;
    for (int z = 24; z <= 250; ++z)
        worst = std::max(
            worst, std::abs(std::exp(curve.logExposure[channel][z] - trueLogExposure(z)) - 1.0));
    return worst;
}

// Radiance against the truth once the global scale is taken out: RMS relative error.
ImageDifference radianceError(const Image& merged, const Image& truth) {
    CompareOptions options;
    options.epsilon = 1e-12f;  // relative errors even for the darkest radiance, 0.01
    return compareImages(merged, truth, options);
}

TEST(HdrAssembly, DebevecRecoversResponseAndRadianceWithinTwoPercent) {
    const Image truth = makeRadiance(128, 96, 3);
    const ExposureStack stack = photograph(truth, kTimes);
    const ResponseCurve curve = recoverResponseDebevec(stack);
    ASSERT_EQ(curve.channels(), 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_LT(curveError(curve, c), 0.02) << "channel " << c;
        EXPECT_EQ(curve.logExposure[c][128], 0.0f);
    }
    const ImageDifference d = radianceError(mergeExposures(stack, curve), truth);
    EXPECT_EQ(d.comparedPixels, truth.pixelCount());
    EXPECT_LT(std::sqrt(d.relativeMseScaled), 0.02);
    // The curve's g(128) = 0 means X(128) = 1, where the true X(128) = (128/255)^2.2.
    EXPECT_NEAR(d.bestFitScale, 1.0 / trueExposure(128), 0.02 / trueExposure(128));
    EXPECT_GT(d.logLuminanceCorrelation, 0.999);
    std::printf("[ measured ] curve %.4f %.4f %.4f, radiance %.4f\n", curveError(curve, 0),
                curveError(curve, 1), curveError(curve, 2), std::sqrt(d.relativeMseScaled));
}

TEST(HdrAssembly, RobertsonRecoversResponseAndRadianceWithinTwoPercent) {
    const Image truth = makeRadiance(128, 96, 3);
    const ExposureStack stack = photograph(truth, kTimes);
    const ResponseCurve curve = recoverResponseRobertson(stack);
    for (int c = 0; c < 3; ++c) EXPECT_LT(curveError(curve, c), 0.02) << "channel " << c;
    const ImageDifference d =
        radianceError(mergeExposures(stack, curve, MergeMethod::Robertson), truth);
    EXPECT_LT(std::sqrt(d.relativeMseScaled), 0.02);
    std::printf("[ measured ] curve %.4f %.4f %.4f, radiance %.4f\n", curveError(curve, 0),
                curveError(curve, 1), curveError(curve, 2), std::sqrt(d.relativeMseScaled));
}

TEST(HdrAssembly, GreyStacksGiveOneChannel) {
    const Image truth = makeRadiance(64, 48, 1);
    const ExposureStack stack = photograph(truth, kTimes);
    const ResponseCurve curve = recoverResponseDebevec(stack);
    ASSERT_EQ(curve.channels(), 1);
    const Image merged = mergeExposures(stack, curve);
    EXPECT_EQ(merged.channels(), 1);
    EXPECT_LT(std::sqrt(radianceError(merged, truth).relativeMseScaled), 0.03);
}

TEST(HdrAssembly, PixelsClippedInEveryExposureStayFiniteAndOrdered) {
    const Image truth = makeRadiance(64, 48, 3);
    ExposureStack stack = photograph(truth, kTimes);
    const ResponseCurve curve = recoverResponseDebevec(stack);
    // Pixel 0 white in every frame, pixel 1 black in every frame.
    for (CodeImage& frame : stack.frames)
        for (int c = 0; c < 3; ++c) {
            frame.codes[c] = 255;
            frame.codes[3 + c] = 0;
        }
    const Image merged = mergeExposures(stack, curve);
    for (float v : merged.values()) ASSERT_TRUE(std::isfinite(v) && v > 0);
    for (int c = 0; c < 3; ++c) {
        // As bright as the shortest exposure can tell, as dark as the longest can.
        EXPECT_FLOAT_EQ(merged.at(0, 0, c),
                        std::exp(curve.logExposure[c][255] - std::log(kTimes.front())));
        EXPECT_FLOAT_EQ(merged.at(1, 0, c),
                        std::exp(curve.logExposure[c][0] - std::log(kTimes.back())));
        EXPECT_GT(merged.at(0, 0, c), merged.at(1, 0, c));
    }
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(HdrAssembly, RejectsBadStacksWithExactMessages) {
    const Image truth = makeRadiance(8, 6, 3);
    ExposureStack stack = photograph(truth, {1, 2});
    EXPECT_EQ(errorOf([] { checkStack({}); }), "HDR assembly needs at least one image");
    ExposureStack counts = photograph(truth, {1, 2});
    counts.exposures.pop_back();
    EXPECT_EQ(errorOf([&] { checkStack(counts); }), "got 1 exposure times for 2 images");
    ExposureStack zero = photograph(truth, {1, 2});
    zero.exposures[1] = 0;
    EXPECT_EQ(errorOf([&] { checkStack(zero); }), "frame1.png: exposure must be > 0, got 0");
    ExposureStack sizes = photograph(truth, {1, 2});
    sizes.frames[1].width = 4;
    sizes.frames[1].height = 3;
    EXPECT_EQ(errorOf([&] { checkStack(sizes); }),
              "frame1.png: image is 4x3 with 3 channels, expected 8x6 with 3 channels like "
              "frame0.png");
    ExposureStack same = photograph(truth, {2, 2});
    EXPECT_EQ(errorOf([&] { recoverResponseDebevec(same); }),
              "response recovery needs at least two different exposures");
    EXPECT_EQ(errorOf([&] { recoverResponseDebevec(stack, {.lambda = 0}); }),
              "the smoothness lambda must be > 0, got 0");
    ResponseCurve grey;
    grey.logExposure.resize(1);
    EXPECT_EQ(errorOf([&] { mergeExposures(stack, grey); }),
              "the response curve has 1 channels, the images 3");
}

}  // namespace
}  // namespace lumo::image
