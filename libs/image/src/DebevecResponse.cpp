// Debevec & Malik 1997, "Recovering High Dynamic Range Radiance Maps from Photographs":
// response recovery by linear least squares (section 2.1, eq. 3, and the paper's gsolve).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include <Eigen/Dense>

#include "NumberText.h"
#include "lumo/core/Error.h"
#include "lumo/image/HdrAssembly.h"

namespace lumo::image {
namespace {

struct Candidate {
    std::size_t pixel = 0;
    int code = 0;   // in the reference frame
    int range = 0;  // max - min code over the 3x3 neighbourhood: prefers flat regions
    bool used = false;
};

// Deterministic, well-spread samples (HdrAssembly.h): one per evenly spaced code level.
std::vector<std::size_t> chooseSamples(const CodeImage& reference, int channel, int count) {
    const int gridX = std::min(reference.width, 64);
    const int gridY = std::min(reference.height, 64);
    std::vector<Candidate> candidates;
    for (int gy = 0; gy < gridY; ++gy) {
        for (int gx = 0; gx < gridX; ++gx) {
            const int x = static_cast<int>((gx + 0.5) * reference.width / gridX);
            const int y = static_cast<int>((gy + 0.5) * reference.height / gridY);
            const std::size_t pixel = static_cast<std::size_t>(y) * reference.width + x;
            const int code = reference.at(pixel, channel);
            if (code == 0 || code == 255) continue;
            int lo = code, hi = code;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = std::clamp(x + dx, 0, reference.width - 1);
                    const int ny = std::clamp(y + dy, 0, reference.height - 1);
                    const int v =
                        reference.at(static_cast<std::size_t>(ny) * reference.width + nx, channel);
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            candidates.push_back({pixel, code, hi - lo, false});
        }
    }
    std::vector<std::size_t> samples;
    for (int k = 0; k < count && samples.size() < candidates.size(); ++k) {
        const double target = 1.0 + 253.0 * (k + 0.5) / count;
        Candidate* best = nullptr;
        double bestCost = 0;
        for (Candidate& c : candidates) {
            if (c.used) continue;
            const double cost = std::abs(c.code - target) + 0.5 * c.range;
            if (!best || cost < bestCost) {
                best = &c;
                bestCost = cost;
            }
        }
        best->used = true;
        samples.push_back(best->pixel);
    }
    return samples;
}

}  // namespace

ResponseCurve recoverResponseDebevec(const ExposureStack& stack, const DebevecOptions& options) {
    checkStack(stack);
    if (!(options.lambda > 0) || !std::isfinite(options.lambda))
        throw Error("the smoothness lambda must be > 0, got " + shortNumber(options.lambda));
    if (options.samples < 2)
        throw Error("response recovery needs at least 2 samples, got " +
                    std::to_string(options.samples));
    const auto [lo, hi] = std::minmax_element(stack.exposures.begin(), stack.exposures.end());
    if (*lo == *hi) throw Error("response recovery needs at least two different exposures");

    const std::size_t frameCount = stack.frames.size();
    std::vector<std::size_t> order(frameCount);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return stack.exposures[a] < stack.exposures[b];
    });
    const CodeImage& reference = stack.frames[order[frameCount / 2]];

    ResponseCurve curve;
    curve.logExposure.resize(reference.channels);
    for (int c = 0; c < reference.channels; ++c) {
        const auto samples = chooseSamples(reference, c, options.samples);
        const int n = static_cast<int>(samples.size());
        if (n < 2)
            throw Error(reference.name + ": too few unclipped pixels to recover the response");
        // Unknowns: g(0..255), then ln E_i for each sample (eq. 3).
        const int unknowns = kCodeCount + n;
        const int rows = n * static_cast<int>(frameCount) + 1 + (kCodeCount - 2);
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, unknowns);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
        int row = 0;
        for (int i = 0; i < n; ++i) {
            for (std::size_t j = 0; j < frameCount; ++j) {
                const int z = stack.frames[j].at(samples[i], c);
                const double w = hatWeight(z);
                if (w == 0) continue;
                // w(Z_ij) [g(Z_ij) - ln E_i] = w(Z_ij) ln dt_j
                a(row, z) = w;
                a(row, kCodeCount + i) = -w;
                b(row) = w * std::log(stack.exposures[j]);
                ++row;
            }
        }
        a(row++, 128) = 1;  // g(128) = 0 fixes the free additive constant
        for (int z = 1; z < kCodeCount - 1; ++z) {
            // lambda w(z) g''(z) = 0
            const double s = options.lambda * hatWeight(z);
            a(row, z - 1) = s;
            a(row, z) = -2 * s;
            a(row, z + 1) = s;
            ++row;
        }
        const Eigen::VectorXd x = a.topRows(row).colPivHouseholderQr().solve(b.head(row));
        for (int z = 0; z < kCodeCount; ++z)
            curve.logExposure[c][z] = static_cast<float>(x(z) - x(128));  // exactly 0 at 128
    }
    return curve;
}

}  // namespace lumo::image
