#include "lumo/trace/EmbreeScene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "lumo/core/Check.h"
#include "lumo/core/Error.h"

namespace lumo::trace {

// What the user-geometry callbacks need: the solid, the Shape's frames, and which Shape it is.
struct EmbreeScene::AnalyticGeometry {
    const CsgSolid* solid = nullptr;
    std::optional<PlacedSolid> leaf;  // the solid when it is a leaf: the fast path
    glm::dmat4 objectFromWorld{1.0};
    glm::dmat4 worldFromObject{1.0};
    glm::dmat3 worldNormalFromObject{1.0};
};

// The exact crossing of one ray's closest analytic hit so far, so the callbacks hand back more
// than Ng and (u, v). A leaf solid leaves its t and part only (leafGeometry set): the normal and
// texture coordinates of the one hit kept are worked out after the traversal. A CSG solid leaves
// its whole crossing (leafGeometry null).
struct EmbreeScene::AnalyticHit {
    double t = 0;
    const AnalyticGeometry* leafGeometry = nullptr;
    PartCrossing leaf;
    CsgCrossing crossing;  // world-space normal
};

// One ray's closest hit as Embree left it (a lane of a packet or a single ray), with the float
// ray Embree traced: the analytic callbacks solved that ray, so the surface is found on it too.
struct EmbreeScene::EmbreeHit {
    Ray floatRay;
    float tfar = 0;
    unsigned geomId = RTC_INVALID_GEOMETRY_ID, primId = 0, instId = RTC_INVALID_GEOMETRY_ID;
    float u = 0, v = 0;
};

namespace {

// Embree's intersect context extended with one AnalyticHit per ray of the query (the layout
// trick of Embree's tutorials: RTCIntersectContext first): a callback finds a ray's state by
// the ray's id, its lane in the query (0 for rtcIntersect1).
struct QueryContext {
    RTCIntersectContext rtc;
    EmbreeScene::AnalyticHit* lanes = nullptr;
    unsigned laneCount = 0;
};

[[noreturn]] void throwEmbree(RTCDevice device, const std::string& what) {
    const RTCError code = rtcGetDeviceError(device);
    throw Error("Embree: " + what + " failed (error code " + std::to_string(code) + ")");
}

void checkDevice(RTCDevice device, const char* what) {
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE) throwEmbree(device, what);
}

// Lane i of an N-ray packet as a lumo ray (N = 1: an RTCRay).
Ray laneRay(RTCRayN* r, unsigned n, unsigned i) {
    return Ray{{RTCRayN_org_x(r, n, i), RTCRayN_org_y(r, n, i), RTCRayN_org_z(r, n, i)},
               {RTCRayN_dir_x(r, n, i), RTCRayN_dir_y(r, n, i), RTCRayN_dir_z(r, n, i)}};
}

void analyticBounds(const RTCBoundsFunctionArguments* args) {
    const auto* g = static_cast<const EmbreeScene::AnalyticGeometry*>(args->geometryUserPtr);
    const Aabb box = transformBounds(g->worldFromObject, g->solid->bounds());
    // Round outward so the float box contains the double one.
    constexpr float kInf = std::numeric_limits<float>::infinity();
    args->bounds_o->lower_x = std::nextafter(static_cast<float>(box.min.x), -kInf);
    args->bounds_o->lower_y = std::nextafter(static_cast<float>(box.min.y), -kInf);
    args->bounds_o->lower_z = std::nextafter(static_cast<float>(box.min.z), -kInf);
    args->bounds_o->upper_x = std::nextafter(static_cast<float>(box.max.x), kInf);
    args->bounds_o->upper_y = std::nextafter(static_cast<float>(box.max.y), kInf);
    args->bounds_o->upper_z = std::nextafter(static_cast<float>(box.max.z), kInf);
}

const EmbreeScene::AnalyticGeometry& geometryOf(const void* userPtr) {
    return *static_cast<const EmbreeScene::AnalyticGeometry*>(userPtr);
}

// Calls f(std::integral_constant<unsigned, N>{}) for the N of an Embree callback (1, 4, 8 or
// 16), so that the lane loops below index the packet's fields with constants.
template <typename F>
void withPacketWidth(unsigned n, F&& f) {
    switch (n) {
        case 1:
            return f(std::integral_constant<unsigned, 1>{});
        case 4:
            return f(std::integral_constant<unsigned, 4>{});
        case 8:
            return f(std::integral_constant<unsigned, 8>{});
        default:
            LUMO_CHECK_EQ(n, 16u);
            return f(std::integral_constant<unsigned, 16>{});
    }
}

// The nearest crossing of ray r with the user geometry in tMin < t < tMax, if any: a leaf's t
// and part only (no interval lists, normals or texture coordinates per candidate), or a CSG
// solid's whole crossing with its normal in world space. Null out: whether there is one.
template <bool Leaf>
bool crossing(const EmbreeScene::AnalyticGeometry& g, const Ray& r, double tMin, double tMax,
              EmbreeScene::AnalyticHit* out) {
    if constexpr (Leaf) {
        const std::optional<PartCrossing> c = g.leaf->nearest(r, tMin, tMax);
        if (!c || !out) return c.has_value();
        out->t = c->t;
        out->leafGeometry = &g;
        out->leaf = *c;
    } else {
        std::optional<CsgCrossing> c =
            g.solid->firstCrossing(transformRay(g.objectFromWorld, r), tMin, tMax);
        if (!c || !out) return c.has_value();
        c->surface.normal = glm::normalize(g.worldNormalFromObject * c->surface.normal);
        out->t = c->surface.t;
        out->leafGeometry = nullptr;
        out->crossing = *c;
    }
    return true;
}

// Intersect callback (Leaf: the geometry's solid is a leaf): each valid lane's nearest crossing
// (object frame = world frame in units of t) becomes its closest hit so far.
template <bool Leaf>
void analyticIntersect(const RTCIntersectFunctionNArguments* args) {
    auto* context = reinterpret_cast<QueryContext*>(args->context);
    const EmbreeScene::AnalyticGeometry& g = geometryOf(args->geometryUserPtr);
    withPacketWidth(args->N, [&](auto width) {
        constexpr unsigned n = width;
        RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
        RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
        for (unsigned i = 0; i < n; ++i) {
            if (!args->valid[i]) continue;
            // The query's lane by the ray's id (fillPacket), not by i: where the device lacks
            // native packets of the query's width, Embree repacks the rays into narrower
            // packets (lane i of one of those is lane i + 8 of a 16-ray query, say).
            const unsigned id = RTCRayN_id(ray, n, i);
            LUMO_CHECK_LT(id, context->laneCount);
            EmbreeScene::AnalyticHit& lane = context->lanes[id];
            if (!crossing<Leaf>(g, laneRay(ray, n, i), RTCRayN_tnear(ray, n, i),
                                RTCRayN_tfar(ray, n, i), &lane))
                continue;
            RTCRayN_tfar(ray, n, i) = static_cast<float>(lane.t);
            RTCHitN_primID(hit, n, i) = args->primID;
            RTCHitN_geomID(hit, n, i) = args->geomID;
            RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
        }
    });
}

template <bool Leaf>
void analyticOccluded(const RTCOccludedFunctionNArguments* args) {
    const EmbreeScene::AnalyticGeometry& g = geometryOf(args->geometryUserPtr);
    withPacketWidth(args->N, [&](auto width) {
        constexpr unsigned n = width;
        for (unsigned i = 0; i < n; ++i) {
            if (args->valid[i] &&
                crossing<Leaf>(g, laneRay(args->ray, n, i), RTCRayN_tnear(args->ray, n, i),
                               RTCRayN_tfar(args->ray, n, i), nullptr))
                RTCRayN_tfar(args->ray, n, i) =
                    -std::numeric_limits<float>::infinity();  // occluded
        }
    });
}

// A triangle geometry of `mesh` with positions mapped by m.
RTCGeometry makeTriangles(RTCDevice device, const scene::TriangleMesh& mesh, const glm::dmat4& m) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    if (!vertices || !indices) throwEmbree(device, "allocating a triangle mesh");
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3 p(m * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0));
        vertices[3 * i + 0] = static_cast<float>(p.x);
        vertices[3 * i + 1] = static_cast<float>(p.y);
        vertices[3 * i + 2] = static_cast<float>(p.z);
    }
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            LUMO_CHECK_LT(mesh.triangles[i][k], mesh.positions.size());
            indices[3 * i + k] = mesh.triangles[i][k];
        }
    }
    rtcCommitGeometry(geometry);
    return geometry;
}

