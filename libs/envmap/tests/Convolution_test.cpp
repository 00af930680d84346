// Convolutions (Convolution.h) against closed forms, against each other and against SH.
#include "lumo/envmap/Convolution.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lumo/core/Error.h"
#include "lumo/core/Parallel.h"
#include "lumo/envmap/SphericalHarmonics.h"
#include "lumo/image/ImageCompare.h"

namespace lumo::envmap {
namespace {

using Radiance = glm::vec3 (*)(glm::vec3);

// A lat-long (HDR Shop) map of `width` x width/2 whose texels hold f at their centre direction.
Environment latLong(int width, Radiance f) {
    const MapGeometry geometry({Projection::LatLong}, width, width / 2);
    image::Image img(width, width / 2, 3);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            img.setRgb(x, y, f(*geometry.direction(glm::vec2(x + 0.5f, y + 0.5f))));
    return Environment(std::move(img), MapLayout{Projection::LatLong});
}

glm::vec3 constant(glm::vec3) {
    return {2.0f, 1.0f, 0.5f};
}
// Smooth, positive, bands l <= 2 only: the 9-coefficient SH irradiance of it is exact.
glm::vec3 smooth(glm::vec3 d) {
    return {1.0f + 0.5f * d.x + 0.3f * d.y + 0.2f * d.x * d.z, 1.0f + 0.4f * d.y * d.y,
            0.8f - 0.3f * d.z + 0.1f * d.x * d.y};
}
glm::vec3 upperSky(glm::vec3 d) {
    return glm::vec3(d.y > 0 ? 1.0f : 0.0f);
}

// The map `f` would give at every texel of `img` (laid out as `layout`), 0 where no direction.
image::Image expected(const image::Image& img, const MapLayout& layout, Radiance f) {
    const MapGeometry geometry(layout, img.width(), img.height());
    image::Image out(img.width(), img.height(), 3);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (auto d = geometry.direction(glm::vec2(x + 0.5f, y + 0.5f))) out.setRgb(x, y, f(*d));
    return out;
}

void expectNearRelative(const image::Image& a, const image::Image& b, double tolerance) {
    ASSERT_EQ(a.width(), b.width());
    ASSERT_EQ(a.height(), b.height());
    double worst = 0;
    for (std::size_t i = 0; i < a.valueCount(); ++i)
        worst = std::max(worst, std::abs(double(a.data()[i]) - b.data()[i]) /
                                    std::max(1e-6, std::abs(double(b.data()[i]))));
    EXPECT_LE(worst, tolerance);
    testing::Test::RecordProperty("worstRelativeError", std::to_string(worst));
}

bool bitIdentical(const image::Image& a, const image::Image& b) {
    return a.valueCount() == b.valueCount() &&
           std::memcmp(a.data(), b.data(), a.valueCount() * sizeof(float)) == 0;
}

const MapLayout kCross{Projection::Cube, CubeLayout::VerticalCross};

TEST(DiffuseConvolution, ConstantEnvironmentStaysConstant) {
    const Environment env = latLong(128, constant);
    ConvolutionOptions options;
    options.size = 16;
    options.progress = false;
    const image::Image out = diffuseConvolution(env, options);
    EXPECT_EQ(out.width(), 16);
    EXPECT_EQ(out.height(), 8);
    // E / pi = L: the texel quadrature of the clamped cosine is within 1e-3 relative.
    expectNearRelative(out, expected(out, {Projection::LatLong}, constant), 1e-3);
}

TEST(DiffuseConvolution, DefaultIsASmallMapInTheSourceLayout) {
    ConvolutionOptions options;
    options.progress = false;
    const image::Image out = diffuseConvolution(latLong(32, constant), options);
    EXPECT_EQ(out.width(), 64);
    EXPECT_EQ(out.height(), 32);
}

TEST(DiffuseConvolution, UpperHemisphereSkyMatchesTheClosedForm) {
    const Environment env = latLong(128, upperSky);
    ConvolutionOptions options;
    options.size = 32;
    options.progress = false;
    const image::Image out = diffuseConvolution(env, options);
    // E(n) = pi (1 + cos a) / 2 for a the angle from +Y, so E / pi = (1 + n.y) / 2.
    const image::Image want = expected(out, {Projection::LatLong},
                                       [](glm::vec3 n) { return glm::vec3(0.5f + 0.5f * n.y); });
    double worst = 0;
    for (std::size_t i = 0; i < out.valueCount(); ++i)
        worst = std::max(worst, std::abs(double(out.data()[i]) - want.data()[i]));
    EXPECT_LE(worst, 2e-3);
    RecordProperty("worstAbsoluteError", std::to_string(worst));
}

TEST(DiffuseConvolution, AgreesWithShIrradianceOnASmoothMap) {
    const Environment env = latLong(128, smooth);
    ConvolutionOptions options;
    options.layout = kCross;
    options.size = 8;
    options.progress = false;
    const image::Image out = diffuseConvolution(env, options);
    const ShCoefficients sh = projectToSh(3, env.texelCount(), [&](std::int64_t i) {
        const Texel t = env.texel(i);
        return ShSample{t.solidAngle > 0 ? t.direction : glm::vec3(0, 0, 1),
                        static_cast<double>(t.solidAngle), t.rgb};
    });
    const MapGeometry geometry(kCross, out.width(), out.height());
    double relative = 0;
    int count = 0;
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x)
            if (auto n = geometry.direction(glm::vec2(x + 0.5f, y + 0.5f))) {
                const glm::vec3 e = evalIrradiance(sh, *n) / std::numbers::pi_v<float>;
                for (int c = 0; c < 3; ++c) relative += std::abs(out.rgb(x, y)[c] - e[c]) / e[c];
                count += 3;
            }
    EXPECT_LT(relative / count, 0.03);
    // Bands l <= 2 only: the agreement is far better than the 3% asked.
    EXPECT_LT(relative / count, 1e-3);
    RecordProperty("meanRelativeError", std::to_string(relative / count));
}

// A reduced source (sourceSize) against the exact sum, on a map with a small bright spot, where
// reduction moves light by up to half a reduced texel (2.8 degrees at 64 wide): a mean relative
// error under 1%, and a constant map stays constant to float rounding.
TEST(DiffuseConvolution, ReducedSourceStaysCloseToTheExactSum) {
    const Environment env = latLong(256, [](glm::vec3 d) {
        const float spot = glm::dot(d, glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f))) > 0.995f;
        return glm::vec3(0.2f + 0.1f * d.y) + glm::vec3(200.0f, 150.0f, 100.0f) * spot;
    });
    ConvolutionOptions options;
    options.layout = kCross;
    options.size = 8;
    options.progress = false;
    const image::Image exact = diffuseConvolution(env, options);
    options.sourceSize = 64;
    const image::Image reduced = diffuseConvolution(env, options);
    const image::ImageDifference d = image::compareImages(reduced, exact);
    EXPECT_LT(d.meanRelativeError, 0.01);
    EXPECT_GT(d.meanRelativeError, 0.0);  // it is an approximation, not the same sum
    const Environment white = latLong(128, [](glm::vec3) { return glm::vec3(1.0f); });
    const image::Image flat = diffuseConvolution(white, options);
    for (int y = 0; y < flat.height(); ++y)
        for (int x = 0; x < flat.width(); ++x)
            if (flat.at(x, y, 0) > 0) {
                EXPECT_NEAR(flat.at(x, y, 0), 1.0f, 2e-3f);
            }
    options.sourceSize = 63;
    EXPECT_THROW(diffuseConvolution(env, options), Error);
}

