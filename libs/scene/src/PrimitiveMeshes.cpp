// Box, Sphere, Cylinder and Cone as ISO/IEC 14772-1 clauses 6.4, 6.43, 6.17 and 6.11 define their
// geometry and default texture mapping. All are centred on the origin with +Y as the axis, wind
// counter-clockwise seen from outside and carry outward unit normals.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "lumo/core/Check.h"
#include "lumo/scene/Tessellation.h"

namespace lumo::scene {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

std::uint32_t vertexCount(const TriangleMesh& mesh) {
    return static_cast<std::uint32_t>(mesh.positions.size());
}

void addVertex(TriangleMesh& mesh, glm::vec3 position, glm::vec3 normal, glm::vec2 texCoord) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
    mesh.texCoords.push_back(texCoord);
}

// A point on the unit circle of the XZ plane at texture parameter s: the spec's wrap starts at the
// back (-Z) and runs counter-clockwise seen from above (+Y), so s = 1/4 is at -X and s = 1/2 at +Z
// (6.17, 6.43).
glm::vec3 wrapDirection(float s) {
    const float angle = kTwoPi * s;
    return {-std::sin(angle), 0.0f, -std::cos(angle)};
}

// Exact directions at the quarter points, so the seam and the axes land on exact coordinates.
glm::vec3 wrapDirection(int i, int slices) {
    if (i == slices) return wrapDirection(0, slices);
    if (4 * i == slices) return {-1, 0, 0};
    if (2 * i == slices) return {0, 0, 1};
    if (4 * i == 3 * slices) return {1, 0, 0};
    if (i == 0) return {0, 0, -1};
    return wrapDirection(static_cast<float>(i) / static_cast<float>(slices));
}

// A disc cap at height y as a fan around its centre; the texture is the circle of the unit square
// centred on the cap with side 2 * radius. `top`: the cap faces +Y and reads upright when the top
// tilts towards +Z (t grows towards -Z); otherwise it faces -Y and reads upright when the top tilts
// towards -Z (t grows towards +Z), as 6.17 and 6.11 say.
void addCap(TriangleMesh& mesh, float radius, float y, bool top, int slices) {
    const glm::vec3 normal{0.0f, top ? 1.0f : -1.0f, 0.0f};
    const float tSign = top ? -1.0f : 1.0f;
    const std::uint32_t centre = vertexCount(mesh);
    addVertex(mesh, {0.0f, y, 0.0f}, normal, {0.5f, 0.5f});
    for (int i = 0; i < slices; ++i) {
        const glm::vec3 d = wrapDirection(i, slices);
        addVertex(mesh, {radius * d.x, y, radius * d.z}, normal,
                  {0.5f + 0.5f * d.x, 0.5f + 0.5f * tSign * d.z});
    }
    const auto n = static_cast<std::uint32_t>(slices);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t a = centre + 1 + i, b = centre + 1 + (i + 1) % n;
        // The wrap runs counter-clockwise seen from +Y, so (a, b) is counter-clockwise from above.
        if (top)
            mesh.triangles.push_back({centre, a, b});
        else
            mesh.triangles.push_back({centre, b, a});
    }
}

// Quads between rows of a (columns + 1)-wide vertex grid starting at `first`, row r below r + 1;
// the grid's s runs counter-clockwise seen from outside, so (s, t) order is outward-facing.
void addGridQuads(TriangleMesh& mesh, std::uint32_t first, int columns, int rows) {
    const auto width = static_cast<std::uint32_t>(columns + 1);
    for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rows); ++r) {
        for (std::uint32_t c = 0; c < static_cast<std::uint32_t>(columns); ++c) {
            const std::uint32_t a = first + r * width + c, b = a + 1, d = a + width, e = d + 1;
            mesh.triangles.push_back({a, b, e});
            mesh.triangles.push_back({a, e, d});
        }
    }
}

}  // namespace

TriangleMesh boxMesh(glm::vec3 size) {
    // Each face by its outward normal and the directions in which s and t grow, as figure 6.2
    // shows: the four sides upright seen from outside with +Y up, the top seen from above with -Z
    // up, the bottom seen from below with +Z up. s x t = normal, so (s, t) order is ccw outside.
    struct Face {
        glm::vec3 normal, sAxis, tAxis;
    };
    static constexpr Face kFaces[6] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // front
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // back
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // right
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // left
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // top
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // bottom
    };
    static constexpr glm::vec2 kCorners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const glm::vec3 half = 0.5f * size;
    TriangleMesh mesh;
    for (const Face& face : kFaces) {
        const std::uint32_t first = vertexCount(mesh);
        for (const glm::vec2 st : kCorners) {
            const glm::vec3 p = half * (face.normal + (2.0f * st.x - 1.0f) * face.sAxis +
                                        (2.0f * st.y - 1.0f) * face.tAxis);
            addVertex(mesh, p, face.normal, st);
        }
        mesh.triangles.push_back({first, first + 1, first + 2});
        mesh.triangles.push_back({first, first + 2, first + 3});
    }
    return mesh;
}

