#include "lumo/image/ToneMap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumo/core/Parallel.h"
#include "lumo/image/Image.h"

namespace lumo::image {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

const std::vector<ToneMapOperator> kAllOperators = {
    ToneMapOperator::Clamp,     ToneMapOperator::Reinhard,      ToneMapOperator::Photographic,
    ToneMapOperator::Drago,     ToneMapOperator::AcesNarkowicz, ToneMapOperator::AcesHill,
    ToneMapOperator::PbrNeutral};
const std::vector<TransferFunction> kAllTransfers = {
    TransferFunction::Srgb, TransferFunction::Gamma, TransferFunction::Linear};

ToneMapStatistics statistics(float logAverage, float maxLuminance) {
    return {.logAverageLuminance = logAverage, .maxLuminance = maxLuminance, .validPixels = 1};
}

ToneMapSettings linearSettings(ToneMapOperator op) {
    ToneMapSettings s;
    s.op = op;
    s.transfer = TransferFunction::Linear;
    return s;
}

// One pixel through settings resolved against given statistics.
glm::vec3 mapPixel(glm::vec3 radiance, const ToneMapSettings& settings,
                   const ToneMapStatistics& stats = {}) {
    return toneMapPixel(radiance, resolveToneMapParameters(settings, stats));
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance) {
    EXPECT_NEAR(actual.r, expected.r, tolerance);
    EXPECT_NEAR(actual.g, expected.g, tolerance);
    EXPECT_NEAR(actual.b, expected.b, tolerance);
}

Image imageOf(const std::vector<glm::vec3>& pixels) {
    Image image(static_cast<int>(pixels.size()), 1, 3);
    for (std::size_t i = 0; i < pixels.size(); ++i) image.setRgb(static_cast<int>(i), 0, pixels[i]);
    return image;
}

bool inUnitRange(float v) {
    return std::isfinite(v) && v >= 0.0f && v <= 1.0f;
}

std::string describe(ToneMapOperator op, TransferFunction transfer) {
    return toneMapOperatorName(op) + " transfer " + std::to_string(static_cast<int>(transfer));
}

// --- Operators: known values from the papers' equations (linear transfer) ---

TEST(ToneMapClamp, ScalesThenClips) {
    const ToneMapSettings s = linearSettings(ToneMapOperator::Clamp);
    expectNear(mapPixel({0.25f, 0.5f, 2.0f}, s), {0.25f, 0.5f, 1.0f}, 1e-7f);
    ToneMapSettings brighter = s;
    brighter.exposureEv = 1.0f;
    expectNear(mapPixel({0.25f, 0.5f, 2.0f}, brighter), {0.5f, 1.0f, 1.0f}, 1e-7f);
}

TEST(ToneMapReinhard, LuminanceOneWithInfiniteWhiteGivesHalf) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Reinhard);
    s.whitePoint = kInf;
    // Eq. 4 with Lwhite = inf: Ld = L / (1 + L) = 1 / 2.
    expectNear(mapPixel(glm::vec3(1.0f), s), glm::vec3(0.5f), 1e-6f);
}

TEST(ToneMapReinhard, WhitePointMapsToOne) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Reinhard);
    s.whitePoint = 4.0f;
    expectNear(mapPixel(glm::vec3(4.0f), s), glm::vec3(1.0f), 1e-6f);
    // L = 2: 2 (1 + 2 / 16) / 3 = 0.75.
    expectNear(mapPixel(glm::vec3(2.0f), s), glm::vec3(0.75f), 1e-6f);
}

TEST(ToneMapReinhard, ScalesColourByLuminanceRatio) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Reinhard);
    s.whitePoint = kInf;
    const glm::vec3 c(0.6f, 0.3f, 0.1f);
    const float l = 0.2126f * 0.6f + 0.7152f * 0.3f + 0.0722f * 0.1f;  // 0.34934
    expectNear(mapPixel(c, s), c / (1.0f + l), 1e-6f);
}

