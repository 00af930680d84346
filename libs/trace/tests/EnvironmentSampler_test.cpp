// Environment importance sampling: the density per steradian integrates to 1 over the sphere,
// agrees between sample() and pdf(), reproduces itself in a histogram over the sphere
// (chi-square), and weights radiance so that L / pdf estimates the integral of L.
#include "lumo/trace/EnvironmentSampler.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "TraceTestScenes.h"
#include "lumo/trace/CounterRandom.h"

namespace lumo::trace {
namespace {

constexpr double kPi = std::numbers::pi;

glm::dvec3 latLongDirection(double theta, double phi) {
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

// Midpoint quadrature of pdf over the sphere on an nTheta x 2 nTheta grid in (theta, phi).
double integratePdf(const EnvironmentSampler& sampler, int nTheta) {
    double sum = 0;
    const double dTheta = kPi / nTheta, dPhi = 2 * kPi / (2 * nTheta);
    for (int i = 0; i < nTheta; ++i) {
        const double theta = (i + 0.5) * dTheta;
        for (int j = 0; j < 2 * nTheta; ++j) {
            const double phi = (j + 0.5) * dPhi - kPi;
            sum += sampler.pdf(latLongDirection(theta, phi)) * std::sin(theta) * dTheta * dPhi;
        }
    }
    return sum;
}

// The grid (1024 x 2048) is 32 times finer than the map's texels, whose edges are the pdf's
// jumps; the midpoint rule's error there is below 1e-3.
TEST(EnvironmentSampler, PdfIntegratesToOneOverTheSphere) {
    const auto env = test::sunnyEnvironment();
    const EnvironmentSampler sampler(*env);
    EXPECT_NEAR(integratePdf(sampler, 512), 1.0, 1e-3);
}

TEST(EnvironmentSampler, CubeMapPdfIntegratesToOneToo) {
    std::array<image::Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[static_cast<std::size_t>(f)] = image::Image(8, 8, 3);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                faces[static_cast<std::size_t>(f)].setRgb(x, y, glm::vec3(0.1f + f + x * y));
    }
    const envmap::Environment env = envmap::Environment::fromFaces(std::move(faces));
    const EnvironmentSampler sampler(env);
    EXPECT_NEAR(integratePdf(sampler, 512), 1.0, 1e-3);
}

TEST(EnvironmentSampler, SamplePdfMatchesPdfOfItsDirection) {
    const auto env = test::sunnyEnvironment();
    const EnvironmentSampler sampler(*env);
    int mismatches = 0;
    const int n = 10000;
    for (int i = 0; i < n; ++i) {
        const EnvironmentSampler::Sample s =
            sampler.sample(SampleRandom{1, static_cast<std::uint64_t>(i), 0}.pair(0));
        ASSERT_GT(s.pdf, 0);
        ASSERT_NEAR(glm::length(s.direction), 1.0, 1e-12);
        // Directions within float rounding of a texel edge may land in the neighbour.
        if (std::abs(sampler.pdf(s.direction) / s.pdf - 1) > 1e-6) ++mismatches;
    }
    EXPECT_LT(mismatches, n / 1000);
}

// 8 x 4 bins in (phi, theta); each bin's expected share is the pdf's integral over it. 400000
// samples; 31 degrees of freedom, 0.1% critical value 61.1.
TEST(EnvironmentSampler, HistogramOfSamplesMatchesThePdf) {
    const auto env = test::sunnyEnvironment();
    const EnvironmentSampler sampler(*env);
    const int binsPhi = 8, binsTheta = 4, n = 400000;
    std::vector<double> expected(binsPhi * binsTheta, 0.0);
    const int sub = 128;  // quadrature points per bin and axis
    for (int bt = 0; bt < binsTheta; ++bt) {
        for (int bp = 0; bp < binsPhi; ++bp) {
            const double dTheta = kPi / binsTheta / sub, dPhi = 2 * kPi / binsPhi / sub;
            double sum = 0;
            for (int i = 0; i < sub; ++i) {
                const double theta = bt * kPi / binsTheta + (i + 0.5) * dTheta;
                for (int j = 0; j < sub; ++j) {
                    const double phi = -kPi + bp * 2 * kPi / binsPhi + (j + 0.5) * dPhi;
                    sum +=
                        sampler.pdf(latLongDirection(theta, phi)) * std::sin(theta) * dTheta * dPhi;
                }
            }
            expected[static_cast<std::size_t>(bp + binsPhi * bt)] = sum * n;
        }
    }
    std::vector<int> counts(expected.size(), 0);
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 d =
            sampler.sample(SampleRandom{2, static_cast<std::uint64_t>(i), 0}.pair(0)).direction;
        const double theta = std::acos(std::clamp(d.y, -1.0, 1.0));
        const double phi = std::atan2(d.x, -d.z);
        const int bt = std::min(static_cast<int>(theta / kPi * binsTheta), binsTheta - 1);
        const int bp = std::min(static_cast<int>((phi + kPi) / (2 * kPi) * binsPhi), binsPhi - 1);
        ++counts[static_cast<std::size_t>(bp + binsPhi * bt)];
    }
    double chi2 = 0;
    for (std::size_t i = 0; i < expected.size(); ++i)
        chi2 += (counts[i] - expected[i]) * (counts[i] - expected[i]) / expected[i];
    EXPECT_LT(chi2, 61.1);
}

// E[L(w) / pdf(w)] = INTEGRAL L dw, here against the texel sum (colour times exact solid
// angle; the bilinear lookup differs from it by the interpolation only, well under 0.5%).
TEST(EnvironmentSampler, ImportanceSampledIntegralOfRadianceMatchesTheTexelSum) {
    const auto env = test::sunnyEnvironment();
    const EnvironmentSampler sampler(*env);
    glm::dvec3 exact(0.0);
    env->forEachTexel([&](glm::vec3, float solidAngle, glm::vec3 rgb) {
        exact += glm::dvec3(rgb) * double(solidAngle);
    });
    glm::dvec3 estimate(0.0);
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const EnvironmentSampler::Sample s =
            sampler.sample(SampleRandom{4, static_cast<std::uint64_t>(i), 0}.pair(0));
        estimate += s.radiance / s.pdf / double(n);
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(estimate[c] / exact[c], 1.0, 0.01) << c;
}

}  // namespace
}  // namespace lumo::trace
