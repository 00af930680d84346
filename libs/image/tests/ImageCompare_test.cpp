#include "lumo/image/ImageCompare.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumo/core/Error.h"
#include "lumo/core/Parallel.h"

namespace lumo::image {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

Image makeImage(int width, int height, int channels,
                const std::function<float(int, int, int)>& value) {
    Image image(width, height, channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) image.at(x, y, c) = value(x, y, c);
    return image;
}

// Positive, varying values that are exact in binary: multiples of 1/16.
Image gradient(int width, int height, int channels = 3) {
    return makeImage(width, height, channels,
                     [](int x, int y, int c) { return (1 + x + 2 * y + 3 * c) / 16.0f; });
}

// A deterministic pseudo-random image in [0.01, 4).
Image noise(int width, int height, std::uint32_t seed) {
    std::uint32_t state = seed;
    return makeImage(width, height, 3, [&](int, int, int) {
        state = state * 1664525u + 1013904223u;
        return 0.01f + 4.0f * static_cast<float>(state >> 8) / 16777216.0f;
    });
}

std::string errorText(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

void expectSameColour(glm::vec3 actual, glm::vec3 expected) {
    EXPECT_FLOAT_EQ(actual.r, expected.r);
    EXPECT_FLOAT_EQ(actual.g, expected.g);
    EXPECT_FLOAT_EQ(actual.b, expected.b);
}

TEST(ImageCompare, IdenticalImagesHaveZeroErrorAndInfinitePsnr) {
    const Image b = gradient(4, 3);
    const ImageDifference d = compareImages(b.clone(), b);
    EXPECT_EQ(d.comparedPixels, 12u);
    EXPECT_EQ(d.skippedNonFinite, 0u);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_EQ(d.relativeMse, 0.0);
    EXPECT_EQ(d.maxAbsError, 0.0);
    EXPECT_EQ(d.meanRelativeError, 0.0);
    EXPECT_EQ(d.psnr, kInf);
    EXPECT_EQ(d.bestFitScale, 1.0);  // exp(0): both log sums are the same numbers
    EXPECT_NEAR(d.logLuminanceCorrelation, 1.0, 1e-12);
    EXPECT_EQ(d.relativeMseScaled, 0.0);
    EXPECT_EQ(d.rmseScaled, 0.0);
}

TEST(ImageCompare, ConstantOffsetGivesExactRmse) {
    const Image b = gradient(5, 4);
    const Image a = makeImage(5, 4, 3, [&](int x, int y, int c) { return b.at(x, y, c) + 0.25f; });
    const ImageDifference d = compareImages(a, b);
    // Every (a-b)^2 is 1/16 exactly, so the mean and its root are exact: rmse = 0.25.
    EXPECT_EQ(d.rmse, 0.25);
    EXPECT_EQ(d.maxAbsError, 0.25);
    EXPECT_EQ(d.comparedPixels, 20u);
}

TEST(ImageCompare, ScaledCopyGivesBestFitScaleTwoAndPerfectCorrelation) {
    const Image b = noise(37, 23, 7);
    const Image a = makeImage(37, 23, 3, [&](int x, int y, int c) { return 2.0f * b.at(x, y, c); });
    const ImageDifference d = compareImages(a, b);
    EXPECT_NEAR(d.bestFitScale, 2.0, 1e-6);
    EXPECT_NEAR(d.logLuminanceCorrelation, 1.0, 1e-9);
    EXPECT_GT(d.relativeMse, 0.1);          // unscaled, a is far off
    EXPECT_LT(d.relativeMseScaled, 1e-12);  // a/2 is b up to rounding
    EXPECT_LT(d.rmseScaled, 1e-6);
}

TEST(ImageCompare, PsnrOfKnownCase) {
    // Peak 2; one value off by 0.25: mse = 0.0625 / 6, psnr = 10 log10(4 * 6 / 0.0625) = 10
    // log10(384).
    Image b(2, 1, 3);
    b.setRgb(0, 0, {2.0f, 1.0f, 0.0f});
    b.setRgb(1, 0, {0.5f, 0.5f, 0.5f});
    Image a = b.clone();
    a.at(1, 0, 2) = 0.75f;
    EXPECT_NEAR(compareImages(a, b).psnr, 10.0 * std::log10(384.0), 1e-12);
    EXPECT_NEAR(compareImages(a, b).psnr, 25.843312243675307, 1e-9);

    // A black reference has peak <= 0, so the peak is 1: mse = 1/16 gives 10 log10(16).
    const Image black(3, 2, 3);
    const Image grey = makeImage(3, 2, 3, [](int, int, int) { return 0.25f; });
    EXPECT_NEAR(compareImages(grey, black).psnr, 10.0 * std::log10(16.0), 1e-12);
}

TEST(ImageCompare, RelativeMseMatchesHandComputationOnTwoPixels) {
    // eps = 1/4 keeps the hand computation exact. Channel by channel, (a-b)^2 / (b^2 + eps):
    // pixel 0: b = 1, a = (1.5, 1, 1): 0.25 / 1.25 = 0.2, 0, 0.
    // pixel 1: b = 0, a = (0, 0, 0.5): 0, 0, 0.25 / 0.25 = 1.
    // relativeMse = (0.2 + 1) / 6 = 0.2; meanRelativeError = (0.5/1.25 + 0.5/0.25) / 6 = 0.4;
    // rmse = sqrt(0.5 / 6).
    Image b(2, 1, 3);
    b.setRgb(0, 0, {1.0f, 1.0f, 1.0f});
    Image a(2, 1, 3);
    a.setRgb(0, 0, {1.5f, 1.0f, 1.0f});
    a.setRgb(1, 0, {0.0f, 0.0f, 0.5f});
    CompareOptions options;
    options.epsilon = 0.25f;
    const ImageDifference d = compareImages(a, b, options);
    EXPECT_NEAR(d.relativeMse, 0.2, 1e-15);
    EXPECT_NEAR(d.meanRelativeError, 0.4, 1e-15);
    EXPECT_NEAR(d.rmse, std::sqrt(0.5 / 6.0), 1e-15);
    EXPECT_EQ(d.maxAbsError, 0.5);
}

TEST(ImageCompare, MaskAndIgnoreBorderRestrictThePixels) {
    // 5x5; a differs from b by 8 at the corner (0,0) and by 1 at the centre (2,2), and by 2 at
    // (3,1).
    const Image b = gradient(5, 5);
    Image a = b.clone();
    a.at(0, 0, 0) += 8.0f;
    a.at(2, 2, 1) += 1.0f;
    a.at(3, 1, 2) += 2.0f;

    CompareOptions border;
    border.ignoreBorder = 1;  // leaves the inner 3x3, which holds the centre and (3,1)
    const ImageDifference inner = compareImages(a, b, border);
    EXPECT_EQ(inner.comparedPixels, 9u);
    EXPECT_EQ(inner.maxAbsError, 2.0);
    EXPECT_NEAR(inner.rmse, std::sqrt((1.0 + 4.0) / 27.0), 1e-15);

    // Mask: only the left column (x = 0) and the centre.
    const Image mask = makeImage(
        5, 5, 1, [](int x, int y, int) { return x == 0 || (x == 2 && y == 2) ? 1.0f : 0.25f; });
    CompareOptions masked;
    masked.mask = &mask;
    const ImageDifference m = compareImages(a, b, masked);
    EXPECT_EQ(m.comparedPixels, 6u);
    EXPECT_EQ(m.maxAbsError, 8.0);
    EXPECT_NEAR(m.rmse, std::sqrt((64.0 + 1.0) / 18.0), 1e-15);

    // Both: the border removes the left column, only the centre is left.
    masked.ignoreBorder = 1;
    const ImageDifference both = compareImages(a, b, masked);
    EXPECT_EQ(both.comparedPixels, 1u);
    EXPECT_NEAR(both.rmse, std::sqrt(1.0 / 3.0), 1e-15);

    // A border wider than half the image leaves nothing, without a crash.
    border.ignoreBorder = 3;
    EXPECT_EQ(compareImages(a, b, border).comparedPixels, 0u);
}

TEST(ImageCompare, NonFinitePixelsAreSkippedAndCounted) {
    const Image b0 = gradient(4, 4);
    Image b = b0.clone();
    Image a = b0.clone();
    a.at(1, 1, 0) = kNaN;
    b.at(2, 3, 2) = std::numeric_limits<float>::infinity();
    a.at(0, 0, 1) = -std::numeric_limits<float>::infinity();
    a.at(3, 3, 0) += 0.5f;  // the one finite difference
    const ImageDifference d = compareImages(a, b);
    EXPECT_EQ(d.comparedPixels, 13u);
    EXPECT_EQ(d.skippedNonFinite, 3u);
    EXPECT_EQ(d.maxAbsError, 0.5);
    EXPECT_NEAR(d.rmse, std::sqrt(0.25 / 39.0), 1e-15);
    EXPECT_TRUE(std::isfinite(d.psnr));
    EXPECT_TRUE(std::isfinite(d.logLuminanceCorrelation));

    // Pixels the mask excludes are not counted as skipped.
    const Image mask = makeImage(4, 4, 1, [](int x, int, int) { return x == 1 ? 1.0f : 0.0f; });
    CompareOptions options;
    options.mask = &mask;
    const ImageDifference m = compareImages(a, b, options);
    EXPECT_EQ(m.comparedPixels, 3u);
    EXPECT_EQ(m.skippedNonFinite, 1u);
}

TEST(ImageCompare, NoComparablePixelsGiveZeroMetricsAndNullCorrelation) {
    const Image a = gradient(3, 3);
    const Image mask(3, 3, 1);
    CompareOptions options;
    options.mask = &mask;
    const ImageDifference d = compareImages(a, a, options);
    EXPECT_EQ(d.comparedPixels, 0u);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_EQ(d.relativeMse, 0.0);
    EXPECT_EQ(d.psnr, 0.0);
    EXPECT_EQ(d.bestFitScale, 1.0);
    EXPECT_TRUE(std::isnan(d.logLuminanceCorrelation));
    EXPECT_NE(toJson(d).find("\"log_luminance_correlation\": null"), std::string::npos);
    EXPECT_EQ(compareImages(Image(), Image()).comparedPixels, 0u);
}

TEST(ImageCompare, SizeMismatchErrorNamesBothSizes) {
    const Image a(4, 3, 3);
    const Image b(5, 3, 1);
    EXPECT_EQ(errorText([&] { compareImages(a, b); }), "images differ in size: A is 4x3, B is 5x3");
    EXPECT_EQ(errorText([&] { errorHeatmap(a, b, HeatmapMetric::Relative, 0.0f); }),
              "images differ in size: A is 4x3, B is 5x3");

    CompareOptions options;
    options.mask = &b;
    EXPECT_EQ(errorText([&] { compareImages(a, a, options); }),
              "mask differs in size: mask is 5x3, images are 4x3");
    CompareOptions badEpsilon;
    badEpsilon.epsilon = 0.0f;
    EXPECT_EQ(errorText([&] { compareImages(a, a, badEpsilon); }),
              "compare epsilon must be a finite value > 0, got 0");
}

TEST(ImageCompare, LuminanceImageComparesAsReplicatedRgbAndAlphaIsIgnored) {
    const Image yA = makeImage(6, 5, 1, [](int x, int y, int) { return 0.1f + x * 0.3f + y; });
    const Image yB = makeImage(6, 5, 1, [](int x, int y, int) { return 0.2f + x * 0.25f + y; });
    const Image rgbA = convertChannels(yA, 3);
    const Image rgbB = convertChannels(yB, 3);
    Image rgbaA = convertChannels(yA, 4);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 6; ++x) rgbaA.at(x, y, 3) = static_cast<float>(x * y);
    const std::string expected = toJson(compareImages(rgbA, rgbB));
    EXPECT_EQ(toJson(compareImages(yA, yB)), expected);
    EXPECT_EQ(toJson(compareImages(yA, rgbB)), expected);
    EXPECT_EQ(toJson(compareImages(rgbaA, yB)), expected);
    EXPECT_EQ(compareImages(yA, yB).comparedPixels, 30u);
}

TEST(ImageCompare, HeatmapOfIdenticalImagesIsTheBottomColourEverywhere) {
    expectSameColour(heatmapColour(0.0f), glm::vec3(68, 1, 84) / 255.0f);     // dark blue
    expectSameColour(heatmapColour(1.0f), glm::vec3(253, 231, 37) / 255.0f);  // yellow
    const Image b = gradient(7, 5);
    for (HeatmapMetric metric : {HeatmapMetric::Relative, HeatmapMetric::Absolute}) {
        const Image map = errorHeatmap(b.clone(), b, metric, 0.0f);
        ASSERT_EQ(map.width(), 7);
        ASSERT_EQ(map.height(), 5);
        ASSERT_EQ(map.channels(), 3);
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 7; ++x) expectSameColour(map.rgb(x, y), heatmapColour(0.0f));
    }
}

