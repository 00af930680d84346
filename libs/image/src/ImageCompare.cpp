#include "lumo/image/ImageCompare.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "lumo/core/Error.h"
#include "lumo/core/Parallel.h"

namespace lumo::image {
namespace {

// Rows per reduction chunk. Fixed, so the order of additions, and with it every bit of the
// result, does not depend on the thread count.
constexpr int kRowsPerChunk = 16;

std::string formatNumber(double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

std::string sizeText(const Image& image) {
    return std::to_string(image.width()) + "x" + std::to_string(image.height());
}

// The pixels compareImages and errorHeatmap look at: inside the border, and the mask if any.
struct Region {
    const Image& a;
    const Image& b;
    const Image* mask;
    int x0, y0, x1, y1;  // half-open: [x0, x1) x [y0, y1)

    Region(const Image& imageA, const Image& imageB, const CompareOptions& options)
        : a(imageA), b(imageB), mask(options.mask) {
        if (a.width() != b.width() || a.height() != b.height())
            throw Error("images differ in size: A is " + sizeText(a) + ", B is " + sizeText(b));
        if (mask && (mask->width() != a.width() || mask->height() != a.height()))
            throw Error("mask differs in size: mask is " + sizeText(*mask) + ", images are " +
                        sizeText(a));
        if (!(options.epsilon > 0.0f) || !std::isfinite(options.epsilon))
            throw Error("compare epsilon must be a finite value > 0, got " +
                        formatNumber(options.epsilon));
        if (options.ignoreBorder < 0)
            throw Error("compare ignoreBorder must be >= 0, got " +
                        std::to_string(options.ignoreBorder));
        const int border = options.ignoreBorder;
        x0 = std::min(border, a.width());
        y0 = std::min(border, a.height());
        x1 = std::max(x0, a.width() - border);
        y1 = std::max(y0, a.height() - border);
    }

    // Calls visit(x, colourA, colourB) for each pixel of row y inside the border and the mask.
    template <typename Visit>
    void forEachInRow(int y, Visit&& visit) const {
        const float* rowA = a.row(y);
        const float* rowB = b.row(y);
        const float* rowMask = mask ? mask->row(y) : nullptr;
        const int channelsA = a.channels();
        const int channelsB = b.channels();
        const int channelsMask = mask ? mask->channels() : 0;
        for (int x = x0; x < x1; ++x) {
            if (rowMask && !(rowMask[static_cast<std::size_t>(x) * channelsMask] > 0.5f)) continue;
            visit(x, fetch(rowA, x, channelsA), fetch(rowB, x, channelsB));
        }
    }

    static glm::vec3 fetch(const float* row, int x, int channels) {
        const float* p = row + static_cast<std::size_t>(x) * channels;
        return channels == 1 ? glm::vec3(p[0]) : glm::vec3(p[0], p[1], p[2]);
    }
};

bool isFinite(glm::vec3 c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

// Sums Acc over rows [y0, y1): each chunk of kRowsPerChunk rows accumulates on its own, then the
// chunks are merged in row order. rowBody(y, acc) adds row y into acc.
template <typename Acc, typename RowBody>
Acc reduceRows(int y0, int y1, const RowBody& rowBody) {
    const std::int64_t chunks = (std::max(0, y1 - y0) + kRowsPerChunk - 1) / kRowsPerChunk;
    std::vector<Acc> partial(static_cast<std::size_t>(chunks));
    parallelForRange(0, chunks, 1, [&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t chunk = begin; chunk < end; ++chunk) {
            const int first = y0 + static_cast<int>(chunk) * kRowsPerChunk;
            const int last = std::min(y1, first + kRowsPerChunk);
            Acc& acc = partial[static_cast<std::size_t>(chunk)];
            for (int y = first; y < last; ++y) rowBody(y, acc);
        }
    });
    Acc total;
    for (const Acc& acc : partial) total.merge(acc);
    return total;
}

// First pass: everything that needs no mean.
struct Sums {
    std::size_t compared = 0;
    std::size_t skipped = 0;
    double squared = 0;                                      // sum (a-b)^2
    double relativeSq = 0;                                   // sum (a-b)^2 / (b^2 + eps)
    double relativeAbs = 0;                                  // sum |a-b| / (|b| + eps)
    double maxAbs = 0;                                       // max |a-b|
    double peak = -std::numeric_limits<double>::infinity();  // max b
    std::size_t logCount = 0;                                // pixels with La > 0 and Lb > 0
    double logA = 0;                                         // sum ln La
    double logB = 0;                                         // sum ln Lb

    void merge(const Sums& o) {
        compared += o.compared;
        skipped += o.skipped;
        squared += o.squared;
        relativeSq += o.relativeSq;
        relativeAbs += o.relativeAbs;
        maxAbs = std::max(maxAbs, o.maxAbs);
        peak = std::max(peak, o.peak);
        logCount += o.logCount;
        logA += o.logA;
        logB += o.logB;
    }
};

// Second pass: centred log-luminance moments and the scale-corrected errors.
struct Spread {
    double covariance = 0;  // sum (ln La - mean)(ln Lb - mean)
    double varianceA = 0;
    double varianceB = 0;
    double squaredScaled = 0;     // sum (a/s - b)^2
    double relativeSqScaled = 0;  // sum (a/s - b)^2 / (b^2 + eps)

    void merge(const Spread& o) {
        covariance += o.covariance;
        varianceA += o.varianceA;
        varianceB += o.varianceB;
        squaredScaled += o.squaredScaled;
        relativeSqScaled += o.relativeSqScaled;
    }
};

// Per-pixel heatmap error, mean over RGB.
double pixelError(glm::vec3 a, glm::vec3 b, HeatmapMetric metric, double eps) {
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
        const double diff = std::abs(static_cast<double>(a[c]) - b[c]);
        sum += metric == HeatmapMetric::Relative
                   ? diff / (std::abs(static_cast<double>(b[c])) + eps)
                   : diff;
    }
    return sum / 3.0;
}

}  // namespace

ImageDifference compareImages(const Image& a, const Image& b, const CompareOptions& options) {
    const Region region(a, b, options);
    const double eps = options.epsilon;

    const Sums sums = reduceRows<Sums>(region.y0, region.y1, [&](int y, Sums& acc) {
        region.forEachInRow(y, [&](int, glm::vec3 ca, glm::vec3 cb) {
            if (!isFinite(ca) || !isFinite(cb)) {
                ++acc.skipped;
                return;
            }
            ++acc.compared;
            for (int c = 0; c < 3; ++c) {
                const double va = ca[c];
                const double vb = cb[c];
                const double diff = va - vb;
                acc.squared += diff * diff;
                acc.relativeSq += diff * diff / (vb * vb + eps);
                acc.relativeAbs += std::abs(diff) / (std::abs(vb) + eps);
                acc.maxAbs = std::max(acc.maxAbs, std::abs(diff));
                acc.peak = std::max(acc.peak, vb);
            }
            const double la = luminance(ca);
            const double lb = luminance(cb);
            if (la > 0 && lb > 0) {
                ++acc.logCount;
                acc.logA += std::log(la);
                acc.logB += std::log(lb);
            }
        });
    });

    ImageDifference d;
    d.comparedPixels = sums.compared;
    d.skippedNonFinite = sums.skipped;
    d.logLuminanceCorrelation = std::numeric_limits<double>::quiet_NaN();
    if (sums.compared == 0) return d;

    const double values = 3.0 * static_cast<double>(sums.compared);
    const double mse = sums.squared / values;
    d.rmse = std::sqrt(mse);
    d.relativeMse = sums.relativeSq / values;
    d.maxAbsError = sums.maxAbs;
    d.meanRelativeError = sums.relativeAbs / values;
    const double peak = sums.peak > 0 ? sums.peak : 1.0;
    d.psnr =
        mse > 0 ? 10.0 * std::log10(peak * peak / mse) : std::numeric_limits<double>::infinity();

    const double meanLogA = sums.logCount ? sums.logA / static_cast<double>(sums.logCount) : 0.0;
    const double meanLogB = sums.logCount ? sums.logB / static_cast<double>(sums.logCount) : 0.0;
    d.bestFitScale = sums.logCount ? std::exp(meanLogA - meanLogB) : 1.0;
    const double inverseScale = 1.0 / d.bestFitScale;

    const Spread spread = reduceRows<Spread>(region.y0, region.y1, [&](int y, Spread& acc) {
        region.forEachInRow(y, [&](int, glm::vec3 ca, glm::vec3 cb) {
            if (!isFinite(ca) || !isFinite(cb)) return;
            for (int c = 0; c < 3; ++c) {
                const double vb = cb[c];
                const double diff = ca[c] * inverseScale - vb;
                acc.squaredScaled += diff * diff;
                acc.relativeSqScaled += diff * diff / (vb * vb + eps);
            }
            const double la = luminance(ca);
            const double lb = luminance(cb);
            if (la > 0 && lb > 0) {
                const double da = std::log(la) - meanLogA;
                const double db = std::log(lb) - meanLogB;
                acc.covariance += da * db;
                acc.varianceA += da * da;
                acc.varianceB += db * db;
            }
        });
    });

    d.rmseScaled = std::sqrt(spread.squaredScaled / values);
    d.relativeMseScaled = spread.relativeSqScaled / values;
    if (sums.logCount >= 2 && spread.varianceA > 0 && spread.varianceB > 0)
        d.logLuminanceCorrelation = std::clamp(
            spread.covariance / std::sqrt(spread.varianceA * spread.varianceB), -1.0, 1.0);
    return d;
}

glm::vec3 heatmapColour(float t) {
    if (std::isnan(t)) return {1.0f, 0.0f, 1.0f};
    // viridis (van der Walt and Smith, matplotlib 2.0) sampled at t = 0, 1/8, ..., 1, sRGB.
    static constexpr std::array<std::array<float, 3>, 9> kViridis{{{68, 1, 84},
                                                                   {71, 45, 123},
                                                                   {59, 82, 139},
                                                                   {44, 114, 142},
                                                                   {33, 144, 140},
                                                                   {39, 173, 129},
                                                                   {93, 200, 99},
                                                                   {170, 220, 50},
                                                                   {253, 231, 37}}};
    const float position = std::clamp(t, 0.0f, 1.0f) * (kViridis.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(position), kViridis.size() - 2);
    const float f = position - static_cast<float>(i);
    glm::vec3 colour;
    for (int c = 0; c < 3; ++c)
        colour[c] = (kViridis[i][c] + f * (kViridis[i + 1][c] - kViridis[i][c])) / 255.0f;
    return colour;
}

Image errorHeatmap(const Image& a, const Image& b, HeatmapMetric metric, float maxError,
                   const CompareOptions& options) {
    const Region region(a, b, options);
    const double eps = options.epsilon;
    constexpr float kOutside = -1.0f;  // outside the border or mask
    constexpr float kNonFinite = std::numeric_limits<float>::quiet_NaN();

    std::vector<float> errors(a.pixelCount(), kOutside);
    const int width = a.width();
    parallelForRange(0, a.height(), 4, [&](std::int64_t begin, std::int64_t end) {
        for (int y = static_cast<int>(begin); y < static_cast<int>(end); ++y) {
            if (y < region.y0 || y >= region.y1) continue;
            float* rowErrors = errors.data() + static_cast<std::size_t>(y) * width;
            region.forEachInRow(y, [&](int x, glm::vec3 ca, glm::vec3 cb) {
                rowErrors[x] = isFinite(ca) && isFinite(cb)
                                   ? static_cast<float>(pixelError(ca, cb, metric, eps))
                                   : kNonFinite;
            });
        }
    });

    float top = maxError;
    if (!(top > 0.0f)) {
        std::vector<float> compared;
        for (float e : errors)
            if (e >= 0.0f) compared.push_back(e);
        top = 0.0f;
        if (!compared.empty()) {
            // Nearest-rank 99th percentile: the smallest error >= 99 % of the errors.
            const auto rank =
                static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(compared.size())));
            const auto nth = compared.begin() + static_cast<std::ptrdiff_t>(rank - 1);
            std::nth_element(compared.begin(), nth, compared.end());
            top = *nth;
            if (!(top > 0.0f)) top = *std::max_element(compared.begin(), compared.end());
        }
    }

    Image out(width, a.height(), 3);
    parallelForRange(0, a.height(), 4, [&](std::int64_t begin, std::int64_t end) {
        for (int y = static_cast<int>(begin); y < static_cast<int>(end); ++y) {
            const float* rowErrors = errors.data() + static_cast<std::size_t>(y) * width;
            for (int x = 0; x < width; ++x) {
                const float e = rowErrors[x];
                if (e == kOutside) continue;  // stays black
                const float t = std::isnan(e) ? e : (top > 0.0f ? e / top : 0.0f);
                out.setRgb(x, y, heatmapColour(t));
            }
        }
    });
    return out;
}

