#include "lumo/envmap/ShRotation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <glm/matrix.hpp>

#include "lumo/core/Check.h"

namespace lumo::envmap {
namespace {

int blockOffset(int l) {
    int offset = 0;
    for (int k = 0; k < l; ++k) offset += (2 * k + 1) * (2 * k + 1);
    return offset;
}

// Row/column of the Cartesian axis that band-1 index m stands for: Y1-1 ~ y, Y10 ~ z, Y11 ~ x.
int axisOfBand1(int m) {
    return m == -1 ? 1 : (m == 0 ? 2 : 0);
}

double delta(int a, int b) {
    return a == b ? 1.0 : 0.0;
}

}  // namespace

ShRotation::ShRotation(const glm::mat3& rotation, int bands)
    : ShRotation(glm::dmat3(rotation), bands) {}

ShRotation::ShRotation(const glm::dmat3& r, int bands) : bands_(bands) {
    LUMO_CHECK_GE(bands, 1);
    LUMO_CHECK_LE(bands, kShMaxBands);
    const glm::dmat3 e = glm::transpose(r) * r - glm::dmat3(1.0);
    double offOrthonormal = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) offOrthonormal = std::max(offOrthonormal, std::abs(e[i][j]));
    LUMO_CHECK_LT(offOrthonormal, 1e-3);
    LUMO_CHECK_GT(glm::determinant(r), 0.0);

    blocks_.assign(static_cast<std::size_t>(blockOffset(bands)), 0.0);
    at(0, 0, 0) = 1.0;
    if (bands < 2) return;
    // GLM is column-major: the math element R_ij (row i, column j) is r[j][i].
    for (int m = -1; m <= 1; ++m)
        for (int n = -1; n <= 1; ++n) at(1, m, n) = r[axisOfBand1(n)][axisOfBand1(m)];

    for (int l = 2; l < bands; ++l) {
        const int lp = l - 1;
        // I&R 1996 Table 2, function P: band-1 row i times band-(l-1) row a, with the column b
        // of band l folded back into band l-1 at its ends.
        const auto P = [&](int i, int a, int b) -> double {
            if (b == l)
                return element(1, i, 1) * element(lp, a, lp) -
                       element(1, i, -1) * element(lp, a, -lp);
            if (b == -l)
                return element(1, i, 1) * element(lp, a, -lp) +
                       element(1, i, -1) * element(lp, a, lp);
            return element(1, i, 0) * element(lp, a, b);
        };
        for (int m = -l; m <= l; ++m) {
            const int am = std::abs(m);
            const double d0 = delta(m, 0);
            for (int n = -l; n <= l; ++n) {
                // I&R 1996 Table 1 coefficients u, v, w.
                const double denom =
                    std::abs(n) < l ? double((l + n) * (l - n)) : double(2 * l * (2 * l - 1));
                const double u = std::sqrt((l + m) * (l - m) / denom);
                const double v = 0.5 * std::sqrt((1.0 + d0) * (l + am - 1) * (l + am) / denom) *
                                 (1.0 - 2.0 * d0);
                const double w = -0.5 * std::sqrt((l - am - 1) * (l - am) / denom) * (1.0 - d0);
                double value = 0.0;
                if (u != 0.0) value += u * P(0, m, n);
                if (v != 0.0) {
                    // Table 2, V, as corrected in the 1998 erratum.
                    double V;
                    if (m == 0)
                        V = P(1, 1, n) + P(-1, -1, n);
                    else if (m > 0)
                        V = P(1, m - 1, n) * std::sqrt(1.0 + delta(m, 1)) -
                            P(-1, -m + 1, n) * (1.0 - delta(m, 1));
                    else
                        V = P(1, m + 1, n) * (1.0 - delta(m, -1)) +
                            P(-1, -m - 1, n) * std::sqrt(1.0 + delta(m, -1));
                    value += v * V;
                }
                if (w != 0.0) {
                    const double W = m > 0 ? P(1, m + 1, n) + P(-1, -m - 1, n)
                                           : P(1, m - 1, n) - P(-1, -m + 1, n);
                    value += w * W;
                }
                at(l, m, n) = value;
            }
        }
    }
}

double& ShRotation::at(int l, int m, int n) {
    const int size = 2 * l + 1;
    return blocks_[blockOffset(l) + (m + l) * size + (n + l)];
}

double ShRotation::element(int l, int m, int n) const {
    LUMO_CHECK_GE(l, 0);
    LUMO_CHECK_LT(l, bands_);
    LUMO_CHECK_LE(std::abs(m), l);
    LUMO_CHECK_LE(std::abs(n), l);
    const int size = 2 * l + 1;
    return blocks_[blockOffset(l) + (m + l) * size + (n + l)];
}

ShCoefficients ShRotation::apply(const ShCoefficients& sh) const {
    LUMO_CHECK_GE(sh.bands, 1);
    LUMO_CHECK_LE(sh.bands, bands_);
    LUMO_CHECK_EQ(sh.c.size(), static_cast<std::size_t>(shCoefficientCount(sh.bands)));
    ShCoefficients out(sh.bands);
    for (int l = 0; l < sh.bands; ++l)
        for (int m = -l; m <= l; ++m) {
            glm::dvec3 sum(0.0);
            for (int n = -l; n <= l; ++n) sum += element(l, m, n) * glm::dvec3(sh.c[shIndex(l, n)]);
            out.c[shIndex(l, m)] = glm::vec3(sum);
        }
    return out;
}

ShCoefficients rotateSh(const ShCoefficients& sh, const glm::mat3& rotation) {
    return ShRotation(rotation, sh.bands).apply(sh);
}

}  // namespace lumo::envmap