// The matrix that maps object normals to world normals: the inverse transpose of m's linear
// part, taken as its cofactor matrix (columns c1 x c2, c2 x c0, c0 x c1) times the sign of the
// determinant, which stays defined when m is singular (a zero scale flattening a mesh keeps the
// normal of the faces that are left).
glm::dmat3 normalMatrix(const glm::dmat4& m) {
    const glm::dvec3 c0(m[0]), c1(m[1]), c2(m[2]);
    const glm::dmat3 cofactor(glm::cross(c1, c2), glm::cross(c2, c0), glm::cross(c0, c1));
    const double det = glm::dot(c0, glm::cross(c1, c2));
    return det < 0 ? -cofactor : cofactor;
}

bool invertible(const glm::dmat4& m) {
    const double det = glm::determinant(glm::dmat3(m));
    return std::isfinite(det) && det != 0;
}

// Embree (Debian's build keeps its assertions) aborts on a ray with a non-finite component;
// such a ray, or one of zero direction, hits nothing.
bool validRay(const Ray& ray) {
    const glm::dvec3 o = ray.origin, d = ray.direction;
    return std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z) && std::isfinite(d.x) &&
           std::isfinite(d.y) && std::isfinite(d.z) && (d.x != 0 || d.y != 0 || d.z != 0);
}

