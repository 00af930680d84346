// Robertson, Borman & Stevenson 2003, "Estimation-theoretic approach to dynamic range
// enhancement using multiple exposures": iterative response recovery (section 3).
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "lumo/core/Error.h"
#include "lumo/image/HdrAssembly.h"

namespace lumo::image {
namespace {

constexpr std::size_t kMaxSampledPixels = std::size_t{1} << 18;

// Fills codes never observed by linear interpolation between observed neighbours (constant
// beyond the ends), keeping every value > 0 so that ln I stays finite.
void fillUnobserved(std::array<double, kCodeCount>& response,
                    const std::array<std::size_t, kCodeCount>& counts) {
    int previous = -1;
    for (int m = 0; m <= kCodeCount; ++m) {
        if (m < kCodeCount && counts[m] == 0) continue;
        for (int k = previous + 1; k < m; ++k) {
            if (previous < 0 && m == kCodeCount)
                response[k] = 1;
            else if (previous < 0)
                response[k] = response[m];
            else if (m == kCodeCount)
                response[k] = response[previous];
            else
                response[k] = response[previous] +
                              (response[m] - response[previous]) * (k - previous) / (m - previous);
        }
        previous = m;
    }
    double smallest = 1e300;
    for (double v : response)
        if (v > 0) smallest = std::min(smallest, v);
    if (smallest == 1e300) smallest = 1;
    for (double& v : response)
        if (!(v > 0)) v = smallest;
}

// Whittaker smoothing of ln I: minimises sum_m c_m (h_m - ln I_m)^2 + mu sum_m (h'')^2, with
// c_m the share of observations at code m. Exposures in exact ratios (2x steps) leave Robertson's
// fixed point ambiguous up to a wiggle periodic in ln X (ln I'(X) = ln I(X) + p(log2 X) fits the
// data as well); the smoothness prior, Debevec & Malik's eq. 3 term, picks the smooth member.
void smoothLogResponse(std::array<double, kCodeCount>& response,
                       const std::array<std::size_t, kCodeCount>& counts, double mu) {
    std::size_t most = 1;
    for (std::size_t n : counts) most = std::max(most, n);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(kCodeCount, kCodeCount);
    Eigen::VectorXd b(kCodeCount);
    for (int m = 0; m < kCodeCount; ++m) {
        const double c = 1e-6 + static_cast<double>(counts[m]) / static_cast<double>(most);
        a(m, m) += c;
        b(m) = c * std::log(response[m]);
    }
    for (int m = 1; m < kCodeCount - 1; ++m) {
        const int idx[3] = {m - 1, m, m + 1};
        const double coef[3] = {1, -2, 1};
        const double w = hatWeight(m) / 128.0;
        for (int r = 0; r < 3; ++r)
            for (int s = 0; s < 3; ++s) a(idx[r], idx[s]) += mu * w * w * coef[r] * coef[s];
    }
    const Eigen::VectorXd h = a.ldlt().solve(b);
    for (int m = 0; m < kCodeCount; ++m) response[m] = std::exp(h(m));
}

}  // namespace

ResponseCurve recoverResponseRobertson(const ExposureStack& stack,
                                       const RobertsonOptions& options) {
    checkStack(stack);
    if (options.maxIterations < 1)
        throw Error("Robertson's method needs at least 1 iteration, got " +
                    std::to_string(options.maxIterations));
    if (!(options.smoothness >= 0))
        throw Error("Robertson's smoothness must be >= 0, got " +
                    std::to_string(options.smoothness));
    const auto [lo, hi] = std::minmax_element(stack.exposures.begin(), stack.exposures.end());
    if (*lo == *hi) throw Error("response recovery needs at least two different exposures");

    const CodeImage& first = stack.frames.front();
    const std::size_t stride = (first.pixelCount() + kMaxSampledPixels - 1) / kMaxSampledPixels;
    const std::size_t frameCount = stack.frames.size();
    ResponseCurve curve;
    curve.logExposure.resize(first.channels);
    std::vector<double> radiance;
    for (int c = 0; c < first.channels; ++c) {
        std::array<double, kCodeCount> response;  // I(m), Robertson's inverse response
        for (int m = 0; m < kCodeCount; ++m) response[m] = (m + 0.5) / 128.5;
        for (int iteration = 0; iteration < options.maxIterations; ++iteration) {
            // Eq. 8: E_i = sum_j w_ij t_j I(y_ij) / sum_j w_ij t_j^2 (NaN: no usable exposure).
            radiance.clear();
            for (std::size_t p = 0; p < first.pixelCount(); p += stride) {
                double numerator = 0, denominator = 0;
                for (std::size_t j = 0; j < frameCount; ++j) {
                    const int z = stack.frames[j].at(p, c);
                    const double w = hatWeight(z), t = stack.exposures[j];
                    numerator += w * t * response[z];
                    denominator += w * t * t;
                }
                radiance.push_back(denominator > 0 ? numerator / denominator : NAN);
            }
            // Eq. 7: I(m) = mean of t_j E_i over the observations with y_ij = m.
            std::array<double, kCodeCount> sums{};
            std::array<std::size_t, kCodeCount> counts{};
            std::size_t i = 0;
            for (std::size_t p = 0; p < first.pixelCount(); p += stride, ++i) {
                if (std::isnan(radiance[i])) continue;
                for (std::size_t j = 0; j < frameCount; ++j) {
                    const int z = stack.frames[j].at(p, c);
                    if (hatWeight(z) == 0) continue;  // clipped: says nothing about I(z)
                    sums[z] += stack.exposures[j] * radiance[i];
                    ++counts[z];
                }
            }
            std::array<double, kCodeCount> next{};
            for (int m = 0; m < kCodeCount; ++m)
                next[m] = counts[m] ? sums[m] / static_cast<double>(counts[m]) : 0;
            fillUnobserved(next, counts);
            if (options.smoothness > 0) smoothLogResponse(next, counts, options.smoothness);
            // Section 3: the scale is free; fix I(128) = 1 (g(128) = 0, ResponseCurve.h).
            const double scale = next[128];
            double change = 0;
            for (int m = 0; m < kCodeCount; ++m) {
                next[m] /= scale;
                change = std::max(change, std::abs(std::log(next[m] / response[m])));
            }
            response = next;
            if (change < options.tolerance) break;
        }
        for (int m = 0; m < kCodeCount; ++m)
            curve.logExposure[c][m] = static_cast<float>(std::log(response[m]));
    }
    return curve;
}

}  // namespace lumo::image
