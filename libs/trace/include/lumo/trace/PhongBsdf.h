// The path tracer's reflection model for a VRML Material: Lambert plus the modified Phong lobe
// of Lafortune & Willems ("Using the modified Phong reflectance model for physically based
// rendering", 1994), which is normalised so that it never reflects more than it receives:
//
//   f(wo, wi) = kd / pi + ks (n + 2) / (2 pi) max(0, r . wi)^n,   r = 2 (N . wo) N - wo
//
// kd = diffuseColor (or the texture / vertex colour replacing it), ks = specularColor,
// n = shininess * 128 (VRML's exponent). The lobe's factor (n + 2) / (2 pi) makes the
// directional-hemispherical reflectance of the specular term at most ks for every wo (equal to
// ks at normal incidence, less toward grazing, where part of the lobe falls below the surface),
// so the BSDF conserves energy whenever kd + ks <= 1 per channel (Lafortune & Willems, eq. 6).
// VRML does not require that: where max over channels of (kd + ks) = s > 1 both are divided by
// s. Opaque: f = 0 for wi below the surface (N . wi <= 0, or below the geometric normal).
//
// Sampling (the same paper, 4.1): the diffuse lobe with probability
// P_d = mean(kd) / (mean(kd) + mean(ks)), cosine-weighted about N; else the specular lobe,
// cos(alpha) = u^(1 / (n + 1)) about r. pdf() is the mixture's density per steradian.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lumo::trace {

class PhongBsdf {
public:
    // normal: unit shading normal on the side of wo; geometricNormal: unit, the same side.
    PhongBsdf(glm::dvec3 diffuse, glm::dvec3 specular, double exponent, glm::dvec3 normal,
              glm::dvec3 geometricNormal);

    // f(wo, wi) per steradian; wo, wi unit, pointing away from the surface.
    glm::dvec3 eval(glm::dvec3 wo, glm::dvec3 wi) const;
    double pdf(glm::dvec3 wo, glm::dvec3 wi) const;

    struct Sample {
        glm::dvec3 direction{0.0};
        glm::dvec3 weight{0.0};  // f cos(theta_i) / pdf
        double pdf = 0;          // 0: no sample (it fell below the surface)
    };
    // u: lobe choice; uv: the direction.
    Sample sample(glm::dvec3 wo, double u, glm::dvec2 uv) const;

    glm::dvec3 diffuse() const { return kd_; }
    glm::dvec3 specular() const { return ks_; }
    glm::dvec3 normal() const { return normal_; }

private:
    bool above(glm::dvec3 wi) const;

    glm::dvec3 kd_, ks_;
    double n_;
    glm::dvec3 normal_, geometricNormal_;
    double diffuseProbability_;
};

// Unit vector with z-like axis `axis`: (cos phi sin theta, sin phi sin theta, cos theta) in a
// frame about it (Duff et al. 2017 "Building an orthonormal basis, revisited").
glm::dvec3 aroundAxis(glm::dvec3 axis, double cosTheta, double phi);
// Cosine-weighted direction about a unit axis (Malley's method: sin^2 theta = u.x uniform,
// phi = 2 pi u.y; pdf cos(theta) / pi).
glm::dvec3 cosineHemisphere(glm::dvec3 axis, glm::dvec2 u);

}  // namespace lumo::trace