RTCRayHit makeRayHit(const Ray& ray, double tMin, double tMax) {
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(ray.origin.x);
    rh.ray.org_y = static_cast<float>(ray.origin.y);
    rh.ray.org_z = static_cast<float>(ray.origin.z);
    rh.ray.dir_x = static_cast<float>(ray.direction.x);
    rh.ray.dir_y = static_cast<float>(ray.direction.y);
    rh.ray.dir_z = static_cast<float>(ray.direction.z);
    rh.ray.tnear = static_cast<float>(tMin);
    rh.ray.tfar = tMax >= static_cast<double>(std::numeric_limits<float>::max())
                      ? std::numeric_limits<float>::infinity()
                      : static_cast<float>(tMax);
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.flags = 0;
    rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

}  // namespace

EmbreeDevice::EmbreeDevice(const std::string& config)
    : device_(rtcNewDevice(config.empty() ? nullptr : config.c_str())) {
    if (!device_) throwEmbree(nullptr, "rtcNewDevice");
}
EmbreeDevice::~EmbreeDevice() {
    if (device_) rtcReleaseDevice(device_);
}
EmbreeDevice::EmbreeDevice(EmbreeDevice&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)) {}
EmbreeDevice& EmbreeDevice::operator=(EmbreeDevice&& other) noexcept {
    std::swap(device_, other.device_);
    return *this;
}

EmbreeSceneHandle::EmbreeSceneHandle(const EmbreeDevice& device)
    : scene_(rtcNewScene(device.get())) {
    if (!scene_) throwEmbree(device.get(), "rtcNewScene");
}
EmbreeSceneHandle::~EmbreeSceneHandle() {
    if (scene_) rtcReleaseScene(scene_);
}
EmbreeSceneHandle::EmbreeSceneHandle(EmbreeSceneHandle&& other) noexcept
    : scene_(std::exchange(other.scene_, nullptr)) {}
EmbreeSceneHandle& EmbreeSceneHandle::operator=(EmbreeSceneHandle&& other) noexcept {
    std::swap(scene_, other.scene_);
    return *this;
}