TEST(PhongConvolution, ConstantEnvironmentStaysConstantForAnyExponent) {
    const Environment env = latLong(64, constant);
    ConvolutionOptions options;
    options.size = 16;
    options.progress = false;
    for (double n : {0.0, 1.0, 10.0, 100.0, 1e4}) {
        const image::Image out = phongConvolution(env, n, options);
        expectNearRelative(out, expected(out, {Projection::LatLong}, constant), 1e-3);
    }
}

TEST(PhongConvolution, ExponentOneIsTheDiffuseConvolution) {
    // (n + 1) / (2 pi) sum L cos dOmega with n = 1 is E / pi.
    const Environment env = latLong(64, smooth);
    ConvolutionOptions options;
    options.size = 16;
    options.progress = false;
    expectNearRelative(phongConvolution(env, 1.0, options), diffuseConvolution(env, options), 1e-3);
}

TEST(PhongConvolution, LargeExponentApproachesTheInput) {
    const Environment env = latLong(128, smooth);
    ConvolutionOptions options;
    options.size = 32;
    options.progress = false;
    const image::Image out = phongConvolution(env, 2000.0, options);
    const image::ImageDifference diff =
        image::compareImages(out, expected(out, {Projection::LatLong}, smooth));
    EXPECT_LT(diff.meanRelativeError, 5e-3) << diff.meanRelativeError;
    // A wider lobe blurs more.
    const image::ImageDifference wide = image::compareImages(
        phongConvolution(env, 20.0, options), expected(out, {Projection::LatLong}, smooth));
    EXPECT_GT(wide.meanRelativeError, diff.meanRelativeError);
    RecordProperty("meanRelativeErrorN2000", std::to_string(diff.meanRelativeError));
    RecordProperty("meanRelativeErrorN20", std::to_string(wide.meanRelativeError));
}