TEST(ImageCompare, HeatmapGivesTheLargestErrorTheTopColour) {
    const Image b = gradient(4, 4);
    Image a = b.clone();
    a.at(3, 2, 1) += 1.0f;  // largest error
    a.at(1, 0, 0) += 0.5f;  // half of it
    // 16 pixels: the nearest-rank 99th percentile is the largest error.
    const Image map = errorHeatmap(a, b, HeatmapMetric::Absolute, 0.0f);
    expectSameColour(map.rgb(3, 2), heatmapColour(1.0f));
    expectSameColour(map.rgb(1, 0), heatmapColour(0.5f));
    expectSameColour(map.rgb(0, 0), heatmapColour(0.0f));

    // An explicit top below the largest error clamps it to the top colour.
    const Image clamped = errorHeatmap(a, b, HeatmapMetric::Relative, 1e-3f);
    expectSameColour(clamped.rgb(3, 2), heatmapColour(1.0f));
    expectSameColour(clamped.rgb(1, 0), heatmapColour(1.0f));

    // Relative: pixel (3,2) has |a-b| = 1 in one channel over |b| = 11/16 + eps.
    const float relative = 1.0f / (0.6875f + 0.01f) / 3.0f;
    const Image scaled = errorHeatmap(a, b, HeatmapMetric::Relative, 2.0f * relative);
    const glm::vec3 half = heatmapColour(0.5f);
    const glm::vec3 got = scaled.rgb(3, 2);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], half[c], 1e-5f);
}

