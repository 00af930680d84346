#include "lumo/trace/PhongBsdf.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace lumo::trace {
namespace {

constexpr double kPi = std::numbers::pi;

double mean(glm::dvec3 c) {
    return (c.x + c.y + c.z) / 3;
}

}  // namespace

glm::dvec3 aroundAxis(glm::dvec3 n, double cosTheta, double phi) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    const glm::dvec3 t(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    const glm::dvec3 bt(b, sign + n.y * n.y * a, -n.y);
    const double sinTheta = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
    return glm::normalize(sinTheta * std::cos(phi) * t + sinTheta * std::sin(phi) * bt +
                          cosTheta * n);
}

glm::dvec3 cosineHemisphere(glm::dvec3 axis, glm::dvec2 u) {
    const double r2 = u.x;  // sin^2 theta uniform in [0, 1): the projected disc's area
    return aroundAxis(axis, std::sqrt(1 - r2), 2 * kPi * u.y);
}

PhongBsdf::PhongBsdf(glm::dvec3 diffuse, glm::dvec3 specular, double exponent, glm::dvec3 normal,
                     glm::dvec3 geometricNormal)
    : kd_(glm::max(diffuse, glm::dvec3(0.0))),
      ks_(glm::max(specular, glm::dvec3(0.0))),
      n_(std::max(exponent, 0.0)),
      normal_(normal),
      geometricNormal_(geometricNormal) {
    const glm::dvec3 total = kd_ + ks_;
    const double s = std::max({total.x, total.y, total.z});
    if (s > 1) kd_ /= s, ks_ /= s;
    const double d = mean(kd_), sp = mean(ks_);
    diffuseProbability_ = d + sp > 0 ? d / (d + sp) : 1.0;
}

bool PhongBsdf::above(glm::dvec3 wi) const {
    return glm::dot(wi, normal_) > 0 && glm::dot(wi, geometricNormal_) > 0;
}

glm::dvec3 PhongBsdf::eval(glm::dvec3 wo, glm::dvec3 wi) const {
    if (!above(wi)) return glm::dvec3(0.0);
    glm::dvec3 f = kd_ / kPi;
    if (ks_.x > 0 || ks_.y > 0 || ks_.z > 0) {
        const glm::dvec3 r = 2 * glm::dot(normal_, wo) * normal_ - wo;
        const double c = glm::dot(r, wi);
        if (c > 0) f += ks_ * ((n_ + 2) / (2 * kPi) * std::pow(c, n_));
    }
    return f;
}

double PhongBsdf::pdf(glm::dvec3 wo, glm::dvec3 wi) const {
    if (!above(wi)) return 0;
    double p = diffuseProbability_ * glm::dot(normal_, wi) / kPi;
    if (diffuseProbability_ < 1) {
        const glm::dvec3 r = 2 * glm::dot(normal_, wo) * normal_ - wo;
        const double c = glm::dot(r, wi);
        if (c > 0) p += (1 - diffuseProbability_) * (n_ + 1) / (2 * kPi) * std::pow(c, n_);
    }
    return p;
}

PhongBsdf::Sample PhongBsdf::sample(glm::dvec3 wo, double u, glm::dvec2 uv) const {
    Sample s;
    if (u < diffuseProbability_) {
        s.direction = cosineHemisphere(normal_, uv);
    } else {
        const glm::dvec3 r = glm::normalize(2 * glm::dot(normal_, wo) * normal_ - wo);
        s.direction = aroundAxis(r, std::pow(uv.x, 1 / (n_ + 1)), 2 * kPi * uv.y);
    }
    s.pdf = pdf(wo, s.direction);
    if (!(s.pdf > 0)) {
        s.pdf = 0;
        return s;
    }
    s.weight = eval(wo, s.direction) * (glm::dot(normal_, s.direction) / s.pdf);
    return s;
}

}  // namespace lumo::trace
