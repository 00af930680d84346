#include "lumo/raster/Renderer.h"

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/packing.hpp>
#include <glm/matrix.hpp>

#include "lumo/core/Check.h"
#include "lumo/gl/DebugLog.h"
#include "lumo/gl/Draw.h"
#include "lumo/gl/FinishTimer.h"
#include "lumo/raster/Readback.h"
#include "lumo/raster/ScreenCoverage.h"

namespace lumo::raster {
namespace {

const scene::Material& shapeMaterial(const scene::RenderScene& scene, const scene::Shape& shape) {
    static const scene::Material kDefault{};
    return shape.material >= 0 && std::size_t(shape.material) < scene.materials.size()
               ? scene.materials[std::size_t(shape.material)]
               : kDefault;
}

const GpuTexture* shapeTexture(const GpuScene& gpu, const scene::Shape& shape) {
    if (shape.texture < 0 || std::size_t(shape.texture) >= gpu.textures().size()) return nullptr;
    const auto& texture = gpu.textures()[std::size_t(shape.texture)];
    return texture ? &*texture : nullptr;
}

bool isTransparent(const GpuScene& gpu, const scene::Shape& shape) {
    const GpuTexture* texture = shapeTexture(gpu, shape);
    return shapeMaterial(gpu.scene(), shape).transparency > 0.0f || (texture && texture->hasAlpha);
}

// LUMO_LIGHT_COUNT and LUMO_LIGHTS of lighting.glsl.
std::vector<gl::ShaderDefine> lightDefines(const std::array<int, kGpuLightKinds>& lightsOfType) {
    if (lightsOfType[0] < 0) return {{"LUMO_LIGHT_COUNT", "-1"}, {"LUMO_LIGHTS", ""}};
    std::string lights;
    int count = 0;
    for (int type = 0; type < kGpuLightKinds; ++type)
        for (int i = 0; i < lightsOfType[std::size_t(type)]; ++i, ++count)
            lights += "LUMO_LIGHT(" + std::to_string(count) + ", " + std::to_string(type) + ") ";
    return {{"LUMO_LIGHT_COUNT", std::to_string(count)}, {"LUMO_LIGHTS", lights}};
}

std::array<int, kGpuLightKinds> shapeLightTypes(const GpuScene& gpu, std::size_t shape) {
    const std::span<const GpuLight> lights = gpu.shapeLights(shape);
    std::array<int, kGpuLightKinds> counts{};
    if (lights.size() > std::size_t(Renderer::kMaxUnrolledLights)) {
        counts.fill(-1);
        return counts;
    }
    for (const GpuLight& light : lights) ++counts[std::size_t(light.positionType.w + 0.5f)];
    return counts;
}

std::vector<gl::ShaderDefine> sceneDefines(const Renderer::SceneVariant& v) {
    const auto define = [](const char* name, int value) {
        return gl::ShaderDefine{name, std::to_string(value)};
    };
    std::vector<gl::ShaderDefine> defines = lightDefines(v.lightsOfType);
    defines.insert(
        defines.end(),
        {define("LUMO_SHADING", static_cast<int>(v.shading)),
         define("LUMO_SPECULAR_MODEL", static_cast<int>(v.specular)),
         define("LUMO_IBL", static_cast<int>(v.ibl)), define("LUMO_TEXTURE_KIND", v.textureKind),
         define("LUMO_TEXGEN", v.texGen), define("LUMO_LIT", v.lit ? 1 : 0),
         define("LUMO_SPECULAR", v.specularColour ? 1 : 0), define("LUMO_FOG", v.fog ? 1 : 0),
         define("LUMO_VERTEX_COLOURS", v.vertexColours ? 1 : 0),
         define("LUMO_SH_ORDER", v.shOrder)});
    return defines;
}

gl::Program buildSceneProgram(const gl::ShaderLibrary& library,
                              const Renderer::SceneVariant& variant) {
    return gl::Program::build(library, "scene",
                              {{gl::ShaderStage::Vertex, "scene.vert.glsl"},
                               {gl::ShaderStage::Fragment, "scene.frag.glsl"}},
                              sceneDefines(variant));
}

// The value a target of `format` stores for `colour` (RGBA16F: rounded to half floats).
glm::vec3 storedColour(glm::vec3 colour, gl::TextureFormat format) {
    if (format != gl::TextureFormat::RGBA16F) return colour;
    for (int c = 0; c < 3; ++c) colour[c] = glm::unpackHalf1x16(glm::packHalf1x16(colour[c]));
    return colour;
}

// Each shape's mesh this frame: the builder's, or the coarsest cut within the tolerance
// (PrimitiveDetail.h); null for line sets and shapes without a mesh.
std::vector<const GpuMesh*> meshesToDraw(const GpuScene& gpu, const ViewSetup& view,
                                         const FrameSettings& settings) {
    // Gouraud and flat shading would show a cut's coarser faces in the lighting itself.
    const float tolerancePixels =
        settings.shading == ShadingMode::Phong ? settings.detailTolerancePixels : 0.0f;
    const scene::RenderScene& scene = gpu.scene();
    std::vector<const GpuMesh*> out(scene.shapes.size(), nullptr);
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const scene::Shape& shape = scene.shapes[i];
        if (shape.lines >= 0 || shape.mesh < 0 || !gpu.meshes()[std::size_t(shape.mesh)]) continue;
        const GpuMesh& base = *gpu.meshes()[std::size_t(shape.mesh)];
        out[i] = &base;
        const GpuMeshCuts& cuts = gpu.meshCuts(std::size_t(shape.mesh));
        // A textured primitive keeps its mesh: a coarser cut moves the texture under the pixels
        // by up to the tolerance, which a detailed texture shows (kings_head.wrl's crown).
        if (cuts.cuts.empty() || !(tolerancePixels > 0.0f) || shape.texture >= 0 || shape.solid < 0)
            continue;
        const float radius = scene.solids[std::size_t(shape.solid)].radius;
        const int chosen =
            chooseCut(cuts.cuts,
                      projectedRadiusPixels(view, shape.worldFromObject, base.objectBounds, radius),
                      tolerancePixels);
        if (chosen >= 0) out[i] = &cuts.meshes[std::size_t(chosen)];
    }
    return out;
}

DrawnRegion regionDrawn(const GpuScene& gpu, const ViewSetup& view, gl::TextureFormat format,
                        std::span<const GpuMesh* const> shapeMeshes) {
    ScreenCoverage coverage(view.width, view.height);
    DrawnRegion region;
    if (const std::optional<glm::vec3> colour = BackgroundPass::uniformColour(gpu)) {
        region.background = storedColour(*colour, format);
        const std::vector<scene::Shape>& shapes = gpu.scene().shapes;
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            const scene::Shape& shape = shapes[i];
            const Bounds* bounds = nullptr;
            if (shape.lines >= 0 && gpu.lineSets()[std::size_t(shape.lines)])
                bounds = &gpu.lineSets()[std::size_t(shape.lines)]->objectBounds;
            else if (shapeMeshes[i])
                bounds = &shapeMeshes[i]->objectBounds;
            if (bounds) coverage.add(view.clipFromWorld * shape.worldFromObject, *bounds);
        }
    } else {
        coverage.addWholeFrame();
    }
    region.rects = coverage.rects();
    return region;
}

}  // namespace

