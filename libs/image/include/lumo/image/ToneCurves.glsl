// Tone curves, written once for the CPU (ToneMap.cpp includes this file inside a C++ namespace
// with GLM's types and functions in scope) and the GPU (a fragment shader includes it after
// `#version 450`). Keep to the subset both languages share: float, int, vec3, mat3, value
// parameters, `const` locals, if/else, ternaries, the built-ins GLM also has, float literals
// with an f suffix, mat3 from 9 floats in column-major order. No preprocessor lines, no
// `static`, `inline`, references or namespaces.
//
// Robustness: every channel goes through lumoSanitize (NaN and negatives -> 0, +Inf -> 1e18),
// every ratio Ld / L is guarded at L == 0 (black stays black), and the result goes through
// lumoSaturate, so any input gives a finite value in [0, 1].

// Operator and transfer ids: the values of lumo::image::ToneMapOperator and TransferFunction.
const int kLumoToneClamp = 0;
const int kLumoToneReinhard = 1;
const int kLumoTonePhotographic = 2;
const int kLumoToneDrago = 3;
const int kLumoToneAcesNarkowicz = 4;
const int kLumoToneAcesHill = 5;
const int kLumoTonePbrNeutral = 6;

const int kLumoTransferSrgb = 0;
const int kLumoTransferGamma = 1;
const int kLumoTransferLinear = 2;

// Largest radiance the curves see: its square (1e36) still fits a float.
const float kLumoMaxRadiance = 1e18f;

// NaN fails every comparison, so it takes the 0 branch; +Inf becomes kLumoMaxRadiance.
float lumoSanitize(float x) {
    return x >= 0.0f ? min(x, kLumoMaxRadiance) : 0.0f;
}

vec3 lumoSanitize3(vec3 c) {
    return vec3(lumoSanitize(c.x), lumoSanitize(c.y), lumoSanitize(c.z));
}

// clamp() keeps NaN in both GLSL and GLM; this maps it to 0.
float lumoSaturate(float x) {
    return x >= 0.0f ? min(x, 1.0f) : 0.0f;
}

vec3 lumoSaturate3(vec3 c) {
    return vec3(lumoSaturate(c.x), lumoSaturate(c.y), lumoSaturate(c.z));
}

// Rec.709 relative luminance.
float lumoLuminance(vec3 c) {
    return dot(c, vec3(0.2126f, 0.7152f, 0.0722f));
}

// Colour scaled so that its luminance l becomes ld. Black (l == 0) stays black; the ratio is
// capped so that c * ratio stays finite (c <= 1e18, ratio <= 1e18).
vec3 lumoScaleLuminance(vec3 c, float l, float ld) {
    return l > 0.0f ? c * min(ld / l, kLumoMaxRadiance) : vec3(0.0f);
}

// Reinhard et al. 2002, "Photographic Tone Reproduction for Digital Images", eq. 4:
// Ld = L (1 + L / Lwhite^2) / (1 + L). An infinite white point gives L / (1 + L).
float lumoReinhardLuminance(float l, float white) {
    const float white2 = max(white * white, 1e-30f);
    return min(l / (1.0f + l) * (1.0f + l / white2), kLumoMaxRadiance);
}