TEST(ToneMapReinhard, DefaultWhiteIsMaximumLuminanceAfterExposure) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Reinhard);
    expectNear(mapPixel(glm::vec3(8.0f), s, statistics(1.0f, 8.0f)), glm::vec3(1.0f), 1e-6f);
    s.exposureEv = 1.0f;
    expectNear(mapPixel(glm::vec3(8.0f), s, statistics(1.0f, 8.0f)), glm::vec3(1.0f), 1e-6f);
    // L = 4 after exposure, white 16: 4 (1 + 4 / 256) / 5.
    expectNear(mapPixel(glm::vec3(2.0f), s, statistics(1.0f, 8.0f)),
               glm::vec3(4.0f * (1.0f + 4.0f / 256.0f) / 5.0f), 1e-6f);
}

TEST(ToneMapPhotographic, LogAverageMapsToKeyThroughEquation4) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Photographic);
    s.whitePoint = kInf;
    // Eq. 2: L = 0.18 / 2 * 2 = 0.18; eq. 4 without white: 0.18 / 1.18.
    expectNear(mapPixel(glm::vec3(2.0f), s, statistics(2.0f, 50.0f)), glm::vec3(0.18f / 1.18f),
               1e-6f);
}

TEST(ToneMapPhotographic, ExposureMultipliesTheKey) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Photographic);
    s.whitePoint = kInf;
    s.exposureEv = 1.0f;
    expectNear(mapPixel(glm::vec3(2.0f), s, statistics(2.0f, 50.0f)), glm::vec3(0.36f / 1.36f),
               1e-6f);
}

TEST(ToneMapPhotographic, DefaultWhiteIsScaledMaximum) {
    const ToneMapSettings s = linearSettings(ToneMapOperator::Photographic);
    const ToneMapStatistics stats = statistics(2.0f, 50.0f);
    expectNear(mapPixel(glm::vec3(50.0f), s, stats), glm::vec3(1.0f), 1e-6f);
    // a = 0.18 / 2: L = 0.18, Lwhite = 4.5.
    expectNear(mapPixel(glm::vec3(2.0f), s, stats),
               glm::vec3(0.18f * (1.0f + 0.18f / (4.5f * 4.5f)) / 1.18f), 1e-6f);
}

TEST(ToneMapPhotographic, AutoExposureIsNotAppliedTwice) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Photographic);
    const ToneMapStatistics stats = statistics(2.0f, 50.0f);
    const glm::vec3 manual = mapPixel(glm::vec3(3.0f), s, stats);
    s.autoExposure = true;
    expectNear(mapPixel(glm::vec3(3.0f), s, stats), manual, 1e-6f);
}

TEST(ToneMapDrago, BlackStaysBlackAndMaximumMapsToOne) {
    const ToneMapSettings s = linearSettings(ToneMapOperator::Drago);
    const ToneMapStatistics stats = statistics(1.0f, 100.0f);
    EXPECT_EQ(mapPixel(glm::vec3(0.0f), s, stats), glm::vec3(0.0f));
    // Lw = Lwmax: the base is 2 + 8 = 10 and Ld = log10(Lwmax + 1) / log10(Lwmax + 1) = 1.
    expectNear(mapPixel(glm::vec3(100.0f), s, stats), glm::vec3(1.0f), 1e-5f);
}

TEST(ToneMapDrago, KnownValuesOfEquation4) {
    // b = 0.85: exponent log(0.85) / log(0.5) = 0.2344653. Lwmax = 100:
    // Lw = 1: ln 2 / ln(2 + 8 * 0.01^0.2344653) / log10(101) = 0.2229318.
    // Lw = 10: ln 11 / ln(2 + 8 * 0.1^0.2344653) / log10(101) = 0.6308252.
    const ToneMapSettings s = linearSettings(ToneMapOperator::Drago);
    const ToneMapStatistics stats = statistics(1.0f, 100.0f);
    expectNear(mapPixel(glm::vec3(1.0f), s, stats), glm::vec3(0.2229318f), 1e-5f);
    expectNear(mapPixel(glm::vec3(10.0f), s, stats), glm::vec3(0.6308252f), 1e-5f);
}