EmbreeScene::EmbreeScene(const scene::RenderScene& scene, Options options)
    : scene_(scene), device_(options.deviceConfig) {
    RTCDevice device = device_.get();
    LUMO_CHECK(options.packetWidth == 0 || options.packetWidth == 4 || options.packetWidth == 8 ||
               options.packetWidth == 16);
    packetWidth_ = options.packetWidth;
    if (packetWidth_ == 0) {
        packetWidth_ = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) ? 16
                       : rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)
                           ? 8
                           : 4;
    }
    top_ = std::make_unique<EmbreeSceneHandle>(device_);
    const std::size_t shapeCount = scene.shapes.size();
    normalFromObject_.resize(shapeCount);

    auto usesMesh = [&](const scene::Shape& s) {
        return s.mesh >= 0 && (s.solid < 0 || options.tessellate);
    };
    std::vector<int> meshUses(scene.meshes.size(), 0);
    // Embree inverts instance transforms, so a singular one is stored in world space instead.
    auto instanceable = [&](const scene::Shape& s) {
        return invertible(glm::dmat4(s.worldFromObject));
    };
    for (const scene::Shape& s : scene.shapes) {
        if (!usesMesh(s) || !instanceable(s)) continue;
        LUMO_CHECK_LT(static_cast<std::size_t>(s.mesh), scene.meshes.size());
        ++meshUses[static_cast<std::size_t>(s.mesh)];
    }
    meshScenes_.resize(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        if (meshUses[m] < 2 || scene.meshes[m].triangles.empty()) continue;
        meshScenes_[m] = std::make_unique<EmbreeSceneHandle>(device_);
        RTCGeometry g = makeTriangles(device, scene.meshes[m], glm::dmat4(1.0));
        rtcAttachGeometry(meshScenes_[m]->get(), g);
        rtcReleaseGeometry(g);
        rtcCommitScene(meshScenes_[m]->get());
        checkDevice(device, "building a shared mesh");
    }

    auto attach = [&](RTCGeometry g, int shape, int mesh) {
        const unsigned id = rtcAttachGeometry(top_->get(), g);
        rtcReleaseGeometry(g);
        if (geometries_.size() <= id) geometries_.resize(id + 1);
        geometries_[id] = GeometryRecord{shape, mesh};
    };
    for (std::size_t i = 0; i < shapeCount; ++i) {
        const scene::Shape& s = scene.shapes[i];
        const glm::dmat4 worldFromObject(s.worldFromObject);
        normalFromObject_[i] = normalMatrix(worldFromObject);
        const int shape = static_cast<int>(i);
        if (s.solid >= 0 && !options.tessellate) {
            if (!invertible(worldFromObject)) continue;  // no volume left
            auto solid = std::make_unique<CsgSolid>(scene.solids, s.solid);
            if (solid->bounds().empty()) continue;
            auto data = std::make_unique<AnalyticGeometry>();
            data->solid = solid.get();
            data->worldFromObject = worldFromObject;
            data->objectFromWorld = glm::inverse(worldFromObject);
            data->worldNormalFromObject = normalFromObject_[i];
            RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
            rtcSetGeometryUserPrimitiveCount(g, 1);
            rtcSetGeometryUserData(g, data.get());
            rtcSetGeometryBoundsFunction(g, analyticBounds, nullptr);
            data->leaf = solid->placedLeaf(data->objectFromWorld, data->worldNormalFromObject);
            rtcSetGeometryIntersectFunction(
                g, data->leaf ? analyticIntersect<true> : analyticIntersect<false>);
            rtcSetGeometryOccludedFunction(
                g, data->leaf ? analyticOccluded<true> : analyticOccluded<false>);
            rtcCommitGeometry(g);
            attach(g, shape, -1);
            solids_.push_back(std::move(solid));
            analytic_.push_back(std::move(data));
        } else if (usesMesh(s)) {
            const auto m = static_cast<std::size_t>(s.mesh);
            if (scene.meshes[m].triangles.empty()) continue;
            if (meshScenes_[m] && instanceable(s)) {
                RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
                rtcSetGeometryInstancedScene(g, meshScenes_[m]->get());
                const glm::mat4 xfm(worldFromObject);
                rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &xfm[0][0]);
                rtcCommitGeometry(g);
                attach(g, shape, s.mesh);
                ++instances_;
            } else {
                attach(makeTriangles(device, scene.meshes[m], worldFromObject), shape, s.mesh);
                ++worldMeshes_;
            }
        }
    }
    rtcCommitScene(top_->get());
    checkDevice(device, "building the scene");
}