TEST(PhongConvolution, RejectsANegativeExponent) {
    EXPECT_THROW(phongConvolution(latLong(8, constant), -1.0), Error);
}

TEST(GgxPrefilter, ConstantEnvironmentStaysConstantForAnyRoughness) {
    const Environment env = latLong(64, constant);
    GgxOptions options;
    options.size = 8;
    options.samples = 64;
    options.progress = false;
    for (double r : {0.0, 0.1, 0.5, 1.0}) {
        const image::Image out = ggxPrefilter(env, r, options);
        EXPECT_EQ(out.width(), 24);
        EXPECT_EQ(out.height(), 32);
        expectNearRelative(out, expected(out, kCross, constant), 1e-3);
    }
}

TEST(GgxPrefilter, RoughnessZeroReproducesTheInput) {
    const Environment env = latLong(128, smooth);
    GgxOptions options;
    options.size = 16;
    options.progress = false;
    const image::Image out = ggxPrefilter(env, 0.0, options);
    const double psnr = image::compareImages(out, expected(out, kCross, smooth)).psnr;
    EXPECT_GE(psnr, 40.0);
    // The sampled path at a small roughness reads the finest mips and stays close too.
    const double low =
        image::compareImages(ggxPrefilter(env, 0.05, options), expected(out, kCross, smooth)).psnr;
    EXPECT_GE(low, 35.0) << low;
    RecordProperty("psnrRoughness0", std::to_string(psnr));
    RecordProperty("psnrRoughness005", std::to_string(low));
}

