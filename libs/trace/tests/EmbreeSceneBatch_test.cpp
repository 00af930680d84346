// EmbreeScene's batch queries (packets of 4, 8 and 16 rays) against its scalar queries: the same
// hit, bit for bit, for every ray of a scene with every analytic kind, a CSG solid, an instanced
// mesh and a world mesh, over incoherent rays, coherent bundles (whole packets on one solid) and
// rays the queries reject (NaN, infinite, zero direction, tMin >= tMax).
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "lumo/trace/EmbreeScene.h"

namespace lumo::trace {
namespace {

// A unit square in z = 0 with normals, texture coordinates and colours.
scene::TriangleMesh batchSquare() {
    scene::TriangleMesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.normals = {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, 0.6f, 0.8f}, {0, 0, 1}};
    m.texCoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

scene::Solid leafSolid(scene::SolidKind kind) {
    scene::Solid s;
    s.kind = kind;
    s.radius = 0.8f;
    s.height = 1.5f;
    s.boxSize = {1.2f, 0.9f, 1.4f};
    return s;
}

int addSolidShape(scene::RenderScene& rs, const scene::Solid& solid, const glm::mat4& m) {
    rs.solids.push_back(solid);
    scene::Shape shape;
    shape.solid = static_cast<int>(rs.solids.size()) - 1;
    shape.worldFromObject = m;
    rs.shapes.push_back(shape);
    return static_cast<int>(rs.shapes.size()) - 1;
}

glm::mat4 placedAt(glm::vec3 at, float degrees, glm::vec3 axis, glm::vec3 scale) {
    return glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), at), glm::radians(degrees), axis),
                      scale);
}

// Every analytic kind (a cylinder without its top, a cone with a material of its own), a CSG
// difference, a mesh used twice (instanced) and once (world space) behind everything. Shapes 4
// (CSG) and 1 (box) are textured.
scene::RenderScene batchScene() {
    scene::RenderScene rs;
    rs.materials.resize(3);
    scene::Texture texture;
    rs.textures.push_back(texture);
    addSolidShape(rs, leafSolid(scene::SolidKind::Sphere),
                  placedAt({0, 0, 0}, 20, {1, 0, 0}, {1, 1.5f, 0.8f}));
    addSolidShape(rs, leafSolid(scene::SolidKind::Box),
                  placedAt({3, 0, 0}, 35, {1, 1, 0}, {1, 1, 1}));
    scene::Solid openCylinder = leafSolid(scene::SolidKind::Cylinder);
    openCylinder.top = false;
    addSolidShape(rs, openCylinder, placedAt({-3, 0, 0}, -30, {0, 0, 1}, {1, 2, 1}));
    scene::Solid cone = leafSolid(scene::SolidKind::Cone);
    cone.material = 2;
    addSolidShape(rs, cone, placedAt({0, 3, 0}, 60, {1, 0, 1}, {1.5f, 1, 1}));
    // CSG: a sphere with a box bitten out of it.
    rs.solids.push_back(leafSolid(scene::SolidKind::Sphere));
    scene::Solid bite = leafSolid(scene::SolidKind::Box);
    bite.parentFromSolid = glm::translate(glm::mat4(1.0f), {0.6f, 0.4f, 0.5f});
    rs.solids.push_back(bite);
    scene::Solid difference;
    difference.kind = scene::SolidKind::Difference;
    difference.operands = {static_cast<int>(rs.solids.size()) - 2,
                           static_cast<int>(rs.solids.size()) - 1};
    const int csg = addSolidShape(rs, difference, placedAt({0, -3, 0}, 45, {0, 1, 0}, {1, 1, 1}));
    rs.shapes[static_cast<std::size_t>(csg)].texture = 0;
    rs.shapes[1].texture = 0;
    rs.shapes[1].material = 1;

    rs.meshes.push_back(batchSquare());
    for (const glm::mat4& m : {placedAt({3, 3, 0}, 40, {0, 1, 0}, {1, 1, 1}),
                               placedAt({-3, 3, 0}, -50, {1, 0, 0}, {1.5f, 1, 1})}) {
        scene::Shape shape;
        shape.mesh = 0;
        shape.worldFromObject = m;
        rs.shapes.push_back(shape);
    }
    scene::TriangleMesh wall = batchSquare();
    wall.colors.clear();
    rs.meshes.push_back(wall);
    scene::Shape back;
    back.mesh = 1;
    back.worldFromObject = placedAt({0, 0, -4}, 10, {1, 0, 0}, {8, 8, 1});
    back.texture = 0;
    rs.shapes.push_back(back);
    return rs;
}