TEST(ToneMapDrago, NormalisesByWorldAdaptationLuminance) {
    // Lwa = 2: Lw = 2 / 2 = 1 and Lwmax = 200 / 2 = 100, as in KnownValuesOfEquation4.
    const ToneMapSettings s = linearSettings(ToneMapOperator::Drago);
    expectNear(mapPixel(glm::vec3(2.0f), s, statistics(2.0f, 200.0f)), glm::vec3(0.2229318f),
               1e-5f);
}

TEST(ToneMapDrago, ExposureIsThePapersExposureFactor) {
    // Exposure 2 x (Lw / Lwa): pixel 0.5 -> 1, maximum 50 -> 100.
    ToneMapSettings s = linearSettings(ToneMapOperator::Drago);
    s.exposureEv = 1.0f;
    expectNear(mapPixel(glm::vec3(0.5f), s, statistics(1.0f, 50.0f)), glm::vec3(0.2229318f), 1e-5f);
}

TEST(ToneMapDrago, LuminanceAboveMaximumStaysWhite) {
    // With Lwmax / Lwa = 1e6 the curve's asymptote, (log(0.5) / log(b)) / log10(Lwmax + 1) =
    // 0.71, is below 1: luminance above the maximum (+Inf, which statistics ignore) must not
    // fall back down.
    const ToneMapSettings s = linearSettings(ToneMapOperator::Drago);
    const ToneMapStatistics stats = statistics(1.0f, 1e6f);
    for (float l : {1e6f, 1e9f, 1e20f, kInf})
        expectNear(mapPixel(glm::vec3(l), s, stats), glm::vec3(1.0f), 1e-5f);
}

TEST(ToneMapAcesNarkowicz, KnownValuesPerChannel) {
    const ToneMapSettings s = linearSettings(ToneMapOperator::AcesNarkowicz);
    // x = 1: 2.54 / 3.16 = 0.8037975. x = 0.5: 0.6425 / 1.0425 = 0.6163070.
    expectNear(mapPixel({1.0f, 0.5f, 0.0f}, s), {2.54f / 3.16f, 0.6425f / 1.0425f, 0.0f}, 1e-6f);
    // The fit's asymptote 2.51 / 2.43 is above 1: saturated.
    expectNear(mapPixel(glm::vec3(100.0f), s), glm::vec3(1.0f), 0.0f);
}

TEST(ToneMapAcesHill, KnownValues) {
    // The input matrix's rows sum to 1, so grey v gives the fit at v:
    // (1 + 0.0245786 - 0.000090537) / (0.983729 + 0.432951 + 0.238081) = 0.6191154; the output
    // matrix's last row sums to 0.99999. Colour values: both matrices and the fit, in double.
    const ToneMapSettings s = linearSettings(ToneMapOperator::AcesHill);
    expectNear(mapPixel(glm::vec3(1.0f), s), {0.6191154f, 0.6191154f, 0.6191092f}, 2e-6f);
    expectNear(mapPixel(glm::vec3(0.18f), s), {0.1055912f, 0.1055912f, 0.1055902f}, 2e-6f);
    expectNear(mapPixel({0.8f, 0.4f, 0.1f}, s), {0.5529764f, 0.3065609f, 0.0706008f}, 2e-6f);
    // The fit is -0.00038 at 0: saturated to black.
    EXPECT_EQ(mapPixel(glm::vec3(0.0f), s), glm::vec3(0.0f));
}

TEST(ToneMapPbrNeutral, IdentityMinusOffsetBelowCompression) {
    const ToneMapSettings s = linearSettings(ToneMapOperator::PbrNeutral);
    // min >= 0.08: offset 0.04.
    expectNear(mapPixel({0.5f, 0.3f, 0.2f}, s), {0.46f, 0.26f, 0.16f}, 1e-6f);
    // min = 0.05: offset 0.05 - 6.25 * 0.05^2 = 0.034375.
    expectNear(mapPixel({0.5f, 0.3f, 0.05f}, s), {0.465625f, 0.265625f, 0.015625f}, 1e-6f);
    EXPECT_EQ(mapPixel(glm::vec3(0.0f), s), glm::vec3(0.0f));
}