namespace {

struct Field {
    const char* name;
    double value;
    bool integer;
};

std::vector<Field> fields(const ImageDifference& d) {
    return {{"compared_pixels", static_cast<double>(d.comparedPixels), true},
            {"skipped_non_finite", static_cast<double>(d.skippedNonFinite), true},
            {"rmse", d.rmse, false},
            {"relative_mse", d.relativeMse, false},
            {"psnr", d.psnr, false},
            {"max_abs_error", d.maxAbsError, false},
            {"mean_relative_error", d.meanRelativeError, false},
            {"log_luminance_correlation", d.logLuminanceCorrelation, false},
            {"best_fit_scale", d.bestFitScale, false},
            {"relative_mse_scaled", d.relativeMseScaled, false},
            {"rmse_scaled", d.rmseScaled, false}};
}

std::string valueText(const Field& field) {
    if (field.integer) return std::to_string(static_cast<std::uint64_t>(field.value));
    return formatNumber(field.value);
}

}  // namespace

std::string toJson(const ImageDifference& difference) {
    std::string json = "{";
    bool first = true;
    for (const Field& field : fields(difference)) {
        if (!first) json += ", ";
        first = false;
        json += '"';
        json += field.name;
        json += "\": ";
        json += std::isfinite(field.value) ? valueText(field) : "null";
    }
    json += "}";
    return json;
}

std::string toText(const ImageDifference& difference) {
    const std::vector<Field> all = fields(difference);
    std::size_t width = 0;
    for (const Field& field : all) width = std::max(width, std::string(field.name).size());
    std::string text;
    for (const Field& field : all) {
        const std::string name = field.name;
        text += name + std::string(width + 2 - name.size(), ' ') + valueText(field) + "\n";
    }
    return text;
}

}  // namespace lumo::image
