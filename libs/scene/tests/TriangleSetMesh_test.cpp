#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lumo/scene/Tessellation.h"

namespace lumo::scene {
namespace {

using Indices = std::vector<std::int32_t>;

// A bent strip of four points: (0,0,0) (1,0,0) (0,1,0) (1,1,1).
const std::vector<glm::vec3> kPoints = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}};

TriangleSetInput set(TriangleSetKind kind, bool indexed, const Indices& index = {},
                     const Indices& counts = {}) {
    TriangleSetInput input;
    input.kind = kind;
    input.coord = kPoints;
    input.indexed = indexed;
    input.index = index;
    input.counts = counts;
    return input;
}

TEST(TriangleSetMesh, TrianglesTakeThreeIndicesOrCoordsEach) {
    std::vector<std::string> warnings;
    const Indices index = {0, 1, 2, 2, 1, 3, 0};
    const TriangleSetInput indexed = set(TriangleSetKind::Triangles, true, index);
    EXPECT_EQ(triangleSetFaces(indexed, warnings), (Indices{0, 1, 2, -1, 2, 1, 3, -1}));
    EXPECT_EQ(warnings,
              (std::vector<std::string>{"1 index value(s) after the last whole triangle ignored"}));
    warnings.clear();
    EXPECT_EQ(triangleSetFaces(set(TriangleSetKind::Triangles, false), warnings),
              (Indices{0, 1, 2, -1}));
    EXPECT_EQ(warnings,
              (std::vector<std::string>{"1 coord value(s) after the last whole triangle ignored"}));
}

TEST(TriangleSetMesh, StripsAlternateWindingSoEveryTriangleFacesTheSameWay) {
    std::vector<std::string> warnings;
    const Indices index = {0, 1, 2, 3, -1, 3, 2, -1};
    EXPECT_EQ(triangleSetFaces(set(TriangleSetKind::Strips, true, index), warnings),
              (Indices{0, 1, 2, -1, 2, 1, 3, -1}));
    EXPECT_EQ(warnings, (std::vector<std::string>{"strip 1 has 2 vertices (3 needed); skipped"}));
    warnings.clear();
    EXPECT_EQ(triangleSetFaces(set(TriangleSetKind::Strips, false, {}, {4}), warnings),
              (Indices{0, 1, 2, -1, 2, 1, 3, -1}));
    EXPECT_TRUE(warnings.empty());
}

TEST(TriangleSetMesh, FansTurnAroundTheirFirstVertex) {
    std::vector<std::string> warnings;
    const Indices index = {3, 0, 1, 2};
    EXPECT_EQ(triangleSetFaces(set(TriangleSetKind::Fans, true, index), warnings),
              (Indices{3, 0, 1, -1, 3, 1, 2, -1}));
    EXPECT_EQ(triangleSetFaces(set(TriangleSetKind::Fans, false, {}, {3, 2}), warnings),
              (Indices{0, 1, 2, -1}));
    EXPECT_EQ(warnings, (std::vector<std::string>{
                            "fanCount[1] = 2 runs past the 4 coords; it and the rest skipped"}));
}

TEST(TriangleSetMesh, MadeNormalsAreSmoothWhenPerVertexAndFlatWhenNot) {
    std::vector<std::string> warnings;
    // Two triangles sharing the edge 1-2 at an angle: with shared indices, smooth normals give
    // vertices 1 and 2 one normal (4 vertices); face normals split them (6 vertices).
    const Indices index = {0, 1, 2, 2, 1, 3};
    TriangleSetInput input = set(TriangleSetKind::Triangles, true, index);
    const TriangleMesh smooth = triangleSetMesh(input, warnings);
    EXPECT_EQ(smooth.triangleCount(), 2u);
    EXPECT_EQ(smooth.positions.size(), 4u);
    input.normalPerVertex = false;
    const TriangleMesh flat = triangleSetMesh(input, warnings);
    EXPECT_EQ(flat.positions.size(), 6u);
    EXPECT_NEAR(flat.normals[0].z, 1.0f, 1e-6f);  // the first triangle lies in z = 0
    EXPECT_TRUE(warnings.empty());
}

TEST(TriangleSetMesh, ColoursPerTriangleAndBadIndicesAsIndexedFaceSetDoes) {
    std::vector<std::string> warnings;
    const std::vector<glm::vec3> colours = {{1, 0, 0}, {0, 0, 1}};
    const Indices index = {0, 1, 2, 2, 1, 9};
    TriangleSetInput input = set(TriangleSetKind::Triangles, true, index);
    input.color = colours;
    input.colorPerVertex = false;
    const TriangleMesh mesh = triangleSetMesh(input, warnings);
    ASSERT_EQ(mesh.triangleCount(), 1u);
    EXPECT_EQ(mesh.colors[mesh.triangles[0].x], glm::vec3(1, 0, 0));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("out of range"), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace lumo::scene