TEST(ToneMapPbrNeutral, CompressesPeakAboveStart) {
    // Grey 1: peak 0.96 after the offset, newPeak = 1 - 0.24^2 / (0.96 + 0.24 - 0.76) = 0.8690909;
    // grey stays grey through the desaturation.
    const ToneMapSettings s = linearSettings(ToneMapOperator::PbrNeutral);
    expectNear(mapPixel(glm::vec3(1.0f), s), glm::vec3(0.8690909f), 1e-6f);
}

// --- Transfer functions ---

TEST(Srgb, KnownPoints) {
    EXPECT_EQ(srgbEncode(0.0f), 0.0f);
    EXPECT_NEAR(srgbEncode(0.0031308f), 12.92f * 0.0031308f, 1e-8f);  // 0.0404499 at the knee
    EXPECT_NEAR(srgbEncode(0.5f), 0.735357f, 1e-6f);
    EXPECT_NEAR(srgbEncode(1.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(srgbDecode(0.735357f), 0.5f, 1e-6f);
    EXPECT_NEAR(srgbDecode(0.04045f), 0.0031308f, 1e-7f);
    EXPECT_NEAR(srgbDecode(1.0f), 1.0f, 1e-6f);
}

TEST(Srgb, ContinuousAtTheKnee) {
    EXPECT_NEAR(srgbEncode(0.0031308f * (1.0f - 1e-6f)), srgbEncode(0.0031308f * (1.0f + 1e-6f)),
                1e-6f);
    EXPECT_NEAR(srgbDecode(0.04045f * (1.0f - 1e-6f)), srgbDecode(0.04045f * (1.0f + 1e-6f)),
                1e-7f);
}

TEST(Srgb, DecodeInvertsEncode) {
    for (int i = 0; i <= 1000; ++i) {
        const float x = static_cast<float>(i) / 1000.0f;
        EXPECT_NEAR(srgbDecode(srgbEncode(x)), x, 1e-6f + 2e-6f * x) << x;
        EXPECT_NEAR(srgbEncode(srgbDecode(x)), x, 1e-6f + 2e-6f * x) << x;
    }
}

TEST(ToneMapTransfer, AppliesSrgbGammaOrNothing) {
    ToneMapSettings s = linearSettings(ToneMapOperator::Clamp);
    EXPECT_NEAR(mapPixel(glm::vec3(0.25f), s).g, 0.25f, 1e-7f);
    s.transfer = TransferFunction::Gamma;
    s.gamma = 2.0f;
    EXPECT_NEAR(mapPixel(glm::vec3(0.25f), s).g, 0.5f, 1e-6f);
    s.transfer = TransferFunction::Srgb;
    EXPECT_NEAR(mapPixel(glm::vec3(0.25f), s).g, srgbEncode(0.25f), 1e-7f);
}

// --- Exposure ---

TEST(ToneMapExposure, ScalesLinearlyByTwoToTheEv) {
    Image image = imageOf({glm::vec3(0.05f)});
    for (float ev : {-3.0f, -1.0f, 0.0f, 0.5f, 1.0f, 2.0f, 4.5f}) {
        ToneMapSettings s = linearSettings(ToneMapOperator::Clamp);
        s.exposureEv = ev;
        EXPECT_FLOAT_EQ(resolveToneMapParameters(s, {}).scale, std::exp2(ev));
        const Image out = toneMap(image, s);
        EXPECT_NEAR(out.at(0, 0, 1), std::min(0.05f * std::exp2(ev), 1.0f), 1e-6f) << ev;
    }
}

TEST(ToneMapExposure, AutoExposureMapsLogAverageToKey) {
    // Valid luminances 0.25, 4 and 1: log-average 1. The zero and NaN pixels are ignored.
    Image image = imageOf(
        {glm::vec3(0.25f), glm::vec3(4.0f), glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(kNaN)});
    ToneMapSettings s = linearSettings(ToneMapOperator::Clamp);
    s.autoExposure = true;
    EXPECT_NEAR(toneMap(image, s).at(2, 0, 0), 0.18f, 1e-6f);
    s.key = 0.5f;
    EXPECT_NEAR(toneMap(image, s).at(2, 0, 0), 0.5f, 1e-6f);
    s.exposureEv = -1.0f;  // on top of the automatic scale
    EXPECT_NEAR(toneMap(image, s).at(2, 0, 0), 0.25f, 1e-6f);

    ToneMapSettings scaled = linearSettings(ToneMapOperator::Clamp);
    scaled.autoExposure = true;
    const ToneMapParameters p = resolveToneMapParameters(scaled, statistics(8.0f, 100.0f));
    EXPECT_NEAR(p.scale, 0.18f / 8.0f, 1e-7f);
    EXPECT_NEAR(p.logAverage, 0.18f, 1e-6f);
    EXPECT_NEAR(toneMapPixel(glm::vec3(8.0f), p).r, 0.18f, 1e-6f);
}

// --- Robustness ---

const std::vector<glm::vec3> kBlackPixels = {glm::vec3(0.0f),  glm::vec3(-0.0f),
                                             glm::vec3(-1.0f), glm::vec3(kNaN),
                                             glm::vec3(-kInf), {-kInf, kNaN, -1e30f}};

const std::vector<glm::vec3> kHostilePixels = {glm::vec3(kInf),
                                               {kInf, 0.0f, 0.0f},
                                               {kNaN, 1.0f, kInf},
                                               {0.0f, -kInf, kInf},
                                               glm::vec3(std::numeric_limits<float>::max()),
                                               {std::numeric_limits<float>::max(), 0.0f, 1.0f},
                                               glm::vec3(1e30f),
                                               glm::vec3(1e-40f),  // subnormal
                                               {1e-40f, 0.0f, 0.0f},
                                               {1.0f, -1.0f, 0.5f},
                                               glm::vec3(0.5f)};

TEST(ToneMapRobustness, BadPixelsGiveFiniteOutputInRangeForEveryOperatorAndTransfer) {
    std::vector<glm::vec3> pixels = kBlackPixels;
    pixels.insert(pixels.end(), kHostilePixels.begin(), kHostilePixels.end());
    const Image image = imageOf(pixels);
    for (ToneMapOperator op : kAllOperators) {
        for (TransferFunction transfer : kAllTransfers) {
            for (bool autoExposure : {false, true}) {
                ToneMapSettings s;
                s.op = op;
                s.transfer = transfer;
                s.autoExposure = autoExposure;
                const Image out = toneMap(image, s);
                for (float v : out.values()) ASSERT_TRUE(inUnitRange(v)) << describe(op, transfer);
                for (std::size_t i = 0; i < kBlackPixels.size(); ++i)
                    for (int c = 0; c < 3; ++c)
                        EXPECT_EQ(out.at(static_cast<int>(i), 0, c), 0.0f)
                            << describe(op, transfer) << " pixel " << i;
                // +Inf is the brightest value.
                const int inf = static_cast<int>(kBlackPixels.size());
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(out.at(inf, 0, c), 1.0f, 1e-5f) << describe(op, transfer);
            }
        }
    }
}

TEST(ToneMapRobustness, ExtremeSettingsAndStatisticsStayFinite) {
    std::vector<ToneMapSettings> settings;
    for (float ev : {-1e6f, -200.0f, 200.0f, kInf, kNaN}) {
        ToneMapSettings s;
        s.exposureEv = ev;
        settings.push_back(s);
    }
    for (float white : {0.0f, -1.0f, 1e-30f, kNaN, kInf}) {
        ToneMapSettings s;
        s.whitePoint = white;
        settings.push_back(s);
    }
    {
        ToneMapSettings s;
        s.key = kNaN;
        s.gamma = 0.0f;
        s.dragoBias = 0.0f;
        s.autoExposure = true;
        settings.push_back(s);
        s.key = 0.0f;
        s.gamma = -kInf;
        s.dragoBias = kNaN;
        settings.push_back(s);
    }
    const std::vector<ToneMapStatistics> stats = {
        statistics(1e-38f, 1e-38f), statistics(3e38f, 3e38f), statistics(0.0f, 0.0f),
        statistics(kNaN, kInf), statistics(1e-30f, 1e30f)};
    std::vector<glm::vec3> pixels = kBlackPixels;
    pixels.insert(pixels.end(), kHostilePixels.begin(), kHostilePixels.end());
    for (ToneMapSettings s : settings) {
        for (ToneMapOperator op : kAllOperators) {
            for (TransferFunction transfer : kAllTransfers) {
                s.op = op;
                s.transfer = transfer;
                for (const ToneMapStatistics& st : stats) {
                    const ToneMapParameters p = resolveToneMapParameters(s, st);
                    for (const glm::vec3& pixel : pixels) {
                        const glm::vec3 v = toneMapPixel(pixel, p);
                        ASSERT_TRUE(inUnitRange(v.r) && inUnitRange(v.g) && inUnitRange(v.b))
                            << describe(op, transfer) << " EV " << s.exposureEv;
                    }
                }
            }
        }
    }
}

TEST(ToneMapRobustness, LightProbeKeepsOutsideBlackAndInsideNotBlack) {
    // An angular-map-like image: a bright disc, exact zeros outside the circle.
    const int size = 65;
    const float radius = 28.0f;
    Image probe(size, size, 3);
    std::vector<bool> inside(static_cast<std::size_t>(size) * size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float dx = static_cast<float>(x - size / 2);
            const float dy = static_cast<float>(y - size / 2);
            const float r = std::sqrt(dx * dx + dy * dy);
            if (r > radius) continue;
            inside[static_cast<std::size_t>(y) * size + x] = true;
            const float t = r / radius;
            // From 20 (a sun-like centre) down to 0.2 at the rim, slightly coloured.
            const float l = 20.0f * std::pow(0.01f, t);
            probe.setRgb(x, y, l * glm::vec3(1.0f, 0.9f + 0.1f * t, 0.7f + 0.3f * t));
        }
    }
    for (ToneMapOperator op : kAllOperators) {
        for (TransferFunction transfer : kAllTransfers) {
            for (bool autoExposure : {false, true}) {
                ToneMapSettings s;
                s.op = op;
                s.transfer = transfer;
                s.autoExposure = autoExposure;
                const Image out = toneMap(probe, s);
                int blackInside = 0;
                int litOutside = 0;
                for (int y = 0; y < size; ++y) {
                    for (int x = 0; x < size; ++x) {
                        const glm::vec3 v = out.rgb(x, y);
                        const bool black = v.r == 0.0f && v.g == 0.0f && v.b == 0.0f;
                        if (inside[static_cast<std::size_t>(y) * size + x])
                            blackInside += black ? 1 : 0;
                        else
                            litOutside += black ? 0 : 1;
                    }
                }
                EXPECT_EQ(litOutside, 0) << describe(op, transfer) << " auto " << autoExposure;
                EXPECT_EQ(blackInside, 0) << describe(op, transfer) << " auto " << autoExposure;
            }
        }
    }
}

// --- Statistics ---

TEST(ToneMapStatistics, IgnoresZerosNegativesAndNonFinitePixels) {
    const Image image = imageOf({glm::vec3(1.0f),
                                 glm::vec3(4.0f),
                                 glm::vec3(0.0f),
                                 glm::vec3(-1.0f),
                                 glm::vec3(kNaN),
                                 glm::vec3(kInf),
                                 {1.0f, kNaN, 1.0f},
                                 {-kInf, 1.0f, 1.0f}});
    const ToneMapStatistics s = measureToneMapStatistics(image);
    EXPECT_EQ(s.validPixels, 2u);
    EXPECT_NEAR(s.logAverageLuminance, 2.0f, 1e-6f);
    EXPECT_NEAR(s.maxLuminance, 4.0f, 1e-6f);
}

TEST(ToneMapStatistics, NoValidPixelsGivesOne) {
    std::vector<Image> images;
    images.emplace_back(4, 3, 3);
    images.emplace_back(0, 0, 3);
    images.push_back(imageOf({glm::vec3(kNaN)}));
    for (const Image& image : images) {
        const ToneMapStatistics s = measureToneMapStatistics(image);
        EXPECT_EQ(s.validPixels, 0u);
        EXPECT_EQ(s.logAverageLuminance, 1.0f);
        EXPECT_EQ(s.maxLuminance, 1.0f);
    }
}

TEST(ToneMapStatistics, UsesLuminanceOfEachChannelLayout) {
    Image grey(2, 1, 1);
    grey.at(0, 0, 0) = 0.5f;
    grey.at(1, 0, 0) = 8.0f;
    EXPECT_NEAR(measureToneMapStatistics(grey).logAverageLuminance, 2.0f, 1e-6f);
    Image rgba(1, 1, 4);
    rgba.setRgb(0, 0, {1.0f, 0.0f, 0.0f});
    rgba.at(0, 0, 3) = 100.0f;  // alpha is not colour
    EXPECT_NEAR(measureToneMapStatistics(rgba).maxLuminance, 0.2126f, 1e-7f);
}

TEST(ToneMapStatistics, ParallelResultIsDeterministicAndMatchesSerialSum) {
    Image image(613, 509, 3);  // several statistics chunks
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> exponent(-8.0f, 8.0f);
    for (float& v : image.values()) v = std::exp2(exponent(rng));
    image.at(3, 3, 0) = kNaN;
    image.at(5, 7, 1) = 0.0f;

    double logSum = 0.0;
    std::size_t count = 0;
    float maxL = 0.0f;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const float l = luminance(image.rgb(x, y));
            if (!std::isfinite(l) || l <= 0.0f) continue;
            logSum += std::log(static_cast<double>(l));
            maxL = std::max(maxL, l);
            ++count;
        }
    }
    setMaxThreads(1);
    const ToneMapStatistics serial = measureToneMapStatistics(image);
    setMaxThreads(0);
    const ToneMapStatistics parallel = measureToneMapStatistics(image);
    EXPECT_EQ(serial.logAverageLuminance, parallel.logAverageLuminance);
    EXPECT_EQ(serial.maxLuminance, parallel.maxLuminance);
    EXPECT_EQ(serial.validPixels, parallel.validPixels);
    EXPECT_EQ(parallel.validPixels, count);
    EXPECT_EQ(parallel.maxLuminance, maxL);
    EXPECT_NEAR(parallel.logAverageLuminance, std::exp(logSum / static_cast<double>(count)),
                1e-5 * parallel.logAverageLuminance);
}

