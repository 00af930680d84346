#include "lumo/raster/GpuScene.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <string>

#include "RgbaTexels.h"
#include "lumo/core/Check.h"
#include "lumo/envmap/Environment.h"
#include "lumo/image/Image.h"
#include "lumo/image/ImageOps.h"
#include "lumo/raster/CubeDirection.h"

namespace lumo::raster {
namespace {

gl::Wrap wrap(bool repeat) {
    return repeat ? gl::Wrap::Repeat : gl::Wrap::ClampToEdge;
}

// Mipmapped with options.maxAnisotropy (where GL offers it), or bilinear from level 0.
gl::SamplerDesc textureSampler(bool repeatS, bool repeatT, const GpuSceneOptions& options) {
    gl::SamplerDesc desc;
    desc.mipmaps = options.mipmaps;
    desc.wrapS = wrap(repeatS);
    desc.wrapT = wrap(repeatT);
    desc.maxAnisotropy = options.mipmaps ? options.maxAnisotropy : 1.0f;
    return desc;
}

GpuMesh uploadMesh(const scene::TriangleMesh& mesh, const std::string& label) {
    std::vector<MeshVertex> vertices(mesh.positions.size());
    GpuMesh gpu;
    gpu.hasColours = mesh.colors.size() == mesh.positions.size();
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        vertices[i].position = mesh.positions[i];
        vertices[i].normal = i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0, 0, 1);
        vertices[i].texCoord = i < mesh.texCoords.size() ? mesh.texCoords[i] : glm::vec2(0.0f);
        vertices[i].colour = gpu.hasColours ? mesh.colors[i] : glm::vec3(0.0f);
        gpu.objectBounds.extend(mesh.positions[i]);
    }
    gpu.vertices = gl::Buffer(label + " vertices", std::span<const MeshVertex>(vertices));
    gpu.indices = gl::Buffer(label + " indices", std::span<const glm::uvec3>(mesh.triangles));
    gpu.indexCount = static_cast<int>(mesh.triangles.size() * 3);
    gpu.vertexArray = gl::VertexArray(label);
    gpu.vertexArray.setAttribute({.location = 0, .components = 3, .offset = 0});
    gpu.vertexArray.setAttribute(
        {.location = 1, .components = 3, .offset = offsetof(MeshVertex, normal)});
    gpu.vertexArray.setAttribute(
        {.location = 2, .components = 2, .offset = offsetof(MeshVertex, texCoord)});
    gpu.vertexArray.setAttribute(
        {.location = 3, .components = 3, .offset = offsetof(MeshVertex, colour)});
    gpu.vertexArray.setVertexBuffer(0, gpu.vertices, 0, sizeof(MeshVertex));
    gpu.vertexArray.setIndexBuffer(gpu.indices, gl::IndexType::UnsignedInt);
    return gpu;
}

GpuLineSet uploadLines(const scene::LineSet& lines, const std::string& label) {
    GpuLineSet gpu;
    gpu.hasColours = lines.colors.size() == lines.positions.size();
    std::vector<float> vertices;
    vertices.reserve(lines.positions.size() * 6);
    for (std::size_t i = 0; i < lines.positions.size(); ++i) {
        const glm::vec3 c = gpu.hasColours ? lines.colors[i] : glm::vec3(0.0f);
        gpu.objectBounds.extend(lines.positions[i]);
        for (float v :
             {lines.positions[i].x, lines.positions[i].y, lines.positions[i].z, c.x, c.y, c.z})
            vertices.push_back(v);
    }
    gpu.vertexCount = static_cast<int>(lines.positions.size());
    gpu.vertices = gl::Buffer(label + " vertices", std::span<const float>(vertices));
    gpu.vertexArray = gl::VertexArray(label);
    gpu.vertexArray.setAttribute({.location = 0, .components = 3, .offset = 0});
    gpu.vertexArray.setAttribute({.location = 3, .components = 3, .offset = 3 * sizeof(float)});
    gpu.vertexArray.setVertexBuffer(0, gpu.vertices, 0, 6 * sizeof(float));
    if (!lines.segments.empty()) {
        gpu.indices = gl::Buffer(label + " indices", std::span<const glm::uvec2>(lines.segments));
        gpu.indexCount = static_cast<int>(lines.segments.size() * 2);
        gpu.vertexArray.setIndexBuffer(gpu.indices, gl::IndexType::UnsignedInt);
    }
    return gpu;
}