EmbreeScene::~EmbreeScene() = default;

void EmbreeScene::meshHit(TraceHit& hit, int shape, unsigned primId, float u, float v,
                          bool texCoord) const {
    const scene::Shape& s = scene_.shapes[static_cast<std::size_t>(shape)];
    const scene::TriangleMesh& mesh = scene_.meshes[static_cast<std::size_t>(s.mesh)];
    const glm::uvec3 tri = mesh.triangles[primId];
    const glm::dmat3& toWorld = normalFromObject_[static_cast<std::size_t>(shape)];
    // Embree's barycentrics: p = (1 - u - v) p0 + u p1 + v p2.
    const double w0 = 1.0 - u - v, w1 = u, w2 = v;
    hit.shape = shape;
    hit.material = s.material;
    const glm::dvec3 p0(mesh.positions[tri.x]), p1(mesh.positions[tri.y]),
        p2(mesh.positions[tri.z]);
    const glm::dvec3 ng = toWorld * glm::cross(p1 - p0, p2 - p0);
    const double ngLength = glm::length(ng);
    hit.geometricNormal = ngLength > 0 ? ng / ngLength : glm::dvec3(0, 1, 0);
    if (mesh.normals.size() == mesh.positions.size()) {
        const glm::dvec3 n = w0 * glm::dvec3(mesh.normals[tri.x]) +
                             w1 * glm::dvec3(mesh.normals[tri.y]) +
                             w2 * glm::dvec3(mesh.normals[tri.z]);
        const glm::dvec3 world = toWorld * n;
        const double len = glm::length(world);
        hit.shadingNormal = len > 0 ? world / len : hit.geometricNormal;
    } else {
        hit.shadingNormal = hit.geometricNormal;
    }
    if (texCoord && mesh.texCoords.size() == mesh.positions.size()) {
        hit.texCoord = w0 * glm::dvec2(mesh.texCoords[tri.x]) +
                       w1 * glm::dvec2(mesh.texCoords[tri.y]) +
                       w2 * glm::dvec2(mesh.texCoords[tri.z]);
    }
    if (mesh.colors.size() == mesh.positions.size()) {
        hit.hasColor = true;
        hit.color = static_cast<float>(w0) * mesh.colors[tri.x] +
                    static_cast<float>(w1) * mesh.colors[tri.y] +
                    static_cast<float>(w2) * mesh.colors[tri.z];
    }
}

EmbreeScene::EmbreeHit embreeHit(RTCRayHitN* rayHit, unsigned n, unsigned i) {
    RTCRayN* ray = RTCRayHitN_RayN(rayHit, n);
    RTCHitN* hit = RTCRayHitN_HitN(rayHit, n);
    return {laneRay(ray, n, i),        RTCRayN_tfar(ray, n, i),      RTCHitN_geomID(hit, n, i),
            RTCHitN_primID(hit, n, i), RTCHitN_instID(hit, n, i, 0), RTCHitN_u(hit, n, i),
            RTCHitN_v(hit, n, i)};
}

