// RenderScene: what both renderers consume (DESIGN.md, data flow). The SceneBuilder makes it from
// the node graph at one time t; neither renderer ever sees a VRML node.
//
// Units and frames: world space is VRML's (right-handed, +Y up, metres by convention). Shapes keep
// their geometry in object space with a worldFromObject matrix, so a mesh used by several shapes
// (DEF/USE) is stored once and the ray tracer can instance it. Colours are linear Rec.709.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace lumo::image {
class Image;
}
namespace lumo::envmap {
class Environment;
}

namespace lumo::scene {

// A triangle mesh in object space. Triangles wind counter-clockwise seen from the front (the side
// the normals point to), as VRML's default ccw TRUE; the builder flips ccw FALSE geometry.
struct TriangleMesh {
    std::vector<glm::vec3> positions;
    // One unit normal per vertex, always present (computed with creaseAngle where not given);
    // vertices are split where normals, texture coordinates or colours differ.
    std::vector<glm::vec3> normals;
    // Per vertex: the geometry's own or the spec's defaults (Tessellation.h).
    std::vector<glm::vec2> texCoords;
    // Per-vertex linear RGB (Color node, sRGB-free: VRML colours are used as given), or empty.
    std::vector<glm::vec3> colors;
    std::vector<glm::uvec3> triangles;
    // VRML `solid`: back faces may be culled (the ray tracer still intersects them).
    bool solid = true;
    // The curved primitives (Sphere, Cylinder, Cone) record the slices around their axis and
    // (Sphere) the stacks pole to pole they were cut into (Tessellation.h), so that a renderer
    // can cut the same primitive more coarsely where it is small on screen; 0 for other meshes.
    int slices = 0;
    int stacks = 0;

