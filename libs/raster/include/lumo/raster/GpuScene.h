// GpuScene: a RenderScene uploaded once to GL: one interleaved vertex buffer and index buffer per
// mesh and line set, the lights and each shape's light list (its scope-rule list plus the
// headlight, as the ray tracer lights it) in shader storage buffers, 2D textures (RGBA16F,
// full mip chain, rows flipped so that GL's t = 0 is the image's bottom row as in VRML) and cube
// textures (faces in GL order, uploaded as stored: t = 0 is a face's top row, Camera.h's
// cubeFace table), the Background's panorama as a cube map with alpha 0 on missing faces, and an
// HDR environment, when the scene has one, resampled into a cube map. 2D textures are sampled
// trilinear with 16x anisotropy, cube textures trilinear (GpuSceneOptions::mipmaps).
// Needs a current context; destroy it before the context.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "lumo/gl/Buffer.h"
#include "lumo/gl/Sampler.h"
#include "lumo/gl/Texture.h"
#include "lumo/gl/VertexArray.h"
#include "lumo/raster/PrimitiveDetail.h"
#include "lumo/raster/ViewSetup.h"
#include "lumo/scene/RenderScene.h"

namespace lumo::raster {

// Vertex layout of every mesh: position, normal, texture coordinate, colour (zero when the mesh
// has no colours), 11 floats. Attribute locations 0..3.
struct MeshVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 texCoord;
    glm::vec3 colour;
};

struct GpuMesh {
    gl::Buffer vertices;
    gl::Buffer indices;
    gl::VertexArray vertexArray;
    int indexCount = 0;
    bool hasColours = false;
    Bounds objectBounds;
};

struct GpuLineSet {
    gl::Buffer vertices;  // position, colour: 6 floats
    gl::Buffer indices;
    gl::VertexArray vertexArray;
    int indexCount = 0;  // 0 for a point set (drawn as points)
    int vertexCount = 0;
    bool hasColours = false;
    Bounds objectBounds;
};

// How a shape's texture enters the lighting equation (VRML 4.14.4 table 4.5).
enum class TextureUse : int {
    None = 0,
    Modulate = 1,  // 1-channel image: intensity times the diffuse colour
    Replace = 2,   // RGB(A) image or cube map: replaces the diffuse colour
};

struct GpuTexture {
    gl::Texture texture;
    gl::Sampler sampler;
    TextureUse use = TextureUse::Replace;
    bool hasAlpha = false;  // a 4-channel image (blended as transparency)
    bool cube = false;
};

// What the shader computes for a light (lighting.glsl's kLight*): a SpotLight whose beamWidth is
// at least its cutOffAngle (VRML's defaults are) has a hard edge, spot = 1 inside the cone and 0
// outside: a comparison of cosines, where the ramp of a soft edge needs the angle (an acos).
enum class GpuLightKind { Directional = 0, Point = 1, Spot = 2, HardEdgedSpot = 3 };
inline constexpr int kGpuLightKinds = 4;
GpuLightKind gpuLightKind(const scene::Light& light);

// One light: the std430 layout of the lights buffer and the five vec4 of a draw's uLights
// uniform (lighting.glsl's Light).
struct GpuLight {
    glm::vec4 colourIntensity;    // rgb colour, intensity
    glm::vec4 positionType;       // world position, GpuLightKind
    glm::vec4 directionAmbient;   // direction of travel (as given; the shader normalises it),
                                  // ambientIntensity
    glm::vec4 attenuationRadius;  // a0 a1 a2, radius
    glm::vec4 spotAngles;         // beamWidth, cutOffAngle (radians), cos(cutOffAngle), 0
};

struct GpuSceneOptions {
    // Trilinear texture filtering (the default); false: bilinear from level 0 only, as the ray
    // tracer samples textures (TextureSampling.h), for comparisons with it.
    bool mipmaps = true;
    // The most anisotropy of mipmapped 2D textures (clamped to what GL offers; 1: trilinear
    // only). On Mesa llvmpipe 16x costs a fifth of lights.x3dv's opaque pass, for three small
    // textured cones (docs/BENCHMARKS.md).
    float maxAnisotropy = 16.0f;
};

// A curved primitive's coarser cuts (PrimitiveDetail.h), finest first: meshes[i] is cut as
// cuts[i] says (kept apart so that chooseCut reads the cuts as they are, with no copy a frame).
struct GpuMeshCuts {
    std::vector<DetailCut> cuts;
    std::vector<GpuMesh> meshes;
};

class GpuScene {
public:
    explicit GpuScene(const scene::RenderScene& scene, const GpuSceneOptions& options = {});

    const scene::RenderScene& scene() const { return *scene_; }
    const std::vector<std::optional<GpuMesh>>& meshes() const { return meshes_; }
    // Mesh i's coarser cuts, finest first, when it is a curved primitive's (hasDetailCuts of
    // the first shape that draws it); empty otherwise.
    const GpuMeshCuts& meshCuts(std::size_t mesh) const { return meshCuts_[mesh]; }
    const std::vector<std::optional<GpuLineSet>>& lineSets() const { return lineSets_; }
    const std::vector<std::optional<GpuTexture>>& textures() const { return textures_; }
    const gl::Buffer& lights() const { return lights_; }
    const gl::Buffer& lightIndices() const { return lightIndices_; }
    // Shape i's lights are lightIndices[lightOffsets[i], lightOffsets[i] + lightCounts[i]),
    // in GpuLightKind order: directional, point, spot, hard-edged spot (each kind in scope-rule
    // order).
    int lightOffset(std::size_t shape) const { return lightOffsets_[shape]; }
    int lightCount(std::size_t shape) const { return lightCounts_[shape]; }
    // The same lights, packed, in the same order: what a draw sets as uniforms.
    std::span<const GpuLight> shapeLights(std::size_t shape) const {
        return std::span<const GpuLight>(shapeLights_)
            .subspan(std::size_t(lightOffsets_[shape]), std::size_t(lightCounts_[shape]));
    }
    // Background panorama faces (alpha 0 where absent); null when the Background has none.
    const gl::Texture* panorama() const { return panorama_ ? &*panorama_ : nullptr; }
    // The environment as a cube map; null without one.
    const gl::Texture* environment() const { return environment_ ? &*environment_ : nullptr; }
    const gl::Sampler& cubeSampler() const { return cubeSampler_; }
    const Bounds& bounds() const { return bounds_; }

    // Texels per face edge of the environment's cube map.
    static constexpr int kEnvironmentFaceSize = 256;

private:
    const scene::RenderScene* scene_;
    std::vector<std::optional<GpuMesh>> meshes_;
    std::vector<GpuMeshCuts> meshCuts_;  // by mesh
    std::vector<std::optional<GpuLineSet>> lineSets_;
    std::vector<std::optional<GpuTexture>> textures_;
    gl::Buffer lights_;
    gl::Buffer lightIndices_;
    std::vector<int> lightOffsets_;
    std::vector<int> lightCounts_;
    std::vector<GpuLight> shapeLights_;  // packed lights in lightIndices' order
    std::optional<gl::Texture> panorama_;
    std::optional<gl::Texture> environment_;
    gl::Sampler cubeSampler_;
    Bounds bounds_;
};

GpuLight packLight(const scene::Light& light);

}  // namespace lumo::raster
