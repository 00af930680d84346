// The VRML97 lighting equation (ISO/IEC 14772-1, 4.14.4), per light, written once for the ray
// tracer (libs/trace/src/VrmlLighting.cpp includes this file inside a C++ namespace with GLM's
// double types and functions in scope) and the rasteriser (libs/raster's vertex and fragment
// shaders include it after `#version 450`). The shared subset of
// libs/image/include/lumo/image/ToneCurves.glsl, with one difference: the scalar and vector
// types are LumoReal and LumoVec3, which the includer names (GLSL: `#define LumoReal float`,
// `#define LumoVec3 vec3`; C++: `using LumoReal = double; using LumoVec3 = glm::dvec3;`), so
// that the ray tracer keeps its double precision; hence literals carry no suffix (float in GLSL,
// double in C++). Otherwise: int, bool, value parameters, `const` locals, if/else, ternaries,
// built-ins GLM also has; no preprocessor lines, `static`, `inline`, references or namespaces.
//
// Per light i (VrmlLighting.h gives the whole equation and the ray tracer's reading of it):
//   on_i attenuation_i spot_i I_L,i (I_ia O_D O_a + I_i O_D (N . L) + I_i O_S spec^(128 s))
// Written as O_D * lumoLightDiffuseWeight + lumoLightSpecular so that Gouraud shading can
// light a vertex with white and let a texture replace O_D per pixel (the equation is linear in
// O_D). spec is N . H with the half vector H = (L + V) / |L + V| (VRML's equation, Blinn 1977;
// kLumoSpecularBlinn) or R . V with R the mirror of L about N (Phong 1975; kLumoSpecularPhong,
// beyond VRML). Dot products clamp at 0; specular needs N . L > 0 and a non-zero O_S; a shadowed
// light keeps only its ambient term. 0^0 is 1 (shininess 0), as C++'s pow gives it.

const int kLumoSpecularBlinn = 0;
const int kLumoSpecularPhong = 1;

// spot_i for the angle (radians) between the spot direction and the light-to-point direction:
// 1 inside beamWidth, 0 at or beyond cutOffAngle, linear between; beamWidth >= cutOffAngle is a
// hard edge at cutOffAngle (6.45).
LumoReal lumoSpotFactor(LumoReal spotAngle, LumoReal beamWidth, LumoReal cutOffAngle) {
    if (spotAngle >= cutOffAngle) return 0.0;
    if (spotAngle <= beamWidth || beamWidth >= cutOffAngle) return 1.0;
    return (spotAngle - cutOffAngle) / (beamWidth - cutOffAngle);
}

// 1 / max(a0 + a1 d + a2 d^2, 1) at distance d (world units).
LumoReal lumoAttenuationFactor(LumoVec3 attenuation, LumoReal d) {
    return 1.0 / max(attenuation.x + attenuation.y * d + attenuation.z * d * d, 1.0);
}

// The factor of O_D: attenuation spot I_L (I_ia O_a + I_i max(N . L, 0) [unless shadowed]).
// n: unit normal facing the viewer, toLight: unit L.
LumoVec3 lumoLightDiffuseWeight(LumoVec3 lightColour, LumoReal intensity, LumoReal lightAmbient,
                                LumoReal attenuationSpot, LumoReal surfaceAmbient, LumoVec3 n,
                                LumoVec3 toLight, bool shadowed) {
    const LumoReal nDotL = dot(n, toLight);
    const LumoReal diffuse = !shadowed && nDotL > 0.0 ? intensity * nDotL : 0.0;
    return attenuationSpot * lightColour * (lightAmbient * surfaceAmbient + diffuse);
}

// The specular term: attenuation spot I_L I_i O_S spec^(128 shininess). v: unit toward the
// viewer.
LumoVec3 lumoLightSpecular(LumoVec3 lightColour, LumoReal intensity, LumoReal attenuationSpot,
                           LumoVec3 specular, LumoReal shininess, LumoVec3 n, LumoVec3 toLight,
                           LumoVec3 v, bool shadowed, int specularModel) {
    if (shadowed || dot(n, toLight) <= 0.0) return LumoVec3(0.0);
    if (!(specular.x > 0.0 || specular.y > 0.0 || specular.z > 0.0)) return LumoVec3(0.0);
    LumoReal cosine = 0.0;
    if (specularModel == kLumoSpecularPhong) {
        const LumoVec3 r = 2.0 * dot(n, toLight) * n - toLight;
        cosine = max(dot(r, v), 0.0);
    } else {
        const LumoVec3 h = toLight + v;
        const LumoReal len = length(h);
        if (!(len > 0.0)) return LumoVec3(0.0);
        cosine = max(dot(n, h / len), 0.0);
    }
    const LumoReal exponent = shininess * 128.0;
    const LumoReal highlight = exponent > 0.0 ? pow(cosine, exponent) : 1.0;
    return attenuationSpot * intensity * highlight * lightColour * specular;
}

// f0 of the fog term at distance d (world units) from the viewer, 1 meaning no fog: LINEAR
// (V - d) / V, EXPONENTIAL exp(-d / (V - d)), 0 at or beyond V = visibilityRange; V <= 0: no
// fog. exponential: FogType::Exponential.
LumoReal lumoFogFactor(bool exponential, LumoReal visibilityRange, LumoReal d) {
    if (visibilityRange <= 0.0) return 1.0;
    if (d >= visibilityRange) return 0.0;
    return exponential ? exp(-d / (visibilityRange - d)) : (visibilityRange - d) / visibilityRange;
}
