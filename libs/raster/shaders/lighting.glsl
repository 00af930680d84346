// The lights of a scene summed by the VRML97 equation of VrmlLightingModel.glsl, shared by the
// per-vertex (Gouraud) and per-pixel (Phong, flat) paths.
// The program variant's #defines (Renderer.cpp, SceneVariant) are constants here:
// LUMO_SHADING (ShadingMode), LUMO_SPECULAR_MODEL (SpecularModel), and the draw's lights:
//  - LUMO_LIGHT_COUNT >= 0: that many lights in the uniform array uLights (5 vec4 each, as
//    GpuLight), and LUMO_LIGHTS, a list of LUMO_LIGHT(index, type) naming each one's type, so
//    that each light's code is unrolled with only its type's path and constant uniform indices.
//    Mesa llvmpipe runs both sides of a branch under a mask, and its loads from a shader storage
//    buffer at an index that is not a compile-time uniform go lane by lane: a loop over a
//    buffer of lights cost 7 of the 13 ms of a frame of lights.x3dv (docs/RASTER.md, speed).
//  - LUMO_LIGHT_COUNT < 0 (shapes with more lights than Renderer::kMaxUnrolledLights): a loop
//    over the shape's slice of GpuScene's lights buffer, uLightOffset and uLightCount.
// LUMO_SPECULAR 0 (a Material whose specularColor is black, VRML's default) drops the specular
// term, which is then 0 (lumoLightSpecular), instead of computing it under a mask.
#define LumoReal float
#define LumoVec3 vec3
#include "VrmlLightingModel.glsl"

const int kShadingFlat = 0;
const int kShadingGouraud = 1;
const int kShadingPhong = 2;

// GpuLightKind (GpuScene.h).
const int kLightDirectional = 0;
const int kLightPoint = 1;
const int kLightSpot = 2;
const int kLightHardEdgedSpot = 3;  // beamWidth >= cutOffAngle: spot is 1 inside, 0 outside

struct Light {
    vec4 colourIntensity;
    vec4 positionType;
    vec4 directionAmbient;
    vec4 attenuationRadius;
    vec4 spotAngles;
};

const int kShading = LUMO_SHADING;
const int kSpecularModel = LUMO_SPECULAR_MODEL;
const bool kSpecular = LUMO_SPECULAR != 0;

// Adds one light's O_D factor and specular term at world point p, unit normal n facing the
// viewer, unit v toward the viewer. Light geometry as the ray tracer's lightGeometry
// (VrmlLighting.cpp): nothing beyond a Point or Spot light's radius.
void addLight(Light light, int type, vec3 p, vec3 n, vec3 v, float surfaceAmbient,
              vec3 specularColour, float shininess, inout vec3 diffuseWeight, inout vec3 specular) {
    vec3 toLight;
    float attenuationSpot = 1.0;
    if (type == kLightDirectional) {
        toLight = -normalize(light.directionAmbient.xyz);
    } else {
        const vec3 offset = light.positionType.xyz - p;
        const float distance = length(offset);
        if (distance > light.attenuationRadius.w) return;
        toLight = distance > 0.0 ? offset / distance : vec3(0.0, 1.0, 0.0);
        attenuationSpot = lumoAttenuationFactor(light.attenuationRadius.xyz, distance);
        if (type == kLightSpot || type == kLightHardEdgedSpot) {
            const float c = dot(-toLight, normalize(light.directionAmbient.xyz));
            // Hard edge: lumoSpotFactor is 0 where acos(c) >= cutOffAngle, i.e. where
            // c <= cos(cutOffAngle) (acos decreases), and 1 elsewhere; no acos per pixel.
            attenuationSpot *= type == kLightHardEdgedSpot
                                   ? (c > light.spotAngles.z ? 1.0 : 0.0)
                                   : lumoSpotFactor(acos(clamp(c, -1.0, 1.0)),
                                                    light.spotAngles.x, light.spotAngles.y);
        }
    }
    const vec3 colour = light.colourIntensity.rgb;
    const float intensity = light.colourIntensity.w;
    diffuseWeight += lumoLightDiffuseWeight(colour, intensity, light.directionAmbient.w,
                                            attenuationSpot, surfaceAmbient, n, toLight, false);
    if (kSpecular)
        specular += lumoLightSpecular(colour, intensity, attenuationSpot, specularColour,
                                      shininess, n, toLight, v, false, kSpecularModel);
}

#if LUMO_LIGHT_COUNT > 0
uniform vec4 uLights[5 * LUMO_LIGHT_COUNT];
#define LUMO_LIGHT(i, type)                                                                 \
    addLight(Light(uLights[5 * i], uLights[5 * i + 1], uLights[5 * i + 2], uLights[5 * i + 3], \
                   uLights[5 * i + 4]),                                                     \
             type, p, n, v, surfaceAmbient, specularColour, shininess, diffuseWeight, specular);
#elif LUMO_LIGHT_COUNT < 0
layout(std430, binding = 0) readonly buffer LightBuffer {
    Light lights[];
};
layout(std430, binding = 1) readonly buffer LightIndexBuffer {
    uint lightIndices[];
};
// This draw's lights: lightIndices[uLightOffset, uLightOffset + uLightCount).
uniform int uLightOffset;
uniform int uLightCount;
#endif

// Sums O_D's factor and the specular term over the draw's lights.
void sumLights(vec3 p, vec3 n, vec3 v, float surfaceAmbient, vec3 specularColour,
               float shininess, out vec3 diffuseWeight, out vec3 specular) {
    diffuseWeight = vec3(0.0);
    specular = vec3(0.0);
#if LUMO_LIGHT_COUNT > 0
    LUMO_LIGHTS
#elif LUMO_LIGHT_COUNT < 0
    for (int i = 0; i < uLightCount; ++i) {
        const Light light = lights[lightIndices[uLightOffset + i]];
        addLight(light, int(light.positionType.w + 0.5), p, n, v, surfaceAmbient,
                 specularColour, shininess, diffuseWeight, specular);
    }
#endif
}
