#version 450 core
// One shape's surface by the ray tracer's local shading (Whitted.cpp): two-sided normals,
// texture or vertex colour replacing diffuseColor, TexGen sphere and cube maps and X3D's
// TextureCoordinateGenerator modes (TexGenModel.glsl, shared with the ray tracer), the VRML
// lighting per pixel (Phong, flat) or interpolated (Gouraud), Fog on lit shapes. Output is
// premultiplied: (1 - transparency) * colour, alpha 1 - transparency.
// What differs between shapes' paths is fixed per program variant by #defines (Renderer.cpp,
// SceneVariant), so that the compiler removes the paths not taken: Mesa llvmpipe runs both sides
// of a branch on a uniform under an execution mask, which made every pixel pay for every TexGen
// mode, texture kind and the image-based lighting (docs/RASTER.md, speed).
#include "lighting.glsl"
#define LumoMat3 mat3
#include "TexGenModel.glsl"
#include "ibl.glsl"

// The varyings the variant reads (scene.vert.glsl writes only these).
in vec3 vWorldPosition;
in vec3 vNormal;
#if LUMO_TEXTURE_KIND != 0
in vec2 vTexCoord;
in vec3 vObjectPosition;
#else
const vec2 vTexCoord = vec2(0.0);
const vec3 vObjectPosition = vec3(0.0);
#endif
#if LUMO_VERTEX_COLOURS
in vec3 vColour;
#else
const vec3 vColour = vec3(1.0);
#endif
#if LUMO_SHADING == 1  // kShadingGouraud
in vec3 vDiffuseWeight;
in vec3 vSpecular;
#else
const vec3 vDiffuseWeight = vec3(0.0);
const vec3 vSpecular = vec3(0.0);
#endif

uniform vec3 uCameraPosition;
uniform mat3 uCameraFromWorld;
const bool kLit = LUMO_LIT != 0;  // Material.lit
uniform vec3 uDiffuse;
uniform float uAmbientIntensity;
uniform vec3 uSpecular;
uniform vec3 uEmissive;
uniform float uShininess;
uniform float uTransparency;
const bool kVertexColours = LUMO_VERTEX_COLOURS != 0;  // the mesh has a Color node

const int kTextureNone = 0;
const int kTextureModulate = 1;
const int kTextureReplace = 2;
const int kTextureKindNone = 0;
const int kTextureKind2D = 1;
const int kTextureKindCube = 2;
const int kTextureKind = LUMO_TEXTURE_KIND;
const int kTexGen = LUMO_TEXGEN;  // TexGenMode, kLumoTexGen* of TexGenModel.glsl
uniform int uTextureUse;          // kTextureModulate or kTextureReplace
uniform mat3 uObjectNormalFromWorld;  // transpose of worldFromObject's upper 3x3
uniform float uTexGenIndexOfRefraction;
uniform vec3 uTexGenEye;
uniform mat3 uTextureTransform;
uniform float uTextureExposure;
layout(binding = 0) uniform sampler2D uTexture2D;
layout(binding = 1) uniform samplerCube uTextureCube;

const bool kFog = LUMO_FOG != 0;  // visibilityRange > 0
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
    if (dot(n, ng) < 0.0 || kShading == kShadingFlat) n = ng;
    const vec3 reflected = reflect(-v, n);

    bool coloured = kVertexColours;
    vec3 colour = vColour;
    float alpha = 1.0;
    if (kTextureKind != kTextureKindNone) {
        vec4 s;
        const bool generated = lumoTexGenGenerates(kTexGen);
        const vec3 coordinate = lumoTexGenCoordinate(
            kTexGen, p, n, uCameraPosition, uCameraFromWorld, vObjectPosition,
            uObjectNormalFromWorld, uTexGenIndexOfRefraction, uTexGenEye);
        if (kTextureKind == kTextureKindCube) {
            s = vec4(texture(uTextureCube, generated ? coordinate : reflected).rgb, 1.0);
        } else if (kTexGen == kLumoTexGenSphereMap) {
            s = texture(uTexture2D, sphereMapTexCoord(uCameraFromWorld * reflected));
        } else {
            const vec2 st = generated ? coordinate.xy : vTexCoord;
            s = texture(uTexture2D, (uTextureTransform * vec3(st, 1.0)).xy);
        }
        s.rgb *= uTextureExposure;
        colour = uTextureUse == kTextureModulate ? (coloured ? colour : uDiffuse) * s.rgb : s.rgb;
        coloured = true;
        alpha = s.a;
    }

    vec3 local = colour;
    if (kLit) {
        const vec3 diffuse = coloured ? colour : uDiffuse;
        vec3 weight, specular;
        if (kShading == kShadingGouraud) {  // interpolated: the others leave them unread
            weight = vDiffuseWeight;
            specular = vSpecular;
        } else {
            sumLights(p, n, v, uAmbientIntensity, uSpecular, uShininess, weight, specular);
        }
        local = uEmissive + diffuse * weight + specular +
                imageLighting(n, v, diffuse, uSpecular, uShininess);
        if (kFog) {
            const float f0 =
                lumoFogFactor(uFogExponential, uFogRange, length(uCameraPosition - p));
            local = uFogColour * (1.0 - f0) + f0 * local;
        }
    }
    const float opacity = 1.0 - clamp(1.0 - (1.0 - uTransparency) * alpha, 0.0, 1.0);
    fragColour = vec4(local * opacity, opacity);
}