std::optional<GpuTexture> uploadImageTexture(const scene::Texture& texture,
                                             const GpuSceneOptions& options) {
    if (!texture.image || texture.image->empty()) return std::nullopt;
    const image::Image& img = *texture.image;
    GpuTexture gpu;
    gpu.use = img.channels() == 1 ? TextureUse::Modulate : TextureUse::Replace;
    gpu.hasAlpha = img.channels() == 4;
    gpu.texture = gl::Texture(texture.name, {.format = gl::TextureFormat::RGBA16F,
                                             .width = img.width(),
                                             .height = img.height(),
                                             .levels = 0});
    gpu.texture.upload({}, std::span<const float>(rgbaTexels(img, true)));
    gpu.texture.generateMipmaps();
    gpu.sampler =
        gl::Sampler(texture.name, textureSampler(texture.repeatS, texture.repeatT, options));
    return gpu;
}

// Six faces into one cube map of the largest face's size (others resized); a missing face is
// transparent black.
std::optional<gl::Texture> uploadFaces(
    const std::array<std::shared_ptr<const image::Image>, 6>& faces, const std::string& label,
    bool mipmapped) {
    int size = 0;
    for (const auto& face : faces)
        if (face && !face->empty()) size = std::max({size, face->width(), face->height()});
    if (size == 0) return std::nullopt;
    gl::Texture cube(label, {.kind = gl::TextureKind::CubeMap,
                             .format = gl::TextureFormat::RGBA16F,
                             .width = size,
                             .height = size,
                             .levels = mipmapped ? 0 : 1});
    for (int f = 0; f < 6; ++f) {
        const auto& face = faces[std::size_t(f)];
        std::vector<float> texels;
        if (!face || face->empty()) {
            texels.assign(std::size_t(size) * size * 4, 0.0f);
        } else if (face->width() != size || face->height() != size) {
            texels = rgbaTexels(image::resize(*face, size, size), false);
        } else {
            texels = rgbaTexels(*face, false);
        }
        cube.upload({.layer = f}, std::span<const float>(texels));
    }
    if (mipmapped) cube.generateMipmaps();
    return cube;
}

gl::Texture uploadEnvironment(const envmap::Environment& environment) {
    const int n = GpuScene::kEnvironmentFaceSize;
    gl::Texture cube("environment", {.kind = gl::TextureKind::CubeMap,
                                     .format = gl::TextureFormat::RGBA32F,
                                     .width = n,
                                     .height = n,
                                     .levels = 1});
    std::vector<float> texels(std::size_t(n) * n * 4);
    for (int f = 0; f < 6; ++f) {
        for (int y = 0; y < n; ++y) {
            for (int x = 0; x < n; ++x) {
                const glm::vec3 c = environment.radiance(
                    cubeDirection(f, (float(x) + 0.5f) / float(n), (float(y) + 0.5f) / float(n)));
                float* dst = texels.data() + (std::size_t(y) * n + x) * 4;
                dst[0] = c.r, dst[1] = c.g, dst[2] = c.b, dst[3] = 1.0f;
            }
        }
        cube.upload({.layer = f}, std::span<const float>(texels));
    }
    return cube;
}

}  // namespace

GpuLightKind gpuLightKind(const scene::Light& light) {
    switch (light.type) {
        case scene::LightType::Directional:
            return GpuLightKind::Directional;
        case scene::LightType::Point:
            return GpuLightKind::Point;
        case scene::LightType::Spot:
            // Outside [0, pi] the cosine would not order angles as lumoSpotFactor does (VRML
            // gives cutOffAngle [0, pi/2]; a file may not): the general kind then.
            return light.beamWidth >= light.cutOffAngle && light.cutOffAngle >= 0.0f &&
                           light.cutOffAngle <= std::numbers::pi_v<float>
                       ? GpuLightKind::HardEdgedSpot
                       : GpuLightKind::Spot;
    }
    LUMO_CHECK(false);
    return GpuLightKind::Directional;
}

GpuLight packLight(const scene::Light& light) {
    GpuLight out;
    out.colourIntensity = glm::vec4(light.color, light.intensity);
    out.positionType = glm::vec4(light.position, float(static_cast<int>(gpuLightKind(light))));
    out.directionAmbient = glm::vec4(light.direction, light.ambientIntensity);
    out.attenuationRadius = glm::vec4(light.attenuation, light.radius);
    out.spotAngles =
        glm::vec4(light.beamWidth, light.cutOffAngle, std::cos(light.cutOffAngle), 0.0f);
    return out;
}