TEST(ImageCompare, HeatmapPaintsNonFinitePixelsMagentaAndExcludedPixelsBlack) {
    const Image b = gradient(5, 5);
    Image a = b.clone();
    a.at(2, 2, 1) = kNaN;
    a.at(2, 3, 0) = std::numeric_limits<float>::infinity();
    CompareOptions options;
    options.ignoreBorder = 1;
    const Image map = errorHeatmap(a, b, HeatmapMetric::Relative, 0.0f, options);
    expectSameColour(map.rgb(2, 2), {1.0f, 0.0f, 1.0f});
    expectSameColour(map.rgb(2, 3), {1.0f, 0.0f, 1.0f});
    expectSameColour(map.rgb(1, 1), heatmapColour(0.0f));
    expectSameColour(map.rgb(0, 2), {0.0f, 0.0f, 0.0f});
}

TEST(ImageCompare, JsonHasSnakeCaseKeysAndNullForInfinitePsnr) {
    const Image b = gradient(3, 2);
    const std::string json = toJson(compareImages(b.clone(), b));
    EXPECT_EQ(json.front(), '{');
    EXPECT_EQ(json.back(), '}');
    EXPECT_EQ(json.find('\n'), std::string::npos);
    for (const char* key : {"compared_pixels", "skipped_non_finite", "rmse", "relative_mse", "psnr",
                            "max_abs_error", "mean_relative_error", "log_luminance_correlation",
                            "best_fit_scale", "relative_mse_scaled", "rmse_scaled"})
        EXPECT_NE(json.find(std::string(1, '"').append(key).append("\": ")), std::string::npos)
            << key;
    EXPECT_NE(json.find("\"psnr\": null"), std::string::npos) << json;
    EXPECT_NE(json.find("\"compared_pixels\": 6,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"best_fit_scale\": 1,"), std::string::npos) << json;

    ImageDifference d;
    d.rmse = 0.125;
    EXPECT_NE(toJson(d).find("\"rmse\": 0.125,"), std::string::npos);
}

