// The ray tracer's acceleration structure: a RenderScene in Embree 3 (BVH over triangles,
// instances and user geometry).
//
// - A mesh used by more than one Shape becomes one Embree scene, instanced once per Shape with
//   its worldFromObject (RenderScene keeps DEF/USE meshes once); a mesh used once is transformed
//   to world space and stored directly.
// - A Shape with an analytic solid or CSG tree is Embree user geometry (bounds, intersect and
//   occluded callbacks, as Embree's user_geometry tutorial) evaluated exactly by CsgSolid, unless
//   Options::tessellate asks for the Shape's mesh instead.
// - Lines and points are ignored. A solid under a singular transform (a zero scale) is skipped:
//   it has no volume; a mesh under one is traced as the flattened surface it becomes.
// Queries are thread-safe. The RenderScene must outlive the EmbreeScene (hits read its meshes).
//
// Batch queries take many rays at once and hand them to Embree in packets (rtcIntersect16/8/4,
// rtcOccluded16/8/4) of packetWidth() rays: coherent rays (a tile's camera rays) share one BVH
// traversal, and the user-geometry callbacks solve the packet's rays on the solid they reach.
// Each ray's answer is the scalar query's, bit for bit, but for exact ties: the callbacks work
// on the same float ray Embree holds in either case and keep per-ray state. Where a ray meets
// two surfaces at the same float t (the edge two triangles share, hit exactly: a quad's
// diagonal seen head-on), which one is kept depends on the order traversal meets them, and
// Embree's packet and single-ray triangle tests break such ties differently; a packet may also
// fall back to single rays depending on its other rays. EmbreeSceneBatch_test's random and
// bundled rays meet no tie.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lumo/scene/RenderScene.h"
#include "lumo/trace/Csg.h"
#include "lumo/trace/Ray.h"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace lumo::trace {

// Move-only owners of an Embree device and scene (rtcRelease* on destruction).
class EmbreeDevice {
public:
    // `config`: Embree's device configuration string ("isa=avx2", ...; empty: its defaults).
    // Throws lumo::Error with Embree's message if no device can be made.
    explicit EmbreeDevice(const std::string& config = "");
    ~EmbreeDevice();
    EmbreeDevice(EmbreeDevice&& other) noexcept;
    EmbreeDevice& operator=(EmbreeDevice&& other) noexcept;
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;
    RTCDeviceTy* get() const { return device_; }

private:
    RTCDeviceTy* device_ = nullptr;
};

class EmbreeSceneHandle {
public:
    explicit EmbreeSceneHandle(const EmbreeDevice& device);
    ~EmbreeSceneHandle();
    EmbreeSceneHandle(EmbreeSceneHandle&& other) noexcept;
    EmbreeSceneHandle& operator=(EmbreeSceneHandle&& other) noexcept;
    EmbreeSceneHandle(const EmbreeSceneHandle&) = delete;
    EmbreeSceneHandle& operator=(const EmbreeSceneHandle&) = delete;
    RTCSceneTy* get() const { return scene_; }

private:
    RTCSceneTy* scene_ = nullptr;
};

// Which hits get TraceHit::texCoord. Shading reads it only on a Shape with a texture
// (SurfaceShading.cpp), so renderers ask for WhereTextured and save the texture mapping
// (an atan2 on quadrics) everywhere else.
enum class TexCoords : std::uint8_t {
    Always,
    WhereTextured,  // hits on a Shape with Shape::texture < 0 get texCoord (0, 0)
};

// The closest hit of a ray, in world space.
struct TraceHit {
    double t = 0;  // in units of |ray.direction|
    glm::dvec3 position{0.0};
    // Unit. Geometric: the triangle's counter-clockwise side, or the solid's outward normal.
    // Shading: the interpolated vertex normal (meshes) or the exact normal (solids). Neither is
    // flipped toward the ray.
    glm::dvec3 geometricNormal{0.0};
    glm::dvec3 shadingNormal{0.0};
    glm::dvec2 texCoord{0.0};
    glm::vec3 color{1.0f};  // per-vertex colour where hasColor
    bool hasColor = false;
    int shape = -1;     // index into RenderScene::shapes
    int solid = -1;     // the leaf of RenderScene::solids that was hit, -1 for meshes
    int material = -1;  // the leaf solid's material if it has one, else the Shape's
};