Renderer::Renderer(const gl::ShaderLibrary& library)
    : library_(library),
      linesProgram_(gl::Program::build(library, "lines",
                                       {{gl::ShaderStage::Vertex, "lines.vert.glsl"},
                                        {gl::ShaderStage::Fragment, "lines.frag.glsl"}})),
      background_(library) {
    // The default variant now, so that a shader error shows at construction.
    compiledVariant(SceneVariant{});
}

gl::ProgramVariants<Renderer::SceneVariant>::Variant& Renderer::compiledVariant(
    const SceneVariant& variant) {
    return scenePrograms_.get(
        variant, [&](const SceneVariant& v) { return buildSceneProgram(library_, v); });
}

const gl::Program& Renderer::sceneProgram(const SceneVariant& variant, const FrameContext& frame) {
    auto& entry = compiledVariant(variant);
    if (entry.mark == frame_) return entry.program;
    entry.mark = frame_;
    const gl::Program& p = entry.program;
    const ViewSetup& view = frame.view;
    const scene::Fog& fog = frame.gpu.scene().fog;
    p.setUniform("uClipFromWorld", view.clipFromWorld);
    p.setUniform("uCameraPosition", view.position);
    p.setUniform("uCameraFromWorld", glm::transpose(view.worldFromCamera));
    p.setUniform("uFogColour", fog.color);
    p.setUniform("uFogExponential", fog.type == scene::FogType::Exponential ? 1 : 0);
    p.setUniform("uFogRange", fog.visibilityRange);
    if (imageLighting_ && variant.shOrder == kMatrixShOrder) {
        for (int c = 0; c < 3; ++c)
            p.setUniform("uIrradianceMatrices[" + std::to_string(c) + "]",
                         imageLighting_->irradianceMatrices()[std::size_t(c)]);
    } else if (imageLighting_) {
        p.setUniform("uIrradianceSh",
                     std::span<const glm::vec4>(imageLighting_->irradianceShUniform()));
    }
    if (specularImageLighting())
        p.setUniform("uPrefilteredMaxLevel", float(imageLighting_->prefilteredLevels() - 1));
    return p;
}