// Inlined into both queries: a call here cost the scalar query 3-5% (trace_mrays).
[[gnu::always_inline]] inline void EmbreeScene::finishHit(std::optional<TraceHit>& out,
                                                          const Ray& ray, const EmbreeHit& embree,
                                                          const AnalyticHit& analytic,
                                                          TexCoords texCoords) const {
    const unsigned topId = embree.instId != RTC_INVALID_GEOMETRY_ID ? embree.instId : embree.geomId;
    LUMO_CHECK_LT(topId, geometries_.size());
    const GeometryRecord& record = geometries_[topId];
    const scene::Shape& shape = scene_.shapes[static_cast<std::size_t>(record.shape)];
    const bool texCoord = texCoords == TexCoords::Always || shape.texture >= 0;
    // Filled in place: a TraceHit built aside and copied into the optional stalled on store
    // forwarding (perf: a quarter of the scalar query's samples before).
    TraceHit& hit = out.emplace();
    if (record.mesh >= 0) {
        meshHit(hit, record.shape, embree.primId, embree.u, embree.v, texCoord);
        hit.t = embree.tfar;
    } else {
        hit.t = analytic.t;
        hit.shape = record.shape;
        if (analytic.leafGeometry) {
            const PlacedSolid::Surface surface =
                analytic.leafGeometry->leaf->surfaceAt(embree.floatRay, analytic.leaf, texCoord);
            hit.geometricNormal = hit.shadingNormal = surface.normal;
            hit.texCoord = surface.texCoord;
            hit.solid = analytic.leafGeometry->leaf->solidIndex;
        } else {
            hit.geometricNormal = hit.shadingNormal = analytic.crossing.surface.normal;
            if (texCoord) hit.texCoord = analytic.crossing.texCoord;
            hit.solid = analytic.crossing.solid;
        }
        LUMO_CHECK_GE(hit.solid, 0);  // PlacedSolid::solidIndex is -1 unless placedLeaf set it
        const int leafMaterial = scene_.solids[static_cast<std::size_t>(hit.solid)].material;
        hit.material = leafMaterial >= 0 ? leafMaterial : shape.material;
    }
    hit.position = ray.at(hit.t);
}

std::optional<TraceHit> EmbreeScene::intersect(const Ray& ray, double tMin, double tMax,
                                               TexCoords texCoords) const {
    // One named result on every path, so that it is built in the caller's storage (NRVO):
    // built aside and copied, it stalled on store forwarding (perf: 3% of the query).
    std::optional<TraceHit> result;
    if (!validRay(ray) || !(tMin < tMax)) return result;
    AnalyticHit analytic;
    QueryContext context{{}, &analytic, 1};
    rtcInitIntersectContext(&context.rtc);
    RTCRayHit rh = makeRayHit(ray, tMin, tMax);
    rtcIntersect1(top_->get(), &context.rtc, &rh);
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        finishHit(result, ray, embreeHit(reinterpret_cast<RTCRayHitN*>(&rh), 1, 0), analytic,
                  texCoords);
    }
    return result;
}

bool EmbreeScene::occluded(const Ray& ray, double tMin, double tMax) const {
    if (!validRay(ray) || !(tMin < tMax)) return false;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh = makeRayHit(ray, tMin, tMax);
    rtcOccluded1(top_->get(), &context, &rh.ray);
    return rh.ray.tfar < 0;
}

namespace {

// Embree's packet types and queries by width.
template <int K>
struct Packet;
template <>
struct Packet<4> {
    using RayHit = RTCRayHit4;
    static constexpr auto intersect = rtcIntersect4;
    static constexpr auto occluded = rtcOccluded4;
};
template <>
struct Packet<8> {
    using RayHit = RTCRayHit8;
    static constexpr auto intersect = rtcIntersect8;
    static constexpr auto occluded = rtcOccluded8;
};
template <>
struct Packet<16> {
    using RayHit = RTCRayHit16;
    static constexpr auto intersect = rtcIntersect16;
    static constexpr auto occluded = rtcOccluded16;
};

// Rays [start, start + K) of `rays` (fewer at the end) as Embree's K-ray packet, each lane
// exactly the scalar query's RTCRayHit; lanes the scalar query would not trace are invalid (and
// hold a harmless ray).
template <int K>
void fillPacket(std::span<const RaySegment> rays, std::size_t start, int* valid,
                typename Packet<K>::RayHit& packet) {
    auto* rayHit = reinterpret_cast<RTCRayHitN*>(&packet);
    for (unsigned i = 0; i < static_cast<unsigned>(K); ++i) {
        const std::size_t index = start + i;
        const bool traced =
            index < rays.size() && validRay(rays[index].ray) && rays[index].tMin < rays[index].tMax;
        valid[i] = traced ? -1 : 0;
        const RaySegment harmless{Ray{}, 0, 1};
        const RaySegment& s = traced ? rays[index] : harmless;
        RTCRayHit one = makeRayHit(s.ray, s.tMin, s.tMax);
        one.ray.id = i;  // the lane, for the intersect callback (Embree keeps it when repacking)
        // RTCRay and a lane of RTCRayN hold the same twelve 4-byte fields in the same order
        // (rtcore_ray.h: field f of lane i at [f * N + i]).
        static_assert(sizeof(RTCRay) == 12 * 4);
        auto* lanes = reinterpret_cast<char*>(RTCRayHitN_RayN(rayHit, K));
        for (unsigned f = 0; f < 12; ++f)
            std::memcpy(lanes + 4 * (f * K + i), reinterpret_cast<const char*>(&one.ray) + 4 * f,
                        4);
        rtcCopyHitToHitN(RTCRayHitN_HitN(rayHit, K), &one.hit, K, i);
    }
}

}  // namespace