// --- Names ---

TEST(ToneMapNames, ParseAndNameRoundTripForEveryOperator) {
    const std::vector<std::string> expected = {"clamp", "reinhard",  "photographic", "drago",
                                               "aces",  "aces-hill", "pbr-neutral"};
    EXPECT_EQ(toneMapOperatorNames(), expected);
    for (ToneMapOperator op : kAllOperators) {
        const std::optional<ToneMapOperator> parsed = parseToneMapOperator(toneMapOperatorName(op));
        ASSERT_TRUE(parsed.has_value()) << toneMapOperatorName(op);
        EXPECT_EQ(*parsed, op);
    }
    EXPECT_FALSE(parseToneMapOperator("").has_value());
    EXPECT_FALSE(parseToneMapOperator("filmic").has_value());
}

// --- Whole images ---

TEST(ToneMapImage, KeepsAlphaAndTurnsGreyIntoRgb) {
    ToneMapSettings s;
    s.op = ToneMapOperator::AcesNarkowicz;
    const ToneMapParameters p = resolveToneMapParameters(s, {});

    Image grey(2, 1, 1);
    grey.at(0, 0, 0) = 0.3f;
    grey.at(1, 0, 0) = 5.0f;
    const Image greyOut = toneMap(grey, s);
    ASSERT_EQ(greyOut.channels(), 3);
    for (int x = 0; x < 2; ++x)
        EXPECT_EQ(greyOut.rgb(x, 0), toneMapPixel(glm::vec3(grey.at(x, 0, 0)), p));

    Image rgba(3, 1, 4);
    const float alphas[] = {0.25f, 2.0f, kNaN};
    for (int x = 0; x < 3; ++x) {
        rgba.setRgb(x, 0, {0.1f * (x + 1), 0.5f, 2.0f});
        rgba.at(x, 0, 3) = alphas[x];
    }
    const Image rgbaOut = toneMap(rgba, s);
    ASSERT_EQ(rgbaOut.channels(), 4);
    for (int x = 0; x < 3; ++x) EXPECT_EQ(rgbaOut.rgb(x, 0), toneMapPixel(rgba.rgb(x, 0), p));
    EXPECT_EQ(rgbaOut.at(0, 0, 3), 0.25f);
    EXPECT_EQ(rgbaOut.at(1, 0, 3), 1.0f);
    EXPECT_EQ(rgbaOut.at(2, 0, 3), 0.0f);

    const Image empty = toneMap(Image(0, 0, 3), s);
    EXPECT_TRUE(empty.empty());
}