    std::size_t triangleCount() const { return triangles.size(); }
};

// Lines and points (IndexedLineSet, PointSet): drawn by the rasteriser, unlit, ignored by rays.
struct LineSet {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> colors;  // per vertex or empty (then the material's emissiveColor)
    // Pairs of indices into positions, one per segment; empty for a point set.
    std::vector<glm::uvec2> segments;
};

// VRML97 Material (ISO/IEC 14772-1 6.27), plus lumo's documented extensions for the ray tracer.
struct Material {
    glm::vec3 diffuseColor{0.8f};
    float ambientIntensity = 0.2f;
    glm::vec3 specularColor{0.0f};
    glm::vec3 emissiveColor{0.0f};
    // VRML's [0,1]; the Phong exponent is shininess * 128.
    float shininess = 0.2f;
    float transparency = 0.0f;
    // Extensions (0 and 1 leave VRML's equation unchanged): mirror reflectance and the index of
    // refraction of transparent parts.
    float reflectivity = 0.0f;
    float indexOfRefraction = 1.0f;
    // A Shape with an Appearance but no Material is unlit: colour = texture or (1,1,1).
    bool lit = true;
};

enum class TextureKind : std::uint8_t { Image2D, CubeMap };

// How texture coordinates are made: from the geometry, or by the paper's TexGen node / X3D's
// TextureCoordinateGenerator. SphereMap: Blinn-Newell sphere map from the eye-space reflection
// vector; CubeMap: the world-space reflection vector into a cube (Miller-Hoffman). The others
// are X3D's modes (ISO/IEC 19775-1 18.4.8), a 3D coordinate per pixel whose (x, y), after the
// textureTransform, index an Image2D texture and whose direction indexes a CubeMap texture;
// lumo/scene/TexGenModel.glsl, shared by both renderers, has their formulas. The values are
// that file's kLumoTexGen constants.
enum class TexGenMode : std::uint8_t {
    None,
    SphereMap,
    CubeMap,
    CameraSpaceNormal,      // CAMERASPACENORMAL
    CameraSpacePosition,    // CAMERASPACEPOSITION and COORD-EYE (the same coordinate)
    CameraSpaceReflection,  // CAMERASPACEREFLECTIONVECTOR
    Coord,                  // COORD
    SphereLocal,            // SPHERE-LOCAL
    SphereReflect,          // SPHERE-REFLECT
    SphereReflectLocal,     // SPHERE-REFLECT-LOCAL
};

// TextureCoordinateGenerator.parameter as the SPHERE-REFLECT modes read it.
struct TexGenParameters {
    float indexOfRefraction = 1.0f;  // parameter[0]; 1 (absent) gives the mirror direction
    glm::vec3 eye{0.0f};             // SPHERE-REFLECT-LOCAL: parameter[1..3], object space
};

struct Texture {
    TextureKind kind = TextureKind::Image2D;
    // The resolved file name (or "PixelTexture"), for messages.
    std::string name;
    // Image2D: linear float RGB or RGBA, rows top first (8-bit files already sRGB-decoded).
    std::shared_ptr<const image::Image> image;
    // CubeMap: faces in OpenGL order (+X, -X, +Y, -Y, +Z, -Z), each square and the same size.
    std::array<std::shared_ptr<const image::Image>, 6> faces;
    // HDRImageTexture / HDRICubeMapTexture exposure: a linear multiplier (DESIGN.md).
    float exposure = 1.0f;
    bool repeatS = true;
    bool repeatT = true;
    // From an HDR node (values may exceed 1) rather than an 8-bit file.
    bool isHdr = false;
};

// Analytic solids for the ray tracer, in their own frame (VRML's: centred at the origin, axis
// +Y). CSG nodes combine two solids; every solid has a transform to its parent's frame.
enum class SolidKind : std::uint8_t {
    Box,
    Sphere,
    Cylinder,
    Cone,
    Union,
    Intersection,
    Difference
};

struct Solid {
    SolidKind kind = SolidKind::Sphere;
    glm::mat4 parentFromSolid{1.0f};
    glm::vec3 boxSize{2.0f};  // Box: edge lengths
    float radius = 1.0f;      // Sphere, Cylinder; Cone: bottomRadius
    float height = 2.0f;      // Cylinder, Cone
    bool side = true, top = true, bottom = true;
    // CSG operations: indices into RenderScene::solids of the two operands.
    std::array<int, 2> operands{-1, -1};
    // Index into RenderScene::materials of a leaf solid (CSG children keep their appearance).
    int material = -1;
};

// One drawable: geometry, appearance and transform. Exactly one of mesh / lines is set.
struct Shape {
    int mesh = -1;   // index into RenderScene::meshes
    int lines = -1;  // index into RenderScene::lineSets
    // Index into RenderScene::solids when the geometry is an analytic primitive or CSG (the mesh
    // is then its tessellation, for the rasteriser and `lumo trace --tessellate`).
    int solid = -1;
    glm::mat4 worldFromObject{1.0f};
    int material = 0;  // index into RenderScene::materials
    int texture = -1;  // index into RenderScene::textures, -1 for none
    // TextureTransform as a 2D homogeneous matrix applied to (s, t, 1) (ISO/IEC 14772-1 6.53).
    glm::mat3 textureTransform{1.0f};
    TexGenMode texGen = TexGenMode::None;
    TexGenParameters texGenParameters;
    // Indices into RenderScene::lights of the lights that reach this shape: VRML's scope rule
    // (a DirectionalLight lights its siblings and their descendants; Point and Spot lights, and
    // X3D lights with global TRUE, light everything), already applied.
    std::vector<std::uint32_t> lights;
    // The file and DEF name (if any) of the Shape node, for messages and statistics.
    std::string name;
};

enum class LightType : std::uint8_t { Directional, Point, Spot };

// VRML97 lights (6.16 DirectionalLight, 6.36 PointLight, 6.45 SpotLight) in world space.
struct Light {
    LightType type = LightType::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float ambientIntensity = 0.0f;
    glm::vec3 position{0.0f};        // Point, Spot
    glm::vec3 direction{0, 0, -1};   // Directional, Spot: unit, the way the light travels
    glm::vec3 attenuation{1, 0, 0};  // Point, Spot: 1 / max(a0 + a1 d + a2 d^2, 1)
    float radius = 100.0f;           // Point, Spot: no light beyond (world units)
    float beamWidth = 1.570796f;     // Spot: radians, full intensity inside
    float cutOffAngle = 0.785398f;   // Spot: radians, none outside
    // The NavigationInfo headlight: a directional light along the bound camera's view.
    bool isHeadlight = false;
};

// The bound Viewpoint (6.53) in world space.
struct Camera {
    glm::vec3 position{0, 0, 10};
    // worldFromCamera rotation; the camera looks along its -Z with +Y up.
    glm::mat3 orientation{1.0f};
    // Radians, applied to the smaller image side (VRML: "the minimum of width and height").
    float fieldOfView = 0.785398f;
    std::string description;
    // NavigationInfo: visibilityLimit (0 = none) and the near clip from avatarSize[0] / 2.
    float visibilityLimit = 0.0f;
    float nearDistance = 0.125f;
};

// The nearest rotation to camera.orientation (a float mat3 is orthonormal to ~1e-7 only), by
// Gram-Schmidt keeping the view axis (-Z) exact, in double: both renderers aim their camera
// with it, so they agree on every ray and pixel centre.
glm::dmat3 worldFromCameraRotation(const Camera& camera);

// Background (6.5): sky and ground colour bands, and optionally six panorama images.
struct Background {
    std::vector<glm::vec3> skyColor{glm::vec3{0.0f}};
    std::vector<float> skyAngle;  // radians from the zenith, one fewer than skyColor
    std::vector<glm::vec3> groundColor;
    std::vector<float> groundAngle;  // radians from the nadir
    // Panorama faces in OpenGL cube order, empty pointers where no url loaded.
    std::array<std::shared_ptr<const image::Image>, 6> faces;
    // World direction -> the Background's own axes (its zenith is local +Y): the inverse of the
    // accumulated rotation of its ancestors. 6.5: sky, ground and panorama rotate with the
    // Background's coordinate system, but are not translated or scaled by it.
    glm::mat3 localFromWorld{1.0f};
};

enum class FogType : std::uint8_t { Linear, Exponential };

struct Fog {
    glm::vec3 color{1.0f};
    FogType type = FogType::Linear;
    float visibilityRange = 0.0f;  // 0: no fog
};

struct SceneStatistics {
    std::size_t shapes = 0;
    std::size_t triangles = 0;  // counted per Shape, so a USE'd mesh counts each time
    std::size_t lights = 0;     // without the headlight
    std::size_t textures = 0;
};

struct RenderScene {
    std::vector<TriangleMesh> meshes;
    std::vector<LineSet> lineSets;
    std::vector<Solid> solids;
    std::vector<Material> materials{Material{}};  // [0]: the default material
    std::vector<Texture> textures;
    std::vector<Shape> shapes;
    std::vector<Light> lights;
    Camera camera;
    Background background;
    Fog fog;
    // An HDR environment that lights the scene and shows where rays escape, when one was given
    // (`--env`, `--sky`); it replaces the Background for both renderers.
    std::shared_ptr<const envmap::Environment> environment;

    SceneStatistics statistics() const;
};

}  // namespace lumo::scene
