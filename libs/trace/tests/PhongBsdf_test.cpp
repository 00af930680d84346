// The normalised Lambert + modified Phong BSDF: its reflectance against the closed form
// (kd + ks at normal incidence), the sampling density integrating to 1 and matching pdf(),
// energy conservation by rescaling, opacity.
#include "lumo/trace/PhongBsdf.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lumo/trace/CounterRandom.h"

namespace lumo::trace {
namespace {

constexpr double kPi = std::numbers::pi;
const glm::dvec3 kUp(0, 1, 0);

// Integral of fn(wi) over the upper hemisphere about +Y, midpoint rule in (cos theta, phi).
template <typename Fn>
glm::dvec3 integrateHemisphere(Fn&& fn, int n = 800) {
    glm::dvec3 sum(0.0);
    for (int i = 0; i < n; ++i) {
        const double c = (i + 0.5) / n, s = std::sqrt(1 - c * c);
        for (int j = 0; j < n; ++j) {
            const double phi = 2 * kPi * (j + 0.5) / n;
            sum += fn(glm::dvec3(s * std::cos(phi), c, s * std::sin(phi))) * (2 * kPi / n / n);
        }
    }
    return sum;
}

// At normal incidence the Phong lobe lies wholly above the surface: the reflectance
// INTEGRAL f cos = kd + ks exactly (Lafortune & Willems 1994, eq. 6).
TEST(PhongBsdf, ReflectanceAtNormalIncidenceIsDiffusePlusSpecular) {
    const PhongBsdf bsdf({0.3, 0.2, 0.1}, {0.6, 0.5, 0.4}, 20, kUp, kUp);
    const glm::dvec3 r =
        integrateHemisphere([&](glm::dvec3 wi) { return bsdf.eval(kUp, wi) * wi.y; });
    EXPECT_NEAR(r.x, 0.9, 1e-3);
    EXPECT_NEAR(r.y, 0.7, 1e-3);
    EXPECT_NEAR(r.z, 0.5, 1e-3);
}

TEST(PhongBsdf, GrazingReflectanceStaysBelowOne) {
    const PhongBsdf bsdf(glm::dvec3(0.5), glm::dvec3(0.5), 4, kUp, kUp);
    const glm::dvec3 wo = glm::normalize(glm::dvec3(1, 0.1, 0));
    const glm::dvec3 r =
        integrateHemisphere([&](glm::dvec3 wi) { return bsdf.eval(wo, wi) * wi.y; });
    EXPECT_LT(r.x, 1.0);
    EXPECT_GT(r.x, 0.5);  // the diffuse half at least
}

TEST(PhongBsdf, RescalesWhereDiffusePlusSpecularExceedsOne) {
    const PhongBsdf bsdf({0.8, 0.4, 0.2}, glm::dvec3(0.5), 10, kUp, kUp);
    EXPECT_NEAR(bsdf.diffuse().x, 0.8 / 1.3, 1e-12);
    EXPECT_NEAR(bsdf.specular().z, 0.5 / 1.3, 1e-12);
}

TEST(PhongBsdf, PdfIntegratesToOneAndSamplesCarryIt) {
    const glm::dvec3 wo = glm::normalize(glm::dvec3(0.3, 1, 0.2));
    const PhongBsdf bsdf(glm::dvec3(0.4), glm::dvec3(0.4), 30, kUp, kUp);
    // Part of the Phong lobe about the mirror direction can fall below the horizon: the
    // density over the upper hemisphere is then just under 1. At this incidence that part is
    // cos^30 of angles beyond 73 degrees from r: negligible.
    const double total =
        integrateHemisphere([&](glm::dvec3 wi) { return glm::dvec3(bsdf.pdf(wo, wi)); }).x;
    EXPECT_NEAR(total, 1.0, 2e-3);
    glm::dvec3 mean(0.0);
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const SampleRandom random{5, static_cast<std::uint64_t>(i), 0};
        const PhongBsdf::Sample s = bsdf.sample(wo, random(0), random.pair(1));
        if (s.pdf == 0) continue;
        ASSERT_GT(s.direction.y, 0);
        ASSERT_NEAR(s.pdf, bsdf.pdf(wo, s.direction), 1e-12 * s.pdf);
        mean += s.weight / double(n);
    }
    // The sampled estimate of the reflectance against quadrature: 0.5% (a few standard errors).
    const glm::dvec3 r =
        integrateHemisphere([&](glm::dvec3 wi) { return bsdf.eval(wo, wi) * wi.y; });
    EXPECT_NEAR(mean.x / r.x, 1.0, 5e-3);
}

TEST(PhongBsdf, OpaqueBelowTheSurface) {
    const PhongBsdf bsdf(glm::dvec3(0.5), glm::dvec3(0.5), 10, kUp, kUp);
    EXPECT_EQ(bsdf.eval(kUp, {0, -1, 0}), glm::dvec3(0.0));
    EXPECT_EQ(bsdf.pdf(kUp, {0.5, -0.1, 0}), 0.0);
    // Below the geometric normal while above the shading normal: still nothing.
    const PhongBsdf bent(glm::dvec3(0.5), glm::dvec3(0.0), 1, glm::normalize(glm::dvec3(1, 1, 0)),
                         kUp);
    EXPECT_EQ(bent.eval(kUp, glm::normalize(glm::dvec3(1, -0.1, 0))), glm::dvec3(0.0));
}

}  // namespace
}  // namespace lumo::trace