void Renderer::ensureTarget(int width, int height, gl::TextureFormat format) {
    if (colour_ && colour_->desc().width == width && colour_->desc().height == height &&
        colour_->desc().format == format)
        return;
    colour_.emplace("hdr colour",
                    gl::TextureDesc{.format = format, .width = width, .height = height});
    depth_.emplace(
        "depth",
        gl::TextureDesc{.format = gl::TextureFormat::Depth32F, .width = width, .height = height});
    target_ = gl::Framebuffer("hdr target");
    target_.attachColour(0, *colour_);
    target_.attachDepth(*depth_);
    target_.check();
}

const gl::Texture& Renderer::render(gl::StateCache& cache, const GpuScene& gpu,
                                    const ViewSetup& view, const FrameSettings& settings) {
    const gl::ScopedDebugGroup group("raster frame");
    ensureTarget(view.width, view.height, settings.hdrFormat);
    PassTimings times;
    const auto timed = [&](gl::Elapsed& pass) { return settings.timePasses ? &pass : nullptr; };
    ++frame_;
    const FrameContext frame{gpu, view, settings};
    {
        const gl::FinishTimer pass(timed(times.background));
        gl::clear(cache, target_, {.clearColour = false});  // the background writes every pixel
        background_.draw(cache, target_, gpu, view);
    }

    const scene::RenderScene& scene = gpu.scene();
    linesProgram_.setUniform("uClipFromWorld", view.clipFromWorld);
    LUMO_CHECK(settings.ibl == ImageBasedLighting::Off || settings.imageLighting != nullptr);
    imageLighting_ = settings.ibl == ImageBasedLighting::Off ? nullptr : settings.imageLighting;
    iblSpecular_ = settings.ibl == ImageBasedLighting::IrradianceAndSpecular;
    LUMO_CHECK(!iblSpecular_ || imageLighting_->hasSpecular());

    std::vector<std::size_t> opaque, lineShapes;
    std::vector<std::pair<float, std::size_t>> transparent;  // view depth, shape
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const scene::Shape& shape = scene.shapes[i];
        if (shape.lines >= 0) {
            lineShapes.push_back(i);
        } else if (shape.mesh >= 0 && isTransparent(gpu, shape)) {
            const auto& mesh = gpu.meshes()[std::size_t(shape.mesh)];
            if (!mesh) continue;
            const glm::vec3 centre = 0.5f * (mesh->objectBounds.lower + mesh->objectBounds.upper);
            const glm::vec4 viewCentre =
                view.viewFromWorld * (shape.worldFromObject * glm::vec4(centre, 1.0f));
            transparent.emplace_back(viewCentre.z, i);  // more negative: farther
        } else if (shape.mesh >= 0) {
            opaque.push_back(i);
        }
    }
    shapeMeshes_ = meshesToDraw(gpu, view, settings);
    trianglesDrawn_ = 0;
    drawn_ = regionDrawn(gpu, view, settings.hdrFormat, shapeMeshes_);
    std::stable_sort(transparent.begin(), transparent.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    {
        const gl::FinishTimer pass(timed(times.opaque));
        for (const std::size_t i : opaque) {
            gl::PipelineState state;
            const bool solid = scene.meshes[std::size_t(scene.shapes[i].mesh)].solid;
            state.cull = solid ? gl::CullMode::Back : gl::CullMode::None;
            drawShape(cache, frame, i, state);
        }
    }
    {
        const gl::FinishTimer pass(timed(times.lines));
        for (const std::size_t i : lineShapes) drawShape(cache, frame, i, gl::PipelineState{});
    }
    {
        const gl::FinishTimer pass(timed(times.transparent));
        gl::PipelineState blended;
        blended.depthWrite = false;
        blended.blend = {.enabled = true,
                         .srcColour = gl::BlendFactor::One,
                         .dstColour = gl::BlendFactor::OneMinusSrcAlpha,
                         .srcAlpha = gl::BlendFactor::One,
                         .dstAlpha = gl::BlendFactor::OneMinusSrcAlpha};
        for (const auto& [depth, index] : transparent) {
            blended.cull = gl::CullMode::Front;  // back faces first
            drawShape(cache, frame, index, blended);
            blended.cull = gl::CullMode::Back;
            drawShape(cache, frame, index, blended);
        }
    }
    passTimings_.reset();
    if (settings.timePasses) passTimings_ = times;
    return *colour_;
}