// Drago et al. 2003, "Adaptive Logarithmic Mapping For Displaying High Contrast Scenes", eq. 4,
// with Ldmax = 100 cd/m^2 so that Ldmax * 0.01 = 1:
//   Ld = 1 / log10(Lwmax + 1) * log(Lw + 1) / log(2 + 8 (Lw / Lwmax)^(log(b) / log(0.5))).
// lw and lwMax are normalised by the world adaptation luminance. The ratio of natural logs is
// the paper's logarithm to the base 2 + 8 (...). Lw = Lwmax gives exactly 1; luminance above
// Lwmax (a +Inf pixel, which statistics ignore) is treated as Lwmax.
float lumoDragoLuminance(float lw, float lwMax, float bias) {
    const float lMax = max(lwMax, 1e-30f);
    const float l = min(lw, lMax);
    if (l <= 0.0f) return 0.0f;
    const float exponent = log(bias) / log(0.5f);
    const float base = 2.0f + 8.0f * pow(l / lMax, exponent);
    const float leading = 1.0f / max(log(lMax + 1.0f) / log(10.0f), 1e-30f);
    return min(leading * log(l + 1.0f) / log(base), kLumoMaxRadiance);
}

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": x (2.51 x + 0.03) / (x (2.43 x + 0.59) +
// 0.14) per channel.
vec3 lumoAcesNarkowicz(vec3 x) {
    return (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
}

// Stephen Hill's fit of the ACES RRT + ODT (sRGB): input matrix (sRGB -> ACES AP1-like, with
// the RRT's saturation folded in), rational fit of the curve, output matrix back to sRGB.
// Matrices are column-major: each group of three numbers below is a column.
vec3 lumoAcesHill(vec3 colour) {
    const mat3 inputMatrix = mat3(0.59719f, 0.07600f, 0.02840f,  //
                                  0.35458f, 0.90834f, 0.13383f,  //
                                  0.04823f, 0.01566f, 0.83777f);
    const mat3 outputMatrix = mat3(1.60475f, -0.10208f, -0.00327f,  //
                                   -0.53108f, 1.10813f, -0.07276f,  //
                                   -0.07367f, -0.00605f, 1.07602f);
    const vec3 v = inputMatrix * colour;
    const vec3 a = v * (v + 0.0245786f) - 0.000090537f;
    const vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return outputMatrix * (a / b);
}

// Khronos PBR Neutral tone mapper (2024): a toe offset that keeps dark colours near their
// input, identity up to startCompression, then a hyperbolic compression of the peak channel
// and a desaturation towards the compressed peak.
vec3 lumoPbrNeutral(vec3 colour) {
    const float startCompression = 0.8f - 0.04f;
    const float desaturation = 0.15f;
    const float x = min(colour.x, min(colour.y, colour.z));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    const vec3 c = colour - offset;
    const float peak = max(c.x, max(c.y, c.z));
    if (peak < startCompression) return c;
    const float d = 1.0f - startCompression;
    const float newPeak = 1.0f - d * d / (peak + d - startCompression);
    const float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
    return mix(c * (newPeak / peak), vec3(newPeak), g);
}

// sRGB transfer, IEC 61966-2-1: linear segment below the knee, 1.055 x^(1/2.4) - 0.055 above.
float lumoSrgbEncode(float x) {
    return x <= 0.0031308f ? 12.92f * x : 1.055f * pow(x, 1.0f / 2.4f) - 0.055f;
}

float lumoSrgbDecode(float x) {
    return x <= 0.04045f ? x / 12.92f : pow((x + 0.055f) / 1.055f, 2.4f);
}

// Display value in [0, 1] -> encoded value in [0, 1].
vec3 lumoEncode(vec3 c, int transfer, float gamma) {
    if (transfer == kLumoTransferSrgb)
        return vec3(lumoSrgbEncode(c.x), lumoSrgbEncode(c.y), lumoSrgbEncode(c.z));
    if (transfer == kLumoTransferGamma) return pow(c, vec3(1.0f / max(gamma, 1e-3f)));
    return c;
}

// Linear scene radiance -> display value in [0, 1], before the transfer function. The
// parameters are those of lumo::image::ToneMapParameters: luminances are after `scale`.
vec3 lumoToneCurve(vec3 radiance, int op, float scale, float logAverage, float key,
                   float whiteLuminance, float maxLuminance, float dragoBias) {
    const vec3 c = lumoSanitize3(radiance * scale);
    const float l = lumoLuminance(c);
    if (op == kLumoToneReinhard) {
        return lumoScaleLuminance(c, l, lumoReinhardLuminance(l, whiteLuminance));
    }
    if (op == kLumoTonePhotographic) {
        // Reinhard 2002 eq. 2: L = a / Lavg * Lw, with Lavg the log-average before exposure
        // (logAverage / scale), so that exposure multiplies the key a. The white point is
        // scaled likewise.
        const float a = key * scale / max(logAverage, 1e-30f);
        const float ld = lumoReinhardLuminance(min(a * l, kLumoMaxRadiance), a * whiteLuminance);
        return lumoScaleLuminance(c, l, ld);
    }
    if (op == kLumoToneDrago) {
        // Normalised by the world adaptation luminance before exposure (logAverage / scale),
        // so that exposure acts as the paper's exposure factor.
        const float adaptation = max(logAverage, 1e-30f);
        const float lw = min(l * scale / adaptation, kLumoMaxRadiance);
        const float lwMax = min(maxLuminance * scale / adaptation, kLumoMaxRadiance);
        return lumoScaleLuminance(c, l, lumoDragoLuminance(lw, lwMax, dragoBias));
    }
    if (op == kLumoToneAcesNarkowicz) return lumoAcesNarkowicz(c);
    if (op == kLumoToneAcesHill) return lumoAcesHill(c);
    if (op == kLumoTonePbrNeutral) return lumoPbrNeutral(c);
    return c;  // kLumoToneClamp (and unknown ids): clipped by the caller
}

// The entry point shared by the CPU and the GPU pass: linear radiance -> encoded value in
// [0, 1], finite for every input.
vec3 lumoToneMap(vec3 radiance, int op, float scale, float logAverage, float key,
                 float whiteLuminance, float maxLuminance, float dragoBias, int transfer,
                 float gamma) {
    const vec3 display = lumoSaturate3(lumoToneCurve(radiance, op, scale, logAverage, key,
                                                     whiteLuminance, maxLuminance, dragoBias));
    return lumoSaturate3(lumoEncode(display, transfer, gamma));
}
