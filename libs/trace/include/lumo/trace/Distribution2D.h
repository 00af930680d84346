// Piecewise-constant distributions for importance sampling (pbrt-v4 PiecewiseConstant1D and
// PiecewiseConstant2D, Pharr, Jakob & Humphreys, "Physically Based Rendering", 4th ed., A.4.2
// and A.5.4): a function given by n non-negative values on equal cells of [0, 1) (1D) or of
// [0, 1)^2 (2D, nu x nv cells, row v = the image row) is sampled by inverting its CDF.
// The densities are with respect to length (1D) or area (2D) of the unit domain: a cell of
// value f has density f / integral, where integral = the mean of the values. A function that is
// zero everywhere is sampled uniformly (density 1), so sampling never fails.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace lumo::trace {

class Distribution1D {
public:
    // Values must be finite; negative ones are taken by magnitude. At least one value.
    explicit Distribution1D(std::span<const double> values);

    struct Sample {
        double x = 0;    // in [0, 1)
        double pdf = 0;  // density at x
        int cell = 0;    // the cell x falls in
    };
    // u in [0, 1).
    Sample sample(double u) const;
    // Density at x in [0, 1) (clamped to the domain).
    double pdf(double x) const;

    int size() const { return static_cast<int>(values_.size()); }
    // Mean of the values: the integral of the piecewise-constant function over [0, 1).
    double integral() const { return integral_; }
    double value(int cell) const { return values_[static_cast<std::size_t>(cell)]; }

private:
    std::vector<double> values_;
    std::vector<double> cdf_;  // size() + 1 entries, cdf_[0] = 0, cdf_.back() = 1
    double integral_ = 0;
};

class Distribution2D {
public:
    // values: nu * nv cells, row-major (index u + nu * v).
    Distribution2D(std::span<const double> values, int nu, int nv);

    struct Sample {
        glm::dvec2 uv{0.0};  // in [0, 1)^2
        double pdf = 0;      // density per unit area of [0, 1)^2
        glm::ivec2 cell{0};
    };
    Sample sample(glm::dvec2 u) const;
    double pdf(glm::dvec2 uv) const;

    int width() const { return nu_; }
    int height() const { return nv_; }
    double integral() const { return marginal_.integral(); }

private:
    int nu_ = 0, nv_ = 0;
    std::vector<Distribution1D> conditional_;  // one per row v
    Distribution1D marginal_;                  // over rows: each row's integral
};

}  // namespace lumo::trace
