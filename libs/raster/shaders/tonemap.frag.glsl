#version 450 core
// The tone-mapping pass: each HDR texel through lumoToneMap (ToneCurves.glsl, the CPU's own
// code), parameters as lumo::image::resolveToneMapParameters gives them; or, with
// uLinearOutput, the radiance times uScale (2^EV) and nothing else, for HDR outputs.
#include "ToneCurves.glsl"

layout(binding = 0) uniform sampler2D uHdr;
uniform bool uLinearOutput;
uniform int uOperator;
uniform float uScale;
uniform float uLogAverage;
uniform float uKey;
uniform float uWhiteLuminance;
uniform float uMaxLuminance;
uniform float uDragoBias;
uniform int uTransfer;
uniform float uGamma;

layout(location = 0) out vec4 fragColour;

void main() {
    const vec4 hdr = texelFetch(uHdr, ivec2(gl_FragCoord.xy), 0);
    if (uLinearOutput) {
        fragColour = vec4(hdr.rgb * uScale, hdr.a);
        return;
    }
    fragColour = vec4(lumoToneMap(hdr.rgb, uOperator, uScale, uLogAverage, uKey, uWhiteLuminance,
                                  uMaxLuminance, uDragoBias, uTransfer, uGamma),
                      1.0);
}