class EmbreeScene {
public:
    struct Options {
        // Trace the Shapes' tessellated meshes instead of their analytic solids.
        bool tessellate = false;
        // Rays per Embree packet in batch queries: 4, 8 or 16; 0 picks the widest the device
        // runs natively (RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED, ...), 4 if none.
        int packetWidth = 0;
        // Embree's device configuration (EmbreeDevice), e.g. "isa=avx2" to run a packet width
        // the CPU lacks natively, which Embree then repacks into narrower packets.
        std::string deviceConfig{};
    };
    // Throws lumo::Error if Embree fails (its error code and message).
    EmbreeScene(const scene::RenderScene& scene, Options options);
    explicit EmbreeScene(const scene::RenderScene& scene) : EmbreeScene(scene, Options{}) {}
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // The nearest hit with tMin < t < tMax. A ray with a NaN or infinite component or a zero
    // direction hits nothing (Embree would reject it).
    std::optional<TraceHit> intersect(const Ray& ray, double tMin, double tMax,
                                      TexCoords texCoords = TexCoords::Always) const;
    // Whether anything lies on the ray with tMin < t < tMax.
    bool occluded(const Ray& ray, double tMin, double tMax) const;

    // Batch queries: hits[i] = intersect(rays[i].ray, rays[i].tMin, rays[i].tMax, texCoords)
    // and blocked[i] = occluded(...) (1 or 0) for every i, the same bit for bit (see the top of
    // this file), traced in packets. The spans must be of one size; fastest when neighbouring
    // rays are coherent (as a tile's camera rays in scanline order).
    void intersect(std::span<const RaySegment> rays, std::span<std::optional<TraceHit>> hits,
                   TexCoords texCoords = TexCoords::Always) const;
    void occluded(std::span<const RaySegment> rays, std::span<std::uint8_t> blocked) const;
    int packetWidth() const { return packetWidth_; }

    // Statistics: Embree instances made (Shapes sharing a mesh), meshes stored in world space,
    // user geometries (analytic solids and CSG roots).
    int instanceCount() const { return instances_; }
    int worldMeshCount() const { return worldMeshes_; }
    int userGeometryCount() const { return static_cast<int>(analytic_.size()); }

    const scene::RenderScene& renderScene() const { return scene_; }

    struct AnalyticGeometry;  // user-geometry data (EmbreeScene.cpp)
    struct AnalyticHit;       // the exact crossing a callback kept for one ray (EmbreeScene.cpp)
    struct EmbreeHit;         // one ray's hit record as Embree left it (EmbreeScene.cpp)

private:
    struct GeometryRecord {
        int shape = -1;
        int mesh = -1;
    };
    // Fills hit (default-constructed, in the optional intersect() returns) for a triangle.
    void meshHit(TraceHit& hit, int shape, unsigned primId, float u, float v, bool texCoord) const;
    // Emplaces into out the hit of `ray` that Embree found (scalar and batch queries alike).
    void finishHit(std::optional<TraceHit>& out, const Ray& ray, const EmbreeHit& embree,
                   const AnalyticHit& analytic, TexCoords texCoords) const;
    template <int K>
    void intersectPackets(std::span<const RaySegment> rays, std::span<std::optional<TraceHit>> hits,
                          TexCoords texCoords) const;
    template <int K>
    void occludedPackets(std::span<const RaySegment> rays, std::span<std::uint8_t> blocked) const;

    const scene::RenderScene& scene_;
    EmbreeDevice device_;
    std::vector<std::unique_ptr<EmbreeSceneHandle>> meshScenes_;  // per mesh; null unless shared
    std::unique_ptr<EmbreeSceneHandle> top_;
    std::vector<GeometryRecord> geometries_;  // by geometry id in the top scene
    std::vector<std::unique_ptr<AnalyticGeometry>> analytic_;
    std::vector<std::unique_ptr<CsgSolid>> solids_;
    // Per shape: object to world normals (the inverse transpose of worldFromObject, as a signed
    // cofactor matrix so that singular transforms keep a direction; EmbreeScene.cpp).
    std::vector<glm::dmat3> normalFromObject_;
    int instances_ = 0;
    int worldMeshes_ = 0;
    int packetWidth_ = 4;
};

}  // namespace lumo::trace