std::uint64_t bitsOf(double x) {
    return std::bit_cast<std::uint64_t>(x);
}

bool sameBits(glm::dvec3 a, glm::dvec3 b) {
    return bitsOf(a.x) == bitsOf(b.x) && bitsOf(a.y) == bitsOf(b.y) && bitsOf(a.z) == bitsOf(b.z);
}

// "" when a and b are the same bit for bit, else the first field that differs.
std::string hitDifference(const std::optional<TraceHit>& a, const std::optional<TraceHit>& b) {
    if (a.has_value() != b.has_value()) return a ? "only the first hits" : "only the second hits";
    if (!a) return "";
    if (bitsOf(a->t) != bitsOf(b->t)) return "t";
    if (!sameBits(a->position, b->position)) return "position";
    if (!sameBits(a->geometricNormal, b->geometricNormal)) return "geometricNormal";
    if (!sameBits(a->shadingNormal, b->shadingNormal)) return "shadingNormal";
    if (bitsOf(a->texCoord.x) != bitsOf(b->texCoord.x) ||
        bitsOf(a->texCoord.y) != bitsOf(b->texCoord.y))
        return "texCoord";
    if (a->hasColor != b->hasColor || a->color != b->color) return "color";
    if (a->shape != b->shape || a->solid != b->solid || a->material != b->material)
        return "shape/solid/material";
    return "";
}

glm::dvec3 randomDirection(std::mt19937& rng) {
    std::normal_distribution<double> n;
    // One draw per statement: the order of a call's arguments is the compiler's choice, and
    // GCC and Clang differ, which would give the two builds different rays.
    const double x = n(rng);
    const double y = n(rng);
    const double z = n(rng);
    return glm::dvec3(x, y, z);
}

// Incoherent rays, then coherent bundles (16 x 16 from one eye), with every 7th to 11th ray made
// one the queries reject. 4000 + 7 rays: not a whole number of packets.
// 2000 random rays, then 16 x 16 bundles, two at each Shape; not a multiple of 16, so that the
// last packet is partial.
constexpr std::size_t kBatchRays = 6007;

std::vector<RaySegment> batchRays() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> box(-7, 7), unit(0, 1);
    std::vector<RaySegment> rays;
    for (int i = 0; i < 2000; ++i) {
        const double tMin = unit(rng) < 0.3 ? 2 * unit(rng) : 0;
        const double tMax = unit(rng) < 0.3 ? tMin + 6 * unit(rng) : 1e30;
        rays.push_back({{{box(rng), box(rng), box(rng)}, randomDirection(rng)}, tMin, tMax});
    }
    // Aimed at each Shape's centre in turn (batchScene).
    const glm::dvec3 centres[] = {{0, 0, 0},  {3, 0, 0}, {-3, 0, 0}, {0, 3, 0},
                                  {0, -3, 0}, {3, 3, 0}, {-3, 3, 0}, {0, 0, -4}};
    for (int bundle = 0; rays.size() < kBatchRays; ++bundle) {
        const double eyeX = box(rng);
        const double eyeY = box(rng);
        const glm::dvec3 eye(eyeX, eyeY, 8 + unit(rng));
        const glm::dvec3 target = centres[bundle % 8] + 0.3 * randomDirection(rng);
        const glm::dvec3 forward = glm::normalize(target - eye);
        const glm::dvec3 right = glm::normalize(glm::cross(forward, {0, 1, 0}));
        const glm::dvec3 up = glm::cross(right, forward);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                rays.push_back(
                    {{eye, forward + 0.02 * ((x - 7.5) * right + (y - 7.5) * up)}, 0.1, 1e30});
    }
    rays.resize(kBatchRays);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < rays.size(); ++i) {
        if (i % 7 == 3) rays[i].ray.origin.y = nan;
        if (i % 8 == 5) rays[i].ray.direction = glm::dvec3(0.0);
        if (i % 9 == 1) rays[i].ray.direction.z = -inf;
        if (i % 10 == 6) rays[i].tMax = rays[i].tMin;
        if (i % 11 == 2) rays[i].tMin = rays[i].tMax + 1;
    }
    return rays;
}

// A packet width, and the Embree device configuration it runs under: "isa=avx2" (no native
// 16-ray packets) makes Embree repack a 16-ray query into 8-ray packets, so that a callback's
// lane i is not the query's lane i.
struct PacketSetup {
    int width = 0;
    const char* deviceConfig = "";
};

class EmbreeSceneBatch : public testing::TestWithParam<PacketSetup> {
protected:
    static EmbreeScene::Options options() {
        EmbreeScene::Options o;
        o.packetWidth = GetParam().width;
        o.deviceConfig = GetParam().deviceConfig;
        return o;
    }
};