void Renderer::drawShape(gl::StateCache& cache, const FrameContext& frame, std::size_t shapeIndex,
                         const gl::PipelineState& state) {
    const GpuScene& gpu = frame.gpu;
    const scene::RenderScene& scene = gpu.scene();
    const scene::Shape& shape = scene.shapes[shapeIndex];
    const scene::Material& material = shapeMaterial(scene, shape);
    if (shape.lines >= 0) {
        const auto& lines = gpu.lineSets()[std::size_t(shape.lines)];
        if (!lines) return;
        linesProgram_.setUniform("uWorldFromObject", shape.worldFromObject);
        linesProgram_.setUniform("uHasColours", lines->hasColours ? 1 : 0);
        linesProgram_.setUniform("uEmissive", material.emissiveColor);
        gl::PipelineState lineState = state;
        lineState.cull = gl::CullMode::None;
        const bool points = lines->indexCount == 0;
        gl::draw(cache, target_, lineState, linesProgram_, lines->vertexArray,
                 {.primitive = points ? gl::Primitive::Points : gl::Primitive::Lines,
                  .count = points ? lines->vertexCount : lines->indexCount});
        return;
    }
    const GpuMesh* mesh = shapeMeshes_[shapeIndex];
    if (!mesh) return;
    trianglesDrawn_ += std::size_t(mesh->indexCount / 3);
    const GpuTexture* texture = shapeTexture(gpu, shape);
    const SceneVariant variant{
        .shading = frame.settings.shading,
        .specular = frame.settings.specular,
        .ibl = imageLighting_ ? frame.settings.ibl : ImageBasedLighting::Off,
        .textureKind = texture ? (texture->cube ? 2 : 1) : 0,
        .texGen = texture ? static_cast<int>(shape.texGen) : 0,
        .lit = material.lit,
        // An unlit shape ignores lights and specularColor: one variant whatever they are.
        .specularColour =
            material.lit && glm::any(glm::greaterThan(material.specularColor, glm::vec3(0.0f))),
        .fog = scene.fog.visibilityRange > 0.0f,
        .vertexColours = mesh->hasColours,
        .lightsOfType =
            material.lit ? shapeLightTypes(gpu, shapeIndex) : std::array<int, kGpuLightKinds>{},
        .shOrder = imageLighting_ && frame.settings.ibl != ImageBasedLighting::Off
                       ? imageLighting_->shOrder()
                       : kMatrixShOrder};
    const gl::Program& p = sceneProgram(variant, frame);
    p.setUniform("uWorldFromObject", shape.worldFromObject);
    p.setUniform("uNormalFromObject",
                 glm::mat3(glm::transpose(glm::inverse(glm::mat3(shape.worldFromObject)))));
    p.setUniform("uDiffuse", material.diffuseColor);
    p.setUniform("uAmbientIntensity", material.ambientIntensity);
    p.setUniform("uSpecular", material.specularColor);
    p.setUniform("uEmissive", material.emissiveColor);
    p.setUniform("uShininess", material.shininess);
    p.setUniform("uTransparency", material.transparency);
    static_assert(sizeof(GpuLight) == 5 * sizeof(glm::vec4));
    const std::span<const GpuLight> lights = gpu.shapeLights(shapeIndex);
    if (variant.lightsOfType[0] >= 0) {
        p.setUniform("uLights",
                     std::span<const glm::vec4>(reinterpret_cast<const glm::vec4*>(lights.data()),
                                                5 * lights.size()));
    } else {
        p.setUniform("uLightOffset", gpu.lightOffset(shapeIndex));
        p.setUniform("uLightCount", gpu.lightCount(shapeIndex));
    }

    std::vector<gl::TextureBinding> textures;
    p.setUniform("uTextureUse", texture ? static_cast<int>(texture->use) : 0);
    if (texture) {
        const scene::Texture& source = scene.textures[std::size_t(shape.texture)];
        p.setUniform("uObjectNormalFromWorld", glm::transpose(glm::mat3(shape.worldFromObject)));
        p.setUniform("uTexGenIndexOfRefraction", shape.texGenParameters.indexOfRefraction);
        p.setUniform("uTexGenEye", shape.texGenParameters.eye);
        p.setUniform("uTextureTransform", shape.textureTransform);
        p.setUniform("uTextureExposure", source.exposure);
        textures.push_back(
            {static_cast<GLuint>(texture->cube ? 1 : 0), &texture->texture, &texture->sampler});
    }
    if (specularImageLighting()) {  // units 4 and 5: ibl.glsl
        textures.push_back(
            {4, &imageLighting_->prefiltered(), &imageLighting_->prefilteredSampler()});
        textures.push_back({5, &imageLighting_->dfg(), &imageLighting_->dfgSampler()});
    }
    const std::array<gl::BufferBinding, 2> buffers{
        {{GL_SHADER_STORAGE_BUFFER, 0, &gpu.lights()},
         {GL_SHADER_STORAGE_BUFFER, 1, &gpu.lightIndices()}}};
    const bool lightBuffers = variant.lightsOfType[0] < 0;
    gl::draw(cache, target_, state, p, mesh->vertexArray, {.count = mesh->indexCount},
             {.textures = textures,
              .buffers = lightBuffers ? std::span<const gl::BufferBinding>(buffers)
                                      : std::span<const gl::BufferBinding>()});
}

image::Image Renderer::readHdr() const {
    return readImage(*colour_, 3);
}

}  // namespace lumo::raster
