// Renderer: one frame of a GpuScene into an HDR offscreen target (linear radiance, RGBA16F or
// RGBA32F, with a Depth32F buffer): the background pass, the opaque shapes, then the transparent
// ones sorted back to front (by the view depth of their bounds' centre; each drawn back faces
// first, then front faces, since the ray tracer sees both surfaces of a transparent solid),
// blended over what is behind them as the ray tracer's refraction with indexOfRefraction 1 adds
// it. Line and point sets are drawn unlit, after the opaque shapes and before the transparent
// ones. Shapes with solid TRUE are back-face culled (VRML 6.42 allows it), others lit on both
// sides as the ray tracer lights them.
//
// Shading modes (the lecture's definitions):
//  - Flat: one normal per face (the geometric normal, from the screen-space derivatives of the
//    world position), lighting per pixel with it.
//  - Gouraud: the VRML equation per vertex with the vertex normal, interpolated; a texture
//    replaces the diffuse colour per pixel (the equation is linear in it).
//  - Phong (default): the normal interpolated, the equation per pixel: the mode measured against
//    the ray tracer (docs/RASTER.md).
// Specular: Blinn (VRML's half vector, N . H; the default and the ray tracer's) or Phong (the
// mirror vector, R . V), both with exponent 128 shininess (VrmlLightingModel.glsl).
// Image-based lighting (FrameSettings::ibl, ImageLighting.h, ibl.glsl) adds the environment's
// SH irradiance and optionally its GGX split-sum specular to lit surfaces, unoccluded.
// Not drawn: Material.reflectivity (mirror rays) and shadows.
// Each frame also records its DrawnRegion (ScreenCoverage.h): with a one-colour background, the
// screen rectangles of the shapes' bounds, outside which every pixel is the background, so that
// the tone map (ToneMapPass) reads only those.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "lumo/gl/Context.h"
#include "lumo/gl/FinishTimer.h"
#include "lumo/gl/Framebuffer.h"
#include "lumo/gl/Program.h"
#include "lumo/gl/ProgramVariants.h"
#include "lumo/gl/Texture.h"
#include "lumo/image/Image.h"
#include "lumo/raster/BackgroundPass.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/raster/ImageLighting.h"
#include "lumo/raster/ScreenCoverage.h"
#include "lumo/raster/ViewSetup.h"

namespace lumo::raster {

enum class ShadingMode { Flat = 0, Gouraud = 1, Phong = 2 };
enum class SpecularModel { Blinn = 0, Phong = 1 };
// Image-based lighting added to the VRML equation (beyond VRML97; ibl.glsl): off (VRML
// conformance), the SH irradiance alone, or with the GGX split-sum specular.
enum class ImageBasedLighting { Off = 0, Irradiance = 1, IrradianceAndSpecular = 2 };

struct FrameSettings {
    ShadingMode shading = ShadingMode::Phong;
    SpecularModel specular = SpecularModel::Blinn;
    // RGBA16F for display; RGBA32F where results are compared.
    gl::TextureFormat hdrFormat = gl::TextureFormat::RGBA16F;
    ImageBasedLighting ibl = ImageBasedLighting::Off;
    // The environment's lighting, made once per environment; required unless ibl is Off.
    const ImageLighting* imageLighting = nullptr;
    // Time each pass (Renderer::passTimings, gl::FinishTimer). Off by default: each pass then
    // waits for the GPU to finish (glFinish), which a display loop would not.
    bool timePasses = false;
    // Screen-adaptive detail of the curved primitives (PrimitiveDetail.h), Phong shading only:
    // each is drawn by the coarsest of its cuts whose outline stays within this many pixels of
    // the exact one (the builder's own 32 x 16 Sphere strays 0.67 pixels at 70 pixels of
    // radius, 1 pixel at 104); 0 draws the scene builder's meshes as they are (what comparisons
    // with the ray tracer's --tessellate mode need).
    float detailTolerancePixels = 1.0f;
};

// What each pass of one frame costs (gl::FinishTimer: wall clock and process CPU milliseconds
// from a glFinish before it to one after it, submission and GPU work): the clear and the
// background, the opaque shapes, the line and point sets, the transparent shapes.
struct PassTimings {
    gl::Elapsed background;
    gl::Elapsed opaque;
    gl::Elapsed lines;
    gl::Elapsed transparent;
    gl::Elapsed total() const {
        gl::Elapsed sum = background;
        sum += opaque;
        sum += lines;
        sum += transparent;
        return sum;
    }
};

class Renderer {
public:
    // Compiles the programs (throws lumo::Error at the GLSL file:line if one fails); scene
    // program variants other than the default one compile on first use. Keeps a copy of
    // `library`.
    explicit Renderer(const gl::ShaderLibrary& library);

