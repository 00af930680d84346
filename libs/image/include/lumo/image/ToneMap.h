// Tone mapping: linear scene radiance -> display-encoded values in [0, 1].
//
// The per-pixel curves are written once, in ToneCurves.glsl (a subset of C++ and GLSL that both
// compile), so that the GPU tone-mapping pass matches this CPU code. Operators that need image
// statistics (Reinhard 2002, Drago 2003, automatic exposure) take them as parameters, measured by
// measureToneMapStatistics here and by a reduction on the GPU.
//
// Robustness: NaN and negative values are treated as black, +Inf as the brightest value, so
// no input pixel produces NaN or out-of-range output. Statistics ignore non-finite and
// non-positive pixels (the black outside a light probe's circle does not drag the key down).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace lumo::image {

class Image;

enum class ToneMapOperator {
    Clamp,          // exposure, then clip to [0, 1]
    Reinhard,       // Reinhard et al. 2002 eq. 4 (global, with white point) on luminance
    Photographic,   // Reinhard et al. 2002 eq. 2-4: key / log-average, then eq. 4
    Drago,          // Drago et al. 2003 adaptive logarithmic mapping, eq. 4, bias 0.85
    AcesNarkowicz,  // Narkowicz 2015 fit of the ACES filmic curve
    AcesHill,       // Stephen Hill's fit of the ACES RRT+ODT, with its input/output matrices
    PbrNeutral,     // Khronos PBR Neutral (2024)
};

enum class TransferFunction { Srgb, Gamma, Linear };

struct ToneMapSettings {
    ToneMapOperator op = ToneMapOperator::AcesNarkowicz;
    // Exposure in stops: radiance is scaled by 2^exposureEv before the operator.
    float exposureEv = 0.0f;
    // Automatic exposure: scale so that the log-average luminance maps to `key` (applied on top
    // of exposureEv). Photographic and Drago divide by the log-average themselves (Reinhard eq. 2,
    // Drago's world adaptation luminance), so it changes nothing for them; for those two,
    // exposureEv multiplies the normalised luminance (Photographic: the key; Drago: the paper's
    // exposure factor).
    bool autoExposure = false;
    // Middle-grey key: for Photographic and auto exposure (Reinhard 2002 suggests 0.18).
    float key = 0.18f;
    // White point in scene luminance after exposure (Reinhard, Photographic): the smallest
    // luminance mapped to 1. Unset (or not > 0): the image's maximum luminance after scaling.
    // +infinity is allowed (eq. 4 becomes L / (1 + L)). Photographic scales it by key / Lavg
    // like the pixels.
    std::optional<float> whitePoint;
    // Drago bias b in [0.5, 1] (0.85 recommended by the paper).
    float dragoBias = 0.85f;
    TransferFunction transfer = TransferFunction::Srgb;
    // Exponent for TransferFunction::Gamma (encoded = linear^(1/gamma)).
    float gamma = 2.2f;
};

// What the global operators need from the image. Luminances are Rec.709, before exposure.
struct ToneMapStatistics {
    float logAverageLuminance = 1.0f;  // exp(mean(log L)) over pixels with finite L > 0
    float maxLuminance = 1.0f;         // max finite L
    std::size_t validPixels = 0;       // pixels with finite L > 0
};

ToneMapStatistics measureToneMapStatistics(const Image& image);

// Everything the per-pixel curve needs, resolved from settings and statistics: the same values
// become the uniforms of the GPU pass.
struct ToneMapParameters {
    int op = 0;          // ToneMapOperator as int (GLSL has no enums)
    float scale = 1.0f;  // 2^EV (x key / Lavg with auto exposure, not Photographic/Drago)
    float key = 0.18f;
    float logAverage = 1.0f;      // Lavg after scale
    float whiteLuminance = 1.0f;  // after scale
    float maxLuminance = 1.0f;    // after scale
    float dragoBias = 0.85f;
    int transfer = 0;  // TransferFunction as int
    float gamma = 2.2f;
};

// Out-of-range settings are brought into range (bias to [0.5, 1], gamma to [0.01, 100], EV to
// [-64, 64], non-finite values to their defaults) so that the curves stay finite; the CLI
// validates user input and reports errors itself.
ToneMapParameters resolveToneMapParameters(const ToneMapSettings& settings,
                                           const ToneMapStatistics& statistics);

// One pixel: linear radiance -> encoded display value in [0, 1].
glm::vec3 toneMapPixel(glm::vec3 radiance, const ToneMapParameters& parameters);

// The whole image -> RGB float image of encoded display values in [0, 1]: RGBA keeps alpha
// (clipped to [0, 1], NaN -> 0), Y becomes grey RGB. Statistics are measured only when the
// settings need them.
Image toneMap(const Image& image, const ToneMapSettings& settings);

// sRGB transfer (IEC 61966-2-1), exact piecewise form, for values in [0, 1].
float srgbEncode(float linear);
float srgbDecode(float encoded);

// Names as the CLI spells them: clamp reinhard photographic drago aces aces-hill pbr-neutral.
std::optional<ToneMapOperator> parseToneMapOperator(const std::string& name);
std::string toneMapOperatorName(ToneMapOperator op);
const std::vector<std::string>& toneMapOperatorNames();

}  // namespace lumo::image