TEST(ToneMapImage, MatchesPixelFunctionWithMeasuredStatistics) {
    Image image(37, 23, 3);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            image.setRgb(x, y, {0.01f * (x + 1), 0.1f * (y + 1), 0.05f * (x + y)});
    for (ToneMapOperator op : kAllOperators) {
        ToneMapSettings s;
        s.op = op;
        s.autoExposure = true;
        const ToneMapParameters p = resolveToneMapParameters(s, measureToneMapStatistics(image));
        const Image out = toneMap(image, s);
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                ASSERT_EQ(out.rgb(x, y), toneMapPixel(image.rgb(x, y), p))
                    << toneMapOperatorName(op);
    }
}

// --- Monotonicity ---

TEST(ToneMapMonotonic, NonDecreasingInLuminanceOnARampForEveryOperator) {
    // Grey and coloured ramps from 0 through 1e-4 .. 1e4 to +Inf.
    std::vector<float> levels = {0.0f};
    for (int i = 0; i <= 400; ++i) levels.push_back(std::pow(10.0f, -4.0f + 0.02f * i));
    levels.push_back(kInf);
    const glm::vec3 tint(1.0f, 0.6f, 0.3f);
    for (const glm::vec3 colour : {glm::vec3(1.0f), tint}) {
        std::vector<glm::vec3> ramp;
        for (float l : levels) ramp.push_back(l * colour);
        ramp[0] = glm::vec3(0.0f);
        const Image image = imageOf(ramp);
        for (ToneMapOperator op : kAllOperators) {
            for (TransferFunction transfer : kAllTransfers) {
                ToneMapSettings s;
                s.op = op;
                s.transfer = transfer;
                const Image out = toneMap(image, s);
                for (int x = 1; x < out.width(); ++x) {
                    if (op == ToneMapOperator::AcesHill) {
                        // Its matrices mix channels: the claim is about luminance.
                        EXPECT_GE(luminance(out.rgb(x, 0)), luminance(out.rgb(x - 1, 0)) - 1e-6f)
                            << describe(op, transfer) << " at " << levels[x];
                    } else {
                        for (int c = 0; c < 3; ++c)
                            EXPECT_GE(out.at(x, 0, c), out.at(x - 1, 0, c) - 1e-6f)
                                << describe(op, transfer) << " channel " << c << " at "
                                << levels[x];
                    }
                }
            }
        }
    }
}

}  // namespace
}  // namespace lumo::image