TEST(ImageCompare, TextHasOneAlignedLinePerField) {
    ImageDifference d;
    d.comparedPixels = 42;
    d.rmse = 0.5;
    const std::string text = toText(d);
    std::istringstream lines(text);
    std::string line;
    std::vector<std::size_t> valueColumns;
    while (std::getline(lines, line)) {
        const std::size_t space = line.find(' ');
        ASSERT_NE(space, std::string::npos) << line;
        valueColumns.push_back(line.find_first_not_of(' ', space));
    }
    ASSERT_EQ(valueColumns.size(), 11u);
    for (std::size_t column : valueColumns) EXPECT_EQ(column, valueColumns.front());
    EXPECT_NE(text.find("compared_pixels "), std::string::npos);
    EXPECT_NE(text.find(" 42\n"), std::string::npos);
    EXPECT_NE(text.find(" 0.5\n"), std::string::npos);
}

TEST(ImageCompare, ResultDoesNotDependOnTheThreadCount) {
    const Image b = noise(301, 211, 3);
    const Image n = noise(301, 211, 11);
    const Image a = makeImage(301, 211, 3, [&](int x, int y, int c) {
        return 1.3f * b.at(x, y, c) + 0.05f * n.at(x, y, c);
    });
    setMaxThreads(1);
    const std::string serial = toJson(compareImages(a, b));
    const Image serialMap = errorHeatmap(a, b, HeatmapMetric::Relative, 0.0f);
    setMaxThreads(0);
    const std::string parallel = toJson(compareImages(a, b));
    const Image parallelMap = errorHeatmap(a, b, HeatmapMetric::Relative, 0.0f);
    EXPECT_EQ(serial, parallel);  // shortest round-trip numbers: equal text is equal bits
    ASSERT_EQ(serialMap.valueCount(), parallelMap.valueCount());
    for (std::size_t i = 0; i < serialMap.valueCount(); ++i)
        ASSERT_EQ(serialMap.data()[i], parallelMap.data()[i]) << i;
    const ImageDifference d = compareImages(a, b);
    EXPECT_GT(d.bestFitScale, 1.3);  // a > 1.3 b everywhere
    EXPECT_GT(d.logLuminanceCorrelation, 0.99);
}

}  // namespace
}  // namespace lumo::image
