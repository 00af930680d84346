// Raw 8-bit frames, stack checks and the radiance merge (HdrAssembly.h).
#include "lumo/image/HdrAssembly.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <stb/stb_image.h>

#include "NumberText.h"
#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"
#include "lumo/core/Parallel.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

std::string sizeText(int width, int height, int channels) {
    return std::to_string(width) + "x" + std::to_string(height) + " with " +
           std::to_string(channels) + (channels == 1 ? " channel" : " channels");
}

// Natural logs of radiance are kept within float's range before exp().
constexpr float kMaxLogRadiance = 80.0f;

// The weights of eq. 6 in the log domain: the hat, or the hat over g'(z)^2 (HdrAssembly.h). The
// slope is floored at a tenth of the curve's mean slope so that a flat or non-monotone stretch
// of a measured curve cannot take over.
std::array<double, kCodeCount> logWeights(const std::array<float, kCodeCount>& g,
                                          MergeMethod method) {
    std::array<double, kCodeCount> weights;
    const double meanSlope = (static_cast<double>(g[254]) - g[1]) / 253.0;
    const double minSlope = meanSlope > 0 ? 0.1 * meanSlope : 1e-3;
    for (int z = 0; z < kCodeCount; ++z) {
        weights[z] = hatWeight(z);
        if (method != MergeMethod::Debevec || z == 0 || z == kCodeCount - 1) continue;
        const double slope = std::max(0.5 * (static_cast<double>(g[z + 1]) - g[z - 1]), minSlope);
        weights[z] /= slope * slope;
    }
    return weights;
}

}  // namespace

CodeImage readCodeImage(const std::filesystem::path& path) {
    const std::string name = path.string();
    const auto bytes = readFile(path);
    if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
        throw Error({name}, "file is too large for an 8-bit image");
    const int size = static_cast<int>(bytes.size());
    int width = 0, height = 0, fileChannels = 0;
    if (!stbi_info_from_memory(bytes.data(), size, &width, &height, &fileChannels))
        throw Error({name},
                    std::string("cannot decode as an 8-bit image: ") + stbi_failure_reason());
    checkImageSize(name, width, height, {});
    std::unique_ptr<stbi_uc, StbFree> pixels(
        stbi_load_from_memory(bytes.data(), size, &width, &height, &fileChannels, 0));
    if (!pixels)
        throw Error({name},
                    std::string("cannot decode as an 8-bit image: ") + stbi_failure_reason());
    CodeImage image;
    image.name = name;
    image.width = width;
    image.height = height;
    image.channels = fileChannels <= 2 ? 1 : 3;
    image.codes.resize(image.pixelCount() * image.channels);
    for (std::size_t p = 0; p < image.pixelCount(); ++p)
        for (int c = 0; c < image.channels; ++c)
            image.codes[p * image.channels + c] = pixels.get()[p * fileChannels + c];
    return image;
}

void checkStack(const ExposureStack& stack) {
    if (stack.frames.empty()) throw Error("HDR assembly needs at least one image");
    if (stack.exposures.size() != stack.frames.size())
        throw Error("got " + std::to_string(stack.exposures.size()) + " exposure times for " +
                    std::to_string(stack.frames.size()) + " images");
    const CodeImage& first = stack.frames.front();
    for (std::size_t j = 0; j < stack.frames.size(); ++j) {
        const CodeImage& frame = stack.frames[j];
        if (!(stack.exposures[j] > 0) || !std::isfinite(stack.exposures[j]))
            throw Error({frame.name},
                        "exposure must be > 0, got " + shortNumber(stack.exposures[j]));
        if (frame.width != first.width || frame.height != first.height ||
            frame.channels != first.channels)
            throw Error({frame.name},
                        "image is " + sizeText(frame.width, frame.height, frame.channels) +
                            ", expected " + sizeText(first.width, first.height, first.channels) +
                            " like " + first.name);
    }
}

Image mergeExposures(const ExposureStack& stack, const ResponseCurve& curve, MergeMethod method) {
    checkStack(stack);
    const CodeImage& first = stack.frames.front();
    const int channels = first.channels;
    if (curve.channels() != channels)
        throw Error("the response curve has " + std::to_string(curve.channels()) +
                    " channels, the images " + std::to_string(channels));
    const std::size_t frameCount = stack.frames.size();
    const auto [shortest, longest] =
        std::minmax_element(stack.exposures.begin(), stack.exposures.end());
    const std::size_t shortestFrame = static_cast<std::size_t>(shortest - stack.exposures.begin());
    const double logShortest = std::log(*shortest);
    const double logLongest = std::log(*longest);
    std::vector<double> logTimes(frameCount);
    for (std::size_t j = 0; j < frameCount; ++j) logTimes[j] = std::log(stack.exposures[j]);
    std::vector<std::array<double, kCodeCount>> weights(channels);
    for (int c = 0; c < channels; ++c) weights[c] = logWeights(curve.logExposure[c], method);

    Image out(first.width, first.height, channels);
    float* values = out.data();
    parallelForRange(
        0, static_cast<std::int64_t>(first.pixelCount()), 4096,
        [&](std::int64_t begin, std::int64_t end) {
            for (std::int64_t p = begin; p < end; ++p) {
                const auto pixel = static_cast<std::size_t>(p);
                for (int c = 0; c < channels; ++c) {
                    const auto& g = curve.logExposure[c];
                    double logE = 0;
                    double numerator = 0, denominator = 0;
                    for (std::size_t j = 0; j < frameCount; ++j) {
                        const int z = stack.frames[j].at(pixel, c);
                        const double w = hatWeight(z);
                        if (w == 0) continue;
                        if (method != MergeMethod::Robertson) {
                            // Debevec & Malik eq. 6.
                            numerator += weights[c][z] * (g[z] - logTimes[j]);
                            denominator += weights[c][z];
                        } else {
                            // Robertson et al. eq. 8, with I(z) = exp(g(z)).
                            const double t = stack.exposures[j];
                            numerator += w * t * std::exp(static_cast<double>(g[z]));
                            denominator += w * t * t;
                        }
                    }
                    if (denominator > 0 && (method != MergeMethod::Robertson || numerator > 0)) {
                        logE = method != MergeMethod::Robertson ? numerator / denominator
                                                                : std::log(numerator / denominator);
                    } else if (stack.frames[shortestFrame].at(pixel, c) == 255) {
                        logE = g[255] - logShortest;  // clipped even in the shortest exposure
                    } else {
                        logE = g[0] - logLongest;  // black even in the longest exposure
                    }
                    logE = std::clamp(logE, -static_cast<double>(kMaxLogRadiance),
                                      static_cast<double>(kMaxLogRadiance));
                    values[pixel * channels + c] = static_cast<float>(std::exp(logE));
                }
            }
        });
    out.metadata().sourceFormat = "HDR assembly";
    return out;
}

}  // namespace lumo::image
