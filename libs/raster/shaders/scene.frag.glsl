#version 450 core
// One shape's surface by the ray tracer's local shading (Whitted.cpp): two-sided normals,
// texture or vertex colour replacing diffuseColor, TexGen sphere and cube maps, the VRML
// lighting per pixel (Phong, flat) or interpolated (Gouraud), Fog on lit shapes. Output is
// premultiplied: (1 - transparency) * colour, alpha 1 - transparency.
#include "lighting.glsl"

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vColour;
in vec3 vDiffuseWeight;
in vec3 vSpecular;

uniform vec3 uCameraPosition;
uniform mat3 uCameraFromWorld;
uniform int uShading;

uniform bool uLit;
uniform vec3 uDiffuse;
uniform float uAmbientIntensity;
uniform vec3 uSpecular;
uniform vec3 uEmissive;
uniform float uShininess;
uniform float uTransparency;
uniform bool uHasColours;

const int kTextureNone = 0;
const int kTextureModulate = 1;
const int kTextureReplace = 2;
const int kTexGenNone = 0;
const int kTexGenSphereMap = 1;
uniform int uTextureUse;
uniform bool uTextureIsCube;
uniform int uTexGen;
uniform mat3 uTextureTransform;
uniform float uTextureExposure;
layout(binding = 0) uniform sampler2D uTexture2D;
layout(binding = 1) uniform samplerCube uTextureCube;

uniform vec3 uFogColour;
uniform bool uFogExponential;
uniform float uFogRange;

layout(location = 0) out vec4 fragColour;

// Blinn-Newell sphere map of an eye-space reflection vector (TextureSampling.h).
vec2 sphereMapTexCoord(vec3 r) {
    const float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return m == 0.0 ? vec2(0.5) : r.xy / m + 0.5;
}

void main() {
    const vec3 p = vWorldPosition;
    const vec3 v = normalize(uCameraPosition - p);
    vec3 ng = normalize(cross(dFdx(p), dFdy(p)));
    if (dot(ng, v) < 0.0) ng = -ng;
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    if (dot(n, ng) < 0.0 || uShading == kShadingFlat) n = ng;
    const vec3 reflected = reflect(-v, n);

    bool coloured = uHasColours;
    vec3 colour = uHasColours ? vColour : vec3(1.0);
    float alpha = 1.0;
    if (uTextureUse != kTextureNone) {
        vec4 s;
        if (uTextureIsCube) {
            s = vec4(texture(uTextureCube, reflected).rgb, 1.0);
        } else if (uTexGen == kTexGenSphereMap) {
            s = texture(uTexture2D, sphereMapTexCoord(uCameraFromWorld * reflected));
        } else {
            s = texture(uTexture2D, (uTextureTransform * vec3(vTexCoord, 1.0)).xy);
        }
        s.rgb *= uTextureExposure;
        colour = uTextureUse == kTextureModulate ? (coloured ? colour : uDiffuse) * s.rgb : s.rgb;
        coloured = true;
        alpha = s.a;
    }

    vec3 local = colour;
    if (uLit) {
        const vec3 diffuse = coloured ? colour : uDiffuse;
        vec3 weight = vDiffuseWeight;
        vec3 specular = vSpecular;
        if (uShading != kShadingGouraud)
            sumLights(p, n, v, uAmbientIntensity, uSpecular, uShininess, weight, specular);
        local = uEmissive + diffuse * weight + specular;
        const float f0 = lumoFogFactor(uFogExponential, uFogRange, length(uCameraPosition - p));
        local = uFogColour * (1.0 - f0) + f0 * local;
    }
    const float opacity = 1.0 - clamp(1.0 - (1.0 - uTransparency) * alpha, 0.0, 1.0);
    fragColour = vec4(local * opacity, opacity);
}