TEST(GgxPrefilter, ChainHalvesTheSizeAndBlursMore) {
    const Environment env = latLong(64, smooth);
    GgxOptions options;
    options.size = 16;
    options.samples = 64;
    options.progress = false;
    // By default a 16-pixel chain is level 0 only (chains stop at 16-pixel faces); all five
    // levels down to 1 pixel on request.
    EXPECT_EQ(ggxPrefilterChain(env, options).size(), 1u);
    options.levels = 5;
    const std::vector<image::Image> chain = ggxPrefilterChain(env, options);
    ASSERT_EQ(chain.size(), 5u);
    for (std::size_t i = 0; i < chain.size(); ++i) {
        EXPECT_EQ(chain[i].width(), 3 * (16 >> i));
        EXPECT_EQ(chain[i].height(), 4 * (16 >> i));
    }
    // The contrast (max - min of the green channel at 64 directions, looked up in each level)
    // falls with roughness, down to 4-pixel faces. Below, the faces are too coarse to compare:
    // a 2-pixel face's texels all sit 35 degrees off its axis and its lookups flatten the lobe
    // more than a 1-pixel face does, whose one texel is the lobe at the axis itself.
    auto contrast = [](const image::Image& img) {
        const Environment level(img.clone(), kCross);
        float lo = 1e9f, hi = -1e9f;
        for (int i = 0; i < 64; ++i) {
            const float g = level.radiance(glm::vec3(fibonacciSphereDirection(i, 64))).g;
            lo = std::min(lo, g);
            hi = std::max(hi, g);
        }
        return hi - lo;
    };
    for (std::size_t i = 1; (16 >> (i + 1)) >= 4; ++i)
        EXPECT_LT(contrast(chain[i + 1]), contrast(chain[i])) << i;
    options.levels = 6;
    EXPECT_THROW(ggxPrefilterChain(env, options), Error);
}

// The brute-force GGX lobe integral at reflection direction r (N = V = r), Convolution.h:
// sum_i L_i D(h_i) max(0, r . l_i) dOmega_i / sum_i D(h_i) max(0, r . l_i) dOmega_i over every
// source texel, alpha = roughness^2 (the reference of bench/ggx_chain_error.cpp).
double ggxLobeLuminance(const Environment& env, glm::dvec3 r, double roughness) {
    const double a2 = std::pow(roughness, 4.0);
    double sum = 0, weight = 0;
    for (std::int64_t i = 0; i < env.texelCount(); ++i) {
        const Texel t = env.texel(i);
        const double nl = glm::dot(r, glm::dvec3(t.direction));
        if (t.solidAngle <= 0 || nl <= 0) continue;
        const double q = 0.5 * (1 + nl) * (a2 - 1) + 1;  // (r . h)^2 = (1 + r . l) / 2
        const double w = a2 / (q * q) * nl * t.solidAngle;
        sum += w * image::luminance(t.rgb);
        weight += w;
    }
    return sum / weight;
}

// Each level of a chain against the brute-force integral of its own lobe, on a map with a small
// sun 1000 times brighter than the sky (as the windows of Grace Cathedral): mean relative
// luminance error over 128 directions below 4.5% at roughness 0.5 and 6% at roughness 1. With
// 256 samples at every level, the +1 mip bias and unweighted mips (before 2026-12-15) these were
// 0.091 and 0.221; now (256 and 512 samples, no bias, solid-angle-weighted seamless mips) 0.033
// and 0.045 (measured 2026-12-15).
TEST(GgxPrefilter, ChainLevelsMatchTheBruteForceLobeIntegral) {
    const Environment env = latLong(128, [](glm::vec3 d) {
        const float sun = glm::dot(d, glm::normalize(glm::vec3(0.4f, 0.7f, -0.6f))) > 0.995f;
        return glm::vec3(0.5f + 0.3f * d.y, 0.4f + 0.2f * d.x, 0.3f) + glm::vec3(400.0f) * sun;
    });
    GgxOptions options;
    options.size = 64;      // levels 64, 32, 16 at roughness 0, 0.5, 1
    options.samples = 256;  // at level 1; 512 at level 2
    options.progress = false;
    const std::vector<image::Image> chain = ggxPrefilterChain(env, options);
    ASSERT_EQ(chain.size(), 3u);
    const double tolerance[3] = {0, 0.045, 0.06};
    for (int level = 1; level < 3; ++level) {
        const double roughness = 0.5 * level;
        const Environment map(chain[level].clone(), kCross);
        double mean = 0;
        constexpr int kDirections = 128;
        for (int i = 0; i < kDirections; ++i) {
            const glm::dvec3 r = fibonacciSphereDirection(i, kDirections);
            const double exact = ggxLobeLuminance(env, r, roughness);
            mean += std::abs(image::luminance(map.radiance(glm::vec3(r))) - exact) / exact;
        }
        mean /= kDirections;
        EXPECT_LT(mean, tolerance[level]) << "level " << level;
        RecordProperty("meanRelativeErrorLevel" + std::to_string(level), std::to_string(mean));
    }
}

