// Piecewise-constant distributions: densities integrate to 1, zero cells are never sampled,
// and sampling reproduces the cell probabilities (chi-square).
#include "lumo/trace/Distribution2D.h"

#include <vector>

#include <gtest/gtest.h>

#include "lumo/trace/CounterRandom.h"

namespace lumo::trace {
namespace {

TEST(Distribution1D, DensityIsValueOverMeanAndZeroCellsAreSkipped) {
    const std::vector<double> values{1, 0, 3};
    const Distribution1D d(values);
    EXPECT_DOUBLE_EQ(d.integral(), 4.0 / 3.0);
    EXPECT_DOUBLE_EQ(d.pdf(0.1), 0.75);
    EXPECT_DOUBLE_EQ(d.pdf(0.5), 0.0);
    EXPECT_DOUBLE_EQ(d.pdf(0.9), 2.25);
    for (int i = 0; i < 1000; ++i) {
        const Distribution1D::Sample s = d.sample(i / 1000.0);
        EXPECT_NE(s.cell, 1);
        EXPECT_GE(s.x, 0.0);
        EXPECT_LT(s.x, 1.0);
        EXPECT_EQ(s.cell, static_cast<int>(s.x * 3));
        EXPECT_DOUBLE_EQ(s.pdf, d.pdf(s.x));
    }
    // The CDF inverts exactly: a quarter of the mass lies in cell 0, [0, 1/3).
    EXPECT_NEAR(d.sample(0.125).x, 1.0 / 6.0, 1e-15);
}

TEST(Distribution1D, AllZeroIsUniform) {
    const std::vector<double> values{0, 0, 0, 0};
    const Distribution1D d(values);
    EXPECT_DOUBLE_EQ(d.pdf(0.3), 1.0);
    EXPECT_NEAR(d.sample(0.6).x, 0.6, 1e-15);
}

// An 8 x 4 grid with a zero cell and a 50:1 range.
std::vector<double> testGrid() {
    std::vector<double> v(32);
    for (int i = 0; i < 32; ++i) v[static_cast<std::size_t>(i)] = 0.2 + (i * 7 % 11);
    v[5] = 0;
    v[20] = 10;
    return v;
}

TEST(Distribution2D, PdfIntegratesToOne) {
    const std::vector<double> values = testGrid();
    const Distribution2D d(values, 8, 4);
    double sum = 0;
    for (int v = 0; v < 4; ++v)
        for (int u = 0; u < 8; ++u) sum += d.pdf({(u + 0.5) / 8, (v + 0.5) / 4}) / 32;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_EQ(d.pdf({5.5 / 8, 0.5 / 4}), 0.0);
}

// Pearson's chi-square of 200000 samples over the 31 non-empty cells (30 degrees of freedom):
// the 0.1% critical value is 59.7. The counter-based numbers make the test deterministic.
TEST(Distribution2D, SamplingReproducesTheCellProbabilities) {
    const std::vector<double> values = testGrid();
    const Distribution2D d(values, 8, 4);
    const int n = 200000;
    std::vector<int> counts(32, 0);
    for (int i = 0; i < n; ++i) {
        const SampleRandom random{3, static_cast<std::uint64_t>(i), 0};
        const Distribution2D::Sample s = d.sample(random.pair(0));
        ASSERT_EQ(s.cell.x, static_cast<int>(s.uv.x * 8));
        ASSERT_EQ(s.cell.y, static_cast<int>(s.uv.y * 4));
        ASSERT_DOUBLE_EQ(s.pdf, d.pdf(s.uv));
        ++counts[static_cast<std::size_t>(s.cell.x + 8 * s.cell.y)];
    }
    double total = 0;
    for (double v : values) total += v;
    double chi2 = 0;
    for (std::size_t i = 0; i < 32; ++i) {
        const double expected = n * values[i] / total;
        if (expected == 0) {
            EXPECT_EQ(counts[i], 0);
            continue;
        }
        chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
    }
    EXPECT_LT(chi2, 59.7);
}

}  // namespace
}  // namespace lumo::trace