// The packet queries keep Embree's default context flags (incoherent): with
// RTC_INTERSECT_CONTEXT_FLAG_COHERENT, Debian's Embree 3.13.5 never returns from rtcOccluded16 on
// some packets of a scene with instances and user geometry (EmbreeSceneBatch_test's scene), and
// the flag gained nothing on the analytic bench scene (trace_mrays).
template <int K>
void EmbreeScene::intersectPackets(std::span<const RaySegment> rays,
                                   std::span<std::optional<TraceHit>> hits,
                                   TexCoords texCoords) const {
    for (std::size_t start = 0; start < rays.size(); start += K) {
        alignas(64) int valid[K];
        typename Packet<K>::RayHit packet;
        AnalyticHit lanes[K];
        fillPacket<K>(rays, start, valid, packet);
        QueryContext context{{}, lanes, K};
        rtcInitIntersectContext(&context.rtc);
        Packet<K>::intersect(valid, top_->get(), &context.rtc, &packet);
        const std::size_t count = std::min<std::size_t>(K, rays.size() - start);
        for (unsigned i = 0; i < count; ++i) {
            std::optional<TraceHit>& out = hits[start + i];
            const EmbreeHit embree = embreeHit(reinterpret_cast<RTCRayHitN*>(&packet), K, i);
            if (!valid[i] || embree.geomId == RTC_INVALID_GEOMETRY_ID) {
                out.reset();
                continue;
            }
            finishHit(out, rays[start + i].ray, embree, lanes[i], texCoords);
        }
    }
}

template <int K>
void EmbreeScene::occludedPackets(std::span<const RaySegment> rays,
                                  std::span<std::uint8_t> blocked) const {
    for (std::size_t start = 0; start < rays.size(); start += K) {
        alignas(64) int valid[K];
        typename Packet<K>::RayHit packet;
        fillPacket<K>(rays, start, valid, packet);
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        Packet<K>::occluded(valid, top_->get(), &context, &packet.ray);
        const std::size_t count = std::min<std::size_t>(K, rays.size() - start);
        for (unsigned i = 0; i < count; ++i)
            blocked[start + i] = valid[i] && packet.ray.tfar[i] < 0 ? 1 : 0;
    }
}

void EmbreeScene::intersect(std::span<const RaySegment> rays,
                            std::span<std::optional<TraceHit>> hits, TexCoords texCoords) const {
    LUMO_CHECK_EQ(rays.size(), hits.size());
    switch (packetWidth_) {
        case 16:
            return intersectPackets<16>(rays, hits, texCoords);
        case 8:
            return intersectPackets<8>(rays, hits, texCoords);
        default:
            return intersectPackets<4>(rays, hits, texCoords);
    }
}

void EmbreeScene::occluded(std::span<const RaySegment> rays,
                           std::span<std::uint8_t> blocked) const {
    LUMO_CHECK_EQ(rays.size(), blocked.size());
    switch (packetWidth_) {
        case 16:
            return occludedPackets<16>(rays, blocked);
        case 8:
            return occludedPackets<8>(rays, blocked);
        default:
            return occludedPackets<4>(rays, blocked);
    }
}

}  // namespace lumo::trace