TriangleMesh sphereMesh(float radius, const TessellationQuality& quality) {
    const int slices = quality.slices, stacks = quality.stacks;
    LUMO_CHECK_GE(slices, 3);
    LUMO_CHECK_GE(stacks, 2);
    TriangleMesh mesh;
    mesh.slices = slices;
    mesh.stacks = stacks;
    // Rows 1 .. stacks-1 are rings of slices + 1 vertices (the seam is doubled for s = 0 and 1);
    // each pole is one vertex per slice, with s at the middle of its slice.
    const auto ring = [&](int row) { return static_cast<float>(row) / static_cast<float>(stacks); };
    const auto addPole = [&](bool north) {
        const glm::vec3 normal{0.0f, north ? 1.0f : -1.0f, 0.0f};
        for (int i = 0; i < slices; ++i) {
            const float s = (static_cast<float>(i) + 0.5f) / static_cast<float>(slices);
            addVertex(mesh, radius * normal, normal, {s, north ? 1.0f : 0.0f});
        }
    };
    addPole(false);
    const std::uint32_t firstRing = vertexCount(mesh);
    for (int row = 1; row < stacks; ++row) {
        // Latitude from -pi/2 (t = 0, south pole) to pi/2 (t = 1); exact at the equator.
        const float t = ring(row);
        const float latitude = std::numbers::pi_v<float> * (t - 0.5f);
        const float y = 2 * row == stacks ? 0.0f : std::sin(latitude);
        const float r = 2 * row == stacks ? 1.0f : std::cos(latitude);
        for (int i = 0; i <= slices; ++i) {
            const glm::vec3 d = wrapDirection(i, slices);
            const glm::vec3 normal{r * d.x, y, r * d.z};
            addVertex(mesh, radius * normal, normal,
                      {static_cast<float>(i) / static_cast<float>(slices), t});
        }
    }
    addPole(true);
    const auto width = static_cast<std::uint32_t>(slices + 1);
    const auto lastRing = firstRing + static_cast<std::uint32_t>(stacks - 2) * width;
    const std::uint32_t northPole = lastRing + width;
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(slices); ++i) {
        mesh.triangles.push_back({i, firstRing + i + 1, firstRing + i});
        mesh.triangles.push_back({northPole + i, lastRing + i, lastRing + i + 1});
    }
    addGridQuads(mesh, firstRing, slices, stacks - 2);
    return mesh;
}

TriangleMesh cylinderMesh(float radius, float height, bool side, bool top, bool bottom,
                          const TessellationQuality& quality) {
    const int slices = quality.slices;
    LUMO_CHECK_GE(slices, 3);
    const float half = 0.5f * height;
    TriangleMesh mesh;
    mesh.slices = slices;
    if (side) {
        const std::uint32_t first = vertexCount(mesh);
        for (int row = 0; row < 2; ++row) {
            for (int i = 0; i <= slices; ++i) {
                const glm::vec3 d = wrapDirection(i, slices);
                addVertex(
                    mesh, {radius * d.x, row == 0 ? -half : half, radius * d.z}, d,
                    {static_cast<float>(i) / static_cast<float>(slices), static_cast<float>(row)});
            }
        }
        addGridQuads(mesh, first, slices, 1);
    }
    if (top) addCap(mesh, radius, half, true, slices);
    if (bottom) addCap(mesh, radius, -half, false, slices);
    mesh.solid = true;
    return mesh;
}

TriangleMesh coneMesh(float bottomRadius, float height, bool side, bool bottom,
                      const TessellationQuality& quality) {
    const int slices = quality.slices;
    LUMO_CHECK_GE(slices, 3);
    const float half = 0.5f * height;
    TriangleMesh mesh;
    mesh.slices = slices;
    if (side) {
        // The side's normal leans up by the half-angle: (height * radial + bottomRadius * Y),
        // normalised. Each apex vertex takes the normal of the middle of its slice.
        const float length = std::hypot(height, bottomRadius);
        const float radial = height / length, up = bottomRadius / length;
        const std::uint32_t first = vertexCount(mesh);
        for (int i = 0; i <= slices; ++i) {
            const glm::vec3 d = wrapDirection(i, slices);
            addVertex(mesh, {bottomRadius * d.x, -half, bottomRadius * d.z},
                      {radial * d.x, up, radial * d.z},
                      {static_cast<float>(i) / static_cast<float>(slices), 0.0f});
        }
        const std::uint32_t apex = vertexCount(mesh);
        for (int i = 0; i < slices; ++i) {
            const float s = (static_cast<float>(i) + 0.5f) / static_cast<float>(slices);
            const glm::vec3 d = wrapDirection(s);
            addVertex(mesh, {0.0f, half, 0.0f}, {radial * d.x, up, radial * d.z}, {s, 1.0f});
        }
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(slices); ++i)
            mesh.triangles.push_back({first + i, first + i + 1, apex + i});
    }
    if (bottom) addCap(mesh, bottomRadius, -half, false, slices);
    mesh.solid = true;
    return mesh;
}

}  // namespace lumo::scene
