// Image-based lighting from the environment (ImageLighting.h), beyond VRML97: added to the VRML
// lighting result of a lit surface when FrameSettings::ibl asks for it.
//   diffuse  = O_D E(n) / pi, E(n) = max((n, 1)^T M (n, 1), 0) per channel: the 9-coefficient
//              SH irradiance (Ramamoorthi & Hanrahan 2001, eq. 12; W m^-2 for radiance in
//              W sr^-1 m^-2), so a white Lambertian surface shows the radiance E / pi; with
//              LUMO_SH_ORDER != 2 (ImageLightingOptions::shOrder), E(n) = max(sum_lm E_lm
//              Y_lm(n), 0) over bands l <= LUMO_SH_ORDER instead, E_lm = A_l L_lm (eq. 6-7);
//   specular = P(R, r) (O_S A(n.v, r) + B(n.v, r)): the split-sum approximation (Karis 2013,
//              "Real Shading in Unreal Engine 4", image-based lighting) with P the
//              GGX-prefiltered radiance in the mirror direction R at roughness r (mip level
//              r (levels - 1)) and (A, B) the DFG table's scale and bias for Schlick's Fresnel
//              with F0 = specularColor. B does not vanish with F0 = 0: a default Material
//              (specularColor 0) keeps the Fresnel rim at grazing angles.
// Roughness from VRML's shininess s: the Blinn-Phong exponent e = 128 s of the VRML equation
// matches a microfacet alpha by alpha^2 = 2 / (e + 2) (the Phong-Beckmann correspondence of
// Walter et al. 2007, section 5.2: e = 2 alpha^-2 - 2, carried over to GGX), and Karis's
// roughness is r = sqrt(alpha): s = 1 gives r = (2 / 130)^(1/4) = 0.352, s = 0 gives r = 1.
const int kIblOff = 0;
const int kIblIrradiance = 1;
const int kIblIrradianceAndSpecular = 2;

#include "shBasis.glsl"

const int kIbl = LUMO_IBL;  // the program variant's ImageBasedLighting
const int kMatrixShOrder = 2;  // ImageLighting.h: the order kept as three matrices
uniform mat4 uIrradianceMatrices[3];   // red, green, blue; read at LUMO_SH_ORDER 2
uniform vec4 uIrradianceSh[kShCount];  // E_lm (RGB) at index l(l+1)+m; read at other orders
uniform float uPrefilteredMaxLevel;    // levels - 1 of the GGX chain
layout(binding = 4) uniform samplerCube uPrefiltered;
layout(binding = 5) uniform sampler2D uDfg;

// The 9-coefficient E(n) = (n, 1)^T M (n, 1) of a unit normal, unclamped.
vec3 shIrradianceMatrices(vec3 n) {
    const vec4 n1 = vec4(n, 1.0);
    return vec3(dot(n1, uIrradianceMatrices[0] * n1), dot(n1, uIrradianceMatrices[1] * n1),
                dot(n1, uIrradianceMatrices[2] * n1));
}

// E(n) = sum_lm E_lm Y_lm(n) over bands l <= kShOrder of a unit normal, unclamped.
vec3 shIrradianceSeries(vec3 n) {
    float y[kShCount];
    shBasis(n, y);
    vec3 e = vec3(0.0);
    for (int i = 0; i < kShCount; ++i) e += uIrradianceSh[i].rgb * y[i];
    return e;
}

// E(n) of a unit normal, clamped at 0 (the truncated series rings negative behind small bright
// sources).
vec3 shIrradiance(vec3 n) {
    return max(kShOrder == kMatrixShOrder ? shIrradianceMatrices(n) : shIrradianceSeries(n),
               vec3(0.0));
}

float iblRoughness(float shininess) {
    const float alphaSquared = 2.0 / (128.0 * shininess + 2.0);
    return sqrt(sqrt(alphaSquared));
}

// n: unit normal facing the viewer, v: unit toward the viewer; the colours are O_D and O_S.
vec3 imageLighting(vec3 n, vec3 v, vec3 diffuseColour, vec3 specularColour, float shininess) {
    if (kIbl == kIblOff) return vec3(0.0);
    vec3 result = diffuseColour * shIrradiance(n) * (1.0 / 3.14159265358979);
    if (kIbl == kIblIrradianceAndSpecular) {
        const float roughness = iblRoughness(shininess);
        const float nDotV = clamp(dot(n, v), 0.0, 1.0);
        const vec2 scaleBias = texture(uDfg, vec2(nDotV, roughness)).rg;
        const vec3 prefiltered =
            textureLod(uPrefiltered, reflect(-v, n), roughness * uPrefilteredMaxLevel).rgb;
        result += prefiltered * (specularColour * scaleBias.x + scaleBias.y);
    }
    return result;
}