TEST_P(EmbreeSceneBatch, HitsAreTheScalarQueriesBitForBit) {
    const scene::RenderScene rs = batchScene();
    const EmbreeScene scene(rs, options());
    ASSERT_EQ(scene.packetWidth(), GetParam().width);
    ASSERT_EQ(scene.instanceCount(), 2);
    ASSERT_EQ(scene.worldMeshCount(), 1);
    const std::vector<RaySegment> rays = batchRays();
    for (TexCoords texCoords : {TexCoords::Always, TexCoords::WhereTextured}) {
        // Filled with a stale hit first: the batch must clear the misses.
        std::vector<std::optional<TraceHit>> hits(rays.size(), TraceHit{});
        scene.intersect(rays, hits, texCoords);
        std::vector<int> hitsPerShape(rs.shapes.size(), 0);
        int differences = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            const std::optional<TraceHit> scalar =
                scene.intersect(rays[i].ray, rays[i].tMin, rays[i].tMax, texCoords);
            const std::string difference = hitDifference(hits[i], scalar);
            if (!difference.empty() && ++differences <= 5)
                ADD_FAILURE() << "ray " << i << ": " << difference;
            if (scalar) ++hitsPerShape[static_cast<std::size_t>(scalar->shape)];
        }
        EXPECT_EQ(differences, 0);
        // Every Shape was hit, so every kind of geometry was compared.
        for (std::size_t s = 0; s < hitsPerShape.size(); ++s)
            EXPECT_GT(hitsPerShape[s], 20)
                << "shape " << s << " hit " << hitsPerShape[s] << " times";
    }
}

TEST_P(EmbreeSceneBatch, OcclusionIsTheScalarQueries) {
    const scene::RenderScene rs = batchScene();
    const EmbreeScene scene(rs, options());
    const std::vector<RaySegment> rays = batchRays();
    std::vector<std::uint8_t> blocked(rays.size(), 7);
    scene.occluded(rays, blocked);
    int count = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        EXPECT_EQ(blocked[i], scene.occluded(rays[i].ray, rays[i].tMin, rays[i].tMax) ? 1 : 0)
            << "ray " << i;
        count += blocked[i];
    }
    EXPECT_GT(count, 500);
    EXPECT_LT(count, 3500);
}

// Test names from the setup (not GoogleTest's default, the parameter's bytes, which hold a
// pointer: the names would differ between CTest's listing and the run).
std::string packetSetupName(const testing::TestParamInfo<PacketSetup>& info) {
    std::string name = "Width" + std::to_string(info.param.width);
    const std::string config = info.param.deviceConfig;
    if (!config.empty()) {
        name += "Under";
        for (char c : config)
            if (std::isalnum(static_cast<unsigned char>(c))) name += c;
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(PacketWidths, EmbreeSceneBatch,
                         testing::Values(PacketSetup{4}, PacketSetup{8}, PacketSetup{16},
                                         PacketSetup{16, "isa=avx2"}, PacketSetup{8, "isa=sse4.2"}),
                         packetSetupName);

TEST(EmbreeSceneTexCoords, WhereTexturedLeavesUntexturedShapesAtZero) {
    const scene::RenderScene rs = batchScene();
    const EmbreeScene scene(rs);
    const std::vector<RaySegment> rays = batchRays();
    std::vector<std::optional<TraceHit>> always(rays.size()), textured(rays.size());
    scene.intersect(rays, always, TexCoords::Always);
    scene.intersect(rays, textured, TexCoords::WhereTextured);
    int nonZeroUntextured = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        ASSERT_EQ(always[i].has_value(), textured[i].has_value());
        if (!always[i]) continue;
        const bool isTextured = rs.shapes[static_cast<std::size_t>(always[i]->shape)].texture >= 0;
        if (isTextured) {
            EXPECT_EQ(hitDifference(always[i], textured[i]), "") << "ray " << i;
            continue;
        }
        nonZeroUntextured += always[i]->texCoord != glm::dvec2(0.0);
        EXPECT_EQ(textured[i]->texCoord, glm::dvec2(0.0)) << "ray " << i;
        TraceHit withTexCoord = *textured[i];
        withTexCoord.texCoord = always[i]->texCoord;
        EXPECT_EQ(hitDifference(always[i], withTexCoord), "") << "ray " << i;
    }
    EXPECT_GT(nonZeroUntextured, 100);  // the untextured shapes do have texture coordinates
}

}  // namespace
}  // namespace lumo::trace