GpuScene::GpuScene(const scene::RenderScene& scene, const GpuSceneOptions& options)
    : scene_(&scene), bounds_(sceneBounds(scene)) {
    meshes_.resize(scene.meshes.size());
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        if (!scene.meshes[i].triangles.empty())
            meshes_[i] = uploadMesh(scene.meshes[i], "mesh " + std::to_string(i));
    // Coarser cuts of the curved primitives' meshes (PrimitiveDetail.h). A primitive's mesh is
    // shared only by the Shapes of one geometry node (DEF/USE), so one Shape's solid serves.
    // Textured shapes keep the builder's mesh (Renderer), so a mesh only they draw gets none.
    meshCuts_.resize(scene.meshes.size());
    std::vector<bool> cutsDecided(scene.meshes.size(), false);
    for (const scene::Shape& shape : scene.shapes) {
        if (shape.mesh < 0 || shape.solid < 0 || shape.texture >= 0) continue;
        const auto m = std::size_t(shape.mesh);
        if (m >= scene.meshes.size() || cutsDecided[m] || !meshes_[m]) continue;
        cutsDecided[m] = true;
        const scene::Solid& solid = scene.solids[std::size_t(shape.solid)];
        if (!hasDetailCuts(solid, scene.meshes[m])) continue;
        GpuMeshCuts& cuts = meshCuts_[m];
        cuts.cuts = coarserCuts(scene.meshes[m]);
        for (const DetailCut& cut : cuts.cuts)
            cuts.meshes.push_back(
                uploadMesh(cutPrimitive(solid, cut),
                           "mesh " + std::to_string(m) + " cut " + std::to_string(cut.slices)));
    }
    lineSets_.resize(scene.lineSets.size());
    for (std::size_t i = 0; i < scene.lineSets.size(); ++i)
        if (!scene.lineSets[i].positions.empty())
            lineSets_[i] = uploadLines(scene.lineSets[i], "lines " + std::to_string(i));

    textures_.resize(scene.textures.size());
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        const scene::Texture& texture = scene.textures[i];
        if (texture.kind == scene::TextureKind::Image2D) {
            textures_[i] = uploadImageTexture(texture, options);
        } else if (auto cube = uploadFaces(texture.faces, texture.name, true)) {
            GpuTexture gpu;
            gpu.texture = std::move(*cube);
            // Trilinear without anisotropy: llvmpipe's anisotropic cube lookups scatter a
            // bright sun in the reflection into dots away from its mirror image.
            gl::SamplerDesc cubeDesc = textureSampler(false, false, options);
            cubeDesc.maxAnisotropy = 1.0f;
            gpu.sampler = gl::Sampler(texture.name, cubeDesc);
            gpu.cube = true;
            textures_[i] = std::move(gpu);
        }
    }

    // Lights, and per shape its scope-rule list followed by the headlights it lacks (Whitted.cpp).
    std::vector<GpuLight> packed;
    std::vector<std::uint32_t> headlights;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        packed.push_back(packLight(scene.lights[i]));
        if (scene.lights[i].isHeadlight) headlights.push_back(std::uint32_t(i));
    }
    if (packed.empty()) packed.emplace_back();
    lights_ = gl::Buffer("lights", std::span<const GpuLight>(packed));
    std::vector<std::uint32_t> indices;
    const auto byType = [&](std::uint32_t a, std::uint32_t b) {
        return gpuLightKind(scene.lights[a]) < gpuLightKind(scene.lights[b]);
    };
    for (const scene::Shape& shape : scene.shapes) {
        const std::size_t first = indices.size();
        lightOffsets_.push_back(static_cast<int>(first));
        for (std::uint32_t index : shape.lights)
            if (index < scene.lights.size()) indices.push_back(index);
        for (std::uint32_t index : headlights)
            if (std::find(shape.lights.begin(), shape.lights.end(), index) == shape.lights.end())
                indices.push_back(index);
        std::stable_sort(indices.begin() + std::ptrdiff_t(first), indices.end(), byType);
        lightCounts_.push_back(static_cast<int>(indices.size() - first));
    }
    shapeLights_.reserve(indices.size());
    for (const std::uint32_t index : indices) shapeLights_.push_back(packed[index]);
    if (indices.empty()) indices.push_back(0);
    lightIndices_ = gl::Buffer("light indices", std::span<const std::uint32_t>(indices));

    panorama_ = uploadFaces(scene.background.faces, "background panorama", false);
    if (scene.environment) environment_ = uploadEnvironment(*scene.environment);
    gl::SamplerDesc cubeDesc;
    cubeSampler_ = gl::Sampler("cube", cubeDesc);
}

}  // namespace lumo::raster
