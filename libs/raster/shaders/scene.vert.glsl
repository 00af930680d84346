#version 450 core
// Meshes in world space; with Gouraud shading, the VRML lighting at each vertex (diffuse colour
// factored out, so that a texture can replace it per pixel).
#include "lighting.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;
layout(location = 3) in vec3 aColour;

uniform mat4 uWorldFromObject;
uniform mat3 uNormalFromObject;  // inverse transpose of worldFromObject's upper 3x3
uniform mat4 uClipFromWorld;
uniform vec3 uCameraPosition;
uniform float uAmbientIntensity;
uniform vec3 uSpecular;
uniform float uShininess;

// Only the outputs the variant's fragment shader reads (scene.frag.glsl): llvmpipe sets up and
// interpolates every varying of every triangle, which cost 17% of lights.x3dv's opaque pass.
out vec3 vWorldPosition;
out vec3 vNormal;
#if LUMO_TEXTURE_KIND != 0
out vec2 vTexCoord;
out vec3 vObjectPosition;  // for TexGen COORD and SPHERE-REFLECT-LOCAL
#endif
#if LUMO_VERTEX_COLOURS
out vec3 vColour;
#endif
#if LUMO_SHADING == 1  // kShadingGouraud
out vec3 vDiffuseWeight;
out vec3 vSpecular;
#endif

void main() {
    const vec4 world = uWorldFromObject * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vNormal = uNormalFromObject * aNormal;
#if LUMO_TEXTURE_KIND != 0
    vTexCoord = aTexCoord;
    vObjectPosition = aPosition;
#endif
#if LUMO_VERTEX_COLOURS
    vColour = aColour;
#endif
#if LUMO_SHADING == 1
    const vec3 v = normalize(uCameraPosition - world.xyz);
    vec3 n = normalize(vNormal);
    if (dot(n, v) < 0.0) n = -n;  // two-sided: the side the viewer sees
    sumLights(world.xyz, n, v, uAmbientIntensity, uSpecular, uShininess, vDiffuseWeight,
              vSpecular);
#endif
    gl_Position = uClipFromWorld * world;
}
