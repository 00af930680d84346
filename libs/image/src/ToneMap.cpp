#include "lumo/image/ToneMap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

#include "lumo/core/Parallel.h"
#include "lumo/image/Image.h"

// The curves shared with the GPU pass. Using-declarations (not a using-directive) so that
// unqualified calls find GLM's overloads and never fall through to ::log and friends.
namespace lumo::image::glsl {
using glm::dot;
using glm::log;
using glm::mat3;
using glm::max;
using glm::min;
using glm::mix;
using glm::pow;
using glm::vec3;
#include "lumo/image/ToneCurves.glsl"
}  // namespace lumo::image::glsl

namespace lumo::image {

static_assert(glsl::kLumoToneClamp == static_cast<int>(ToneMapOperator::Clamp));
static_assert(glsl::kLumoToneReinhard == static_cast<int>(ToneMapOperator::Reinhard));
static_assert(glsl::kLumoTonePhotographic == static_cast<int>(ToneMapOperator::Photographic));
static_assert(glsl::kLumoToneDrago == static_cast<int>(ToneMapOperator::Drago));
static_assert(glsl::kLumoToneAcesNarkowicz == static_cast<int>(ToneMapOperator::AcesNarkowicz));
static_assert(glsl::kLumoToneAcesHill == static_cast<int>(ToneMapOperator::AcesHill));
static_assert(glsl::kLumoTonePbrNeutral == static_cast<int>(ToneMapOperator::PbrNeutral));
static_assert(glsl::kLumoTransferSrgb == static_cast<int>(TransferFunction::Srgb));
static_assert(glsl::kLumoTransferGamma == static_cast<int>(TransferFunction::Gamma));
static_assert(glsl::kLumoTransferLinear == static_cast<int>(TransferFunction::Linear));

namespace {

// Pixels per statistics chunk: partial sums are per fixed chunk and added in chunk order, so
// the result does not depend on how the work is split between threads.
constexpr std::size_t kStatisticsChunk = std::size_t{1} << 16;
// Exposure range in stops and the largest luminance parameter: keeps every parameter finite.
constexpr float kMaxExposureEv = 64.0f;
constexpr double kMaxParameter = 1e30;
constexpr double kMinParameter = 1e-30;

struct PartialStatistics {
    double logSum = 0.0;
    float maxLuminance = 0.0f;
    std::size_t count = 0;
};

PartialStatistics measureRange(const Image& image, std::size_t begin, std::size_t end) {
    PartialStatistics s;
    const int channels = image.channels();
    const float* p = image.data() + begin * channels;
    for (std::size_t i = begin; i < end; ++i, p += channels) {
        const float l = channels == 1 ? p[0] : luminance(glm::vec3(p[0], p[1], p[2]));
        if (!std::isfinite(l) || !(l > 0.0f)) continue;
        s.logSum += std::log(static_cast<double>(l));
        s.maxLuminance = std::max(s.maxLuminance, l);
        ++s.count;
    }
    return s;
}

float finiteOr(float value, float fallback) {
    return std::isfinite(value) ? value : fallback;
}

float clampParameter(double value) {
    return static_cast<float>(std::clamp(value, kMinParameter, kMaxParameter));
}

bool needsStatistics(const ToneMapSettings& settings) {
    switch (settings.op) {
        case ToneMapOperator::Photographic:
        case ToneMapOperator::Drago:
            return true;
        case ToneMapOperator::Reinhard:
            return settings.autoExposure || !settings.whitePoint;
        default:
            return settings.autoExposure;
    }
}

struct OperatorName {
    ToneMapOperator op;
    const char* name;
};

constexpr std::array<OperatorName, 7> kOperatorNames{{
    {ToneMapOperator::Clamp, "clamp"},
    {ToneMapOperator::Reinhard, "reinhard"},
    {ToneMapOperator::Photographic, "photographic"},
    {ToneMapOperator::Drago, "drago"},
    {ToneMapOperator::AcesNarkowicz, "aces"},
    {ToneMapOperator::AcesHill, "aces-hill"},
    {ToneMapOperator::PbrNeutral, "pbr-neutral"},
}};

}  // namespace

ToneMapStatistics measureToneMapStatistics(const Image& image) {
    const std::size_t pixels = image.pixelCount();
    const std::size_t chunks = (pixels + kStatisticsChunk - 1) / kStatisticsChunk;
    std::vector<PartialStatistics> partials(chunks);
    parallelForRange(
        0, static_cast<std::int64_t>(chunks), 1, [&](std::int64_t begin, std::int64_t end) {
            for (std::int64_t c = begin; c < end; ++c) {
                const std::size_t first = static_cast<std::size_t>(c) * kStatisticsChunk;
                partials[c] =
                    measureRange(image, first, std::min(first + kStatisticsChunk, pixels));
            }
        });
    PartialStatistics total;
    for (const PartialStatistics& p : partials) {
        total.logSum += p.logSum;
        total.maxLuminance = std::max(total.maxLuminance, p.maxLuminance);
        total.count += p.count;
    }
    ToneMapStatistics statistics;
    statistics.validPixels = total.count;
    if (total.count > 0) {
        statistics.logAverageLuminance =
            static_cast<float>(std::exp(total.logSum / static_cast<double>(total.count)));
        statistics.maxLuminance = total.maxLuminance;
    }
    return statistics;
}

ToneMapParameters resolveToneMapParameters(const ToneMapSettings& settings,
                                           const ToneMapStatistics& statistics) {
    ToneMapParameters p;
    p.op = static_cast<int>(settings.op);
    p.transfer = static_cast<int>(settings.transfer);
    p.key = std::clamp(finiteOr(settings.key, 0.18f), 0.0f, 1e6f);
    p.dragoBias = std::clamp(finiteOr(settings.dragoBias, 0.85f), 0.5f, 1.0f);
    p.gamma = std::clamp(finiteOr(settings.gamma, 2.2f), 1e-2f, 1e2f);

    const double logAverage = statistics.logAverageLuminance > 0.0f
                                  ? clampParameter(statistics.logAverageLuminance)
                                  : 1.0;
    const double maxLuminance =
        statistics.maxLuminance > 0.0f ? clampParameter(statistics.maxLuminance) : 1.0;
    const float ev =
        std::clamp(finiteOr(settings.exposureEv, 0.0f), -kMaxExposureEv, kMaxExposureEv);
    double scale = std::exp2(static_cast<double>(ev));
    // Photographic (eq. 2) and Drago (the world adaptation luminance) already divide by the
    // log-average; automatic exposure on top would apply it twice.
    const bool adaptsItself =
        settings.op == ToneMapOperator::Photographic || settings.op == ToneMapOperator::Drago;
    if (settings.autoExposure && !adaptsItself) scale *= p.key / logAverage;
    scale = std::min(scale, kMaxParameter);
    p.scale = static_cast<float>(scale);
    p.logAverage = clampParameter(scale * logAverage);
    p.maxLuminance = clampParameter(scale * maxLuminance);
    // An infinite white point is valid (Reinhard eq. 4 becomes L / (1 + L)).
    const bool whiteValid = settings.whitePoint && *settings.whitePoint > 0.0f;
    p.whiteLuminance = whiteValid ? *settings.whitePoint : p.maxLuminance;
    return p;
}

glm::vec3 toneMapPixel(glm::vec3 radiance, const ToneMapParameters& parameters) {
    const ToneMapParameters& p = parameters;
    return glsl::lumoToneMap(radiance, p.op, p.scale, p.logAverage, p.key, p.whiteLuminance,
                             p.maxLuminance, p.dragoBias, p.transfer, p.gamma);
}

Image toneMap(const Image& image, const ToneMapSettings& settings) {
    const int inChannels = image.channels();
    const int outChannels = inChannels == 4 ? 4 : 3;
    Image out = Image::uninitialized(image.width(), image.height(), outChannels);
    out.metadata().envmap = image.metadata().envmap;
    if (image.empty()) return out;

    const ToneMapStatistics statistics =
        needsStatistics(settings) ? measureToneMapStatistics(image) : ToneMapStatistics{};
    const ToneMapParameters parameters = resolveToneMapParameters(settings, statistics);
    const int width = image.width();
    parallelForRange(
        0, image.height(), std::max(1, 16384 / width), [&](std::int64_t begin, std::int64_t end) {
            for (std::int64_t y = begin; y < end; ++y) {
                const float* src = image.row(static_cast<int>(y));
                float* dst = out.row(static_cast<int>(y));
                for (int x = 0; x < width; ++x, src += inChannels, dst += outChannels) {
                    const glm::vec3 c =
                        inChannels == 1 ? glm::vec3(src[0]) : glm::vec3(src[0], src[1], src[2]);
                    const glm::vec3 v = toneMapPixel(c, parameters);
                    dst[0] = v.r;
                    dst[1] = v.g;
                    dst[2] = v.b;
                    if (outChannels == 4) dst[3] = glsl::lumoSaturate(src[3]);
                }
            }
        });
    return out;
}

float srgbEncode(float linear) {
    return glsl::lumoSrgbEncode(linear);
}

float srgbDecode(float encoded) {
    return glsl::lumoSrgbDecode(encoded);
}

std::optional<ToneMapOperator> parseToneMapOperator(const std::string& name) {
    for (const OperatorName& entry : kOperatorNames)
        if (name == entry.name) return entry.op;
    return std::nullopt;
}

std::string toneMapOperatorName(ToneMapOperator op) {
    for (const OperatorName& entry : kOperatorNames)
        if (entry.op == op) return entry.name;
    return "unknown";
}

const std::vector<std::string>& toneMapOperatorNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const OperatorName& entry : kOperatorNames) n.emplace_back(entry.name);
        return n;
    }();
    return names;
}

}  // namespace lumo::image