    // Draws a frame and returns its HDR target (view.width x view.height), valid until the next
    // render.
    const gl::Texture& render(gl::StateCache& cache, const GpuScene& scene, const ViewSetup& view,
                              const FrameSettings& settings = {});

    // The last frame's radiance, RGB, top row first.
    image::Image readHdr() const;
    // The last frame's depth buffer (window depth in [0, 1], 1 where nothing was drawn).
    const gl::Texture& depth() const { return *depth_; }
    // Where the last frame differs from a one-colour background: what the tone map reads.
    const DrawnRegion& drawnRegion() const { return drawn_; }
    // Triangles the last frame drew (each mesh draw's, both passes of a transparent one).
    std::size_t trianglesDrawn() const { return trianglesDrawn_; }
    // The last frame's pass times when it was rendered with FrameSettings::timePasses, else empty.
    const std::optional<PassTimings>& passTimings() const { return passTimings_; }

    // Scene program variants compiled so far (one per SceneVariant drawn).
    std::size_t sceneProgramCount() const { return scenePrograms_.size(); }

    // What selects a variant of the scene program: the #defines of scene.*.glsl (LUMO_*), so that
    // each shape runs only its own path (Mesa llvmpipe executes both sides of a branch on a
    // uniform under a mask). Texture kind: 0 none, 1 2D, 2 cube.
    struct SceneVariant {
        ShadingMode shading = ShadingMode::Phong;
        SpecularModel specular = SpecularModel::Blinn;
        ImageBasedLighting ibl = ImageBasedLighting::Off;
        int textureKind = 0;
        int texGen = 0;  // scene::TexGenMode
        bool lit = true;
        bool specularColour = false;  // Material.specularColor is not black
        bool fog = false;
        bool vertexColours = false;  // the mesh has per-vertex colours (an interpolated varying)
        // The draw's lights by kind (GpuLightKind; GpuScene orders each shape's lights so), each
        // light's code unrolled for its kind (lighting.glsl); all -1 for more than
        // kMaxUnrolledLights: a loop over GpuScene's lights buffer.
        std::array<int, kGpuLightKinds> lightsOfType{};
        // ImageLighting::shOrder (LUMO_SH_ORDER of ibl.glsl); kMatrixShOrder without ibl.
        int shOrder = kMatrixShOrder;
        auto operator<=>(const SceneVariant&) const = default;
    };
    // Above this many lights a shape's program loops over the lights buffer instead.
    static constexpr int kMaxUnrolledLights = 8;

private:
    struct FrameContext {
        const GpuScene& gpu;
        const ViewSetup& view;
        const FrameSettings& settings;
    };

    void ensureTarget(int width, int height, gl::TextureFormat format);
    // The variant's program with this frame's uniforms set (compiled on first use).
    const gl::Program& sceneProgram(const SceneVariant& variant, const FrameContext& frame);
    // The variant, compiled on first use; its mark: the last frame whose uniforms it holds.
    gl::ProgramVariants<SceneVariant>::Variant& compiledVariant(const SceneVariant& variant);
    void drawShape(gl::StateCache& cache, const FrameContext& frame, std::size_t shapeIndex,
                   const gl::PipelineState& state);

    gl::ShaderLibrary library_;
    gl::ProgramVariants<SceneVariant> scenePrograms_;
    std::uint64_t frame_ = 0;
    gl::Program linesProgram_;
    BackgroundPass background_;
    std::optional<gl::Texture> colour_;
    std::optional<gl::Texture> depth_;
    gl::Framebuffer target_;
    const ImageLighting* imageLighting_ = nullptr;  // this frame's, set by render
    bool iblSpecular_ = false;                      // this frame's ibl reads the GGX chain
    bool specularImageLighting() const { return imageLighting_ && iblSpecular_; }
    std::optional<PassTimings> passTimings_;
    DrawnRegion drawn_;
    // This frame's mesh per shape (the builder's or a coarser cut; null for none).
    std::vector<const GpuMesh*> shapeMeshes_;
    std::size_t trianglesDrawn_ = 0;
};

}  // namespace lumo::raster
