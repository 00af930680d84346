#include "lumo/trace/Distribution2D.h"

#include <algorithm>
#include <cmath>

#include "lumo/core/Check.h"

namespace lumo::trace {
namespace {

std::vector<double> rowIntegrals(const std::vector<Distribution1D>& rows) {
    std::vector<double> integrals;
    integrals.reserve(rows.size());
    for (const Distribution1D& row : rows) integrals.push_back(row.integral());
    return integrals;
}

std::vector<Distribution1D> makeRows(std::span<const double> values, int nu, int nv) {
    LUMO_CHECK(nu > 0 && nv > 0 && values.size() == static_cast<std::size_t>(nu) * nv);
    std::vector<Distribution1D> rows;
    rows.reserve(static_cast<std::size_t>(nv));
    for (int v = 0; v < nv; ++v)
        rows.emplace_back(values.subspan(static_cast<std::size_t>(v) * nu, nu));
    return rows;
}

}  // namespace

Distribution1D::Distribution1D(std::span<const double> values) : values_(values.size()) {
    LUMO_CHECK(!values.empty());
    const auto n = values.size();
    for (std::size_t i = 0; i < n; ++i) {
        LUMO_CHECK(std::isfinite(values[i]));
        values_[i] = std::abs(values[i]);
    }
    cdf_.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) cdf_[i + 1] = cdf_[i] + values_[i] / double(n);
    integral_ = cdf_[n];
    if (integral_ > 0) {
        for (std::size_t i = 1; i <= n; ++i) cdf_[i] /= integral_;
    } else {
        for (std::size_t i = 1; i <= n; ++i) cdf_[i] = double(i) / double(n);
    }
    cdf_[n] = 1;
}

Distribution1D::Sample Distribution1D::sample(double u) const {
    // The last cell whose CDF start is <= u, skipping empty cells (pbrt's FindInterval).
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    const int n = size();
    const int cell = std::clamp(static_cast<int>(it - cdf_.begin()) - 1, 0, n - 1);
    const double width = cdf_[cell + 1] - cdf_[cell];
    const double du = width > 0 ? (u - cdf_[cell]) / width : 0.5;
    Sample s;
    s.cell = cell;
    s.x = std::min((cell + std::clamp(du, 0.0, 1.0)) / n, std::nextafter(1.0, 0.0));
    s.pdf = integral_ > 0 ? values_[static_cast<std::size_t>(cell)] / integral_ : 1.0;
    return s;
}

double Distribution1D::pdf(double x) const {
    const int n = size();
    const int cell = std::clamp(static_cast<int>(x * n), 0, n - 1);
    return integral_ > 0 ? values_[static_cast<std::size_t>(cell)] / integral_ : 1.0;
}

Distribution2D::Distribution2D(std::span<const double> values, int nu, int nv)
    : nu_(nu),
      nv_(nv),
      conditional_(makeRows(values, nu, nv)),
      marginal_(rowIntegrals(conditional_)) {}

Distribution2D::Sample Distribution2D::sample(glm::dvec2 u) const {
    const Distribution1D::Sample v = marginal_.sample(u.y);
    const Distribution1D::Sample x = conditional_[static_cast<std::size_t>(v.cell)].sample(u.x);
    return Sample{{x.x, v.x}, x.pdf * v.pdf, {x.cell, v.cell}};
}

double Distribution2D::pdf(glm::dvec2 uv) const {
    const int v = std::clamp(static_cast<int>(uv.y * nv_), 0, nv_ - 1);
    return marginal_.pdf(uv.y) * conditional_[static_cast<std::size_t>(v)].pdf(uv.x);
}

}  // namespace lumo::trace