TEST(Convolution, IdenticalWhateverTheThreadCount) {
    const Environment env = latLong(64, smooth);
    ConvolutionOptions options;
    options.size = 16;
    options.progress = false;
    GgxOptions ggx;
    ggx.size = 8;
    ggx.samples = 32;
    ggx.progress = false;
    setMaxThreads(1);
    const image::Image d1 = diffuseConvolution(env, options);
    const image::Image p1 = phongConvolution(env, 50.0, options);
    const image::Image g1 = ggxPrefilter(env, 0.5, ggx);
    setMaxThreads(0);
    EXPECT_TRUE(bitIdentical(d1, diffuseConvolution(env, options)));
    EXPECT_TRUE(bitIdentical(p1, phongConvolution(env, 50.0, options)));
    EXPECT_TRUE(bitIdentical(g1, ggxPrefilter(env, 0.5, ggx)));
}

TEST(DfgLut, SmoothSurfaceSeenHeadOnReflectsEverything) {
    // Roughness -> 0 at n.v = 1: l = v = n, G_vis = 1, Fc = 0: scale = 1, bias = 0.
    const glm::dvec2 sb = dfgSampled(1.0, 0.0, 64);
    EXPECT_NEAR(sb.x, 1.0, 1e-9);
    EXPECT_NEAR(sb.y, 0.0, 1e-9);
    DfgOptions options;
    options.size = 32;
    options.samples = 256;
    options.progress = false;
    const image::Image lut = dfgLut(options);
    ASSERT_EQ(lut.width(), 32);
    ASSERT_EQ(lut.height(), 32);
    EXPECT_NEAR(lut.at(31, 0, 0) + lut.at(31, 0, 1), 1.0, 1e-2);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            EXPECT_GE(lut.at(x, y, 0), 0.0f);
            EXPECT_GE(lut.at(x, y, 1), 0.0f);
            EXPECT_LE(lut.at(x, y, 0) + lut.at(x, y, 1), 1.0f + 1e-3f);
            EXPECT_EQ(lut.at(x, y, 2), 0.0f);
        }
}

TEST(DfgLut, ReflectanceFallsWithRoughness) {
    for (double nv : {0.3, 0.6, 0.95}) {
        double previous = 2.0;
        for (int i = 1; i <= 10; ++i) {
            const glm::dvec2 sb = dfgSampled(nv, 0.1 * i, 1024);
            EXPECT_LE(sb.x + sb.y, previous + 1e-3) << nv << " " << 0.1 * i;
            previous = sb.x + sb.y;
        }
    }
}

TEST(DfgLut, AgreesWithQuadrature) {
    for (const glm::dvec2 p : {glm::dvec2(0.2, 0.4), glm::dvec2(0.5, 0.5), glm::dvec2(0.9, 0.3),
                               glm::dvec2(0.7, 0.8), glm::dvec2(0.3, 1.0), glm::dvec2(1.0, 0.6)}) {
        const glm::dvec2 sampled = dfgSampled(p.x, p.y, 1024);
        const glm::dvec2 quadrature = dfgQuadrature(p.x, p.y, 256);
        EXPECT_NEAR(sampled.x, quadrature.x, 1e-2) << p.x << " " << p.y;
        EXPECT_NEAR(sampled.y, quadrature.y, 1e-2) << p.x << " " << p.y;
        RecordProperty("difference_" + std::to_string(p.x) + "_" + std::to_string(p.y),
                       std::to_string(std::max(std::abs(sampled.x - quadrature.x),
                                               std::abs(sampled.y - quadrature.y))));
    }
}

}  // namespace
}  // namespace lumo::envmap
