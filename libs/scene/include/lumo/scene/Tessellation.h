// Geometry nodes to triangle meshes, as ISO/IEC 14772-1 clause 6 defines each node's geometry,
// normals and default texture coordinates. Inputs are the node's field values, already read;
// the functions know nothing of the node graph. Problems in the data (an index out of range, a
// degenerate face) are appended to `warnings` as one sentence each, without a location (the
// SceneBuilder adds the node's), and the bad part is left out; the rest still tessellates.
//
// Every surface mesh has per-vertex normals and texture coordinates (the spec's defaults where
// the node gives none); vertices are split wherever a normal, texture coordinate or colour differs.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lumo/scene/RenderScene.h"

namespace lumo::scene {

// How finely the curved primitives are cut; options of the builder (`--quality`).
struct TessellationQuality {
    int slices = 32;             // around the axis: Sphere, Cylinder, Cone
    int stacks = 16;             // pole to pole: Sphere
    int teapotSubdivisions = 8;  // per Bezier patch edge
};

// 6.4 Box: 12 triangles, 24 vertices (flat normals), each face textured 0..1 as the spec's figure.
TriangleMesh boxMesh(glm::vec3 size);
// 6.43 Sphere: texture s from the back (-Z) counter-clockwise seen from above, t pole to pole.
// stacks - 1 rings of slices + 1 vertices (the seam doubled) and one vertex per slice at each pole
// (s at the slice's middle): 2 slices (stacks - 1) triangles. slices >= 3, stacks >= 2.
TriangleMesh sphereMesh(float radius, const TessellationQuality& quality);
// 6.17 Cylinder, with the side, top and bottom flags; caps are textured as the spec's circles.
// Side: 2 (slices + 1) vertices, 2 slices triangles; each cap a fan of slices triangles.
TriangleMesh cylinderMesh(float radius, float height, bool side, bool top, bool bottom,
                          const TessellationQuality& quality);
// 6.11 Cone: apex at +height/2, base at -height/2.
TriangleMesh coneMesh(float bottomRadius, float height, bool side, bool bottom,
                      const TessellationQuality& quality);
// The paper's Teapot: Newell's 32 bicubic Bezier patches, scaled to fit `size` (Castle Game
// Engine's Teapot.size, default 3 3 3) and centred on the origin, +Y up, spout towards +X.
// Patch after patch, a (n + 1) x (n + 1) grid of vertices (n = teapotSubdivisions) textured with
// the patch's (u, v), 2 n^2 triangles (those at the two collapsed poles have no area). The patches
// do not close the surface, so the mesh has solid FALSE.
TriangleMesh teapotMesh(glm::vec3 size, const TessellationQuality& quality);

// 6.23 IndexedFaceSet. Faces end at -1 (or the end of coordIndex); concave faces (convex FALSE)
// are triangulated by ear clipping in the face's best-fit plane. Normals not given are made with
// creaseAngle (radians): smooth across an edge when the faces meet at a smaller angle.
// Convex faces are cut as fans. ccw FALSE reverses the triangles, so that they wind
// counter-clockwise seen from the front, and with them the made normals; given normals are used
// as they are. Warnings name the index, e.g. "coordIndex[17] = 40 is out of range (coord has 12
// points); face 3 skipped" (faces counted from 0 in coordIndex order).
struct IndexedFaceSetInput {
    std::span<const glm::vec3> coord;
    std::span<const std::int32_t> coordIndex;
    std::span<const glm::vec3> normal;
    std::span<const std::int32_t> normalIndex;
    bool normalPerVertex = true;
    std::span<const glm::vec2> texCoord;
    std::span<const std::int32_t> texCoordIndex;
    std::span<const glm::vec3> color;
    std::span<const std::int32_t> colorIndex;
    bool colorPerVertex = true;
    bool ccw = true;
    bool convex = true;
    bool solid = true;
    float creaseAngle = 0.0f;
};
TriangleMesh indexedFaceSetMesh(const IndexedFaceSetInput& input,
                                std::vector<std::string>& warnings);

// X3D's triangle sets (ISO/IEC 19775-1, 11.4: TriangleSet, TriangleStripSet, TriangleFanSet and
// their Indexed forms) as the IndexedFaceSet of their triangles, so they share its normals,
// colours and default texture coordinates. Vertex i of the set (the i-th index, or the i-th
// coord when not indexed) takes coord, color, normal and texCoord i; colorPerVertex FALSE and
// normalPerVertex FALSE take one value per triangle. Normals not given are the average over
// the triangles that share a vertex (normalPerVertex TRUE; shared by index, so a TriangleSet is
// faceted) or the face normal (FALSE). Strips alternate their winding so that every triangle
// keeps the strip's orientation; fans turn around their first vertex. Left over: indices or
// coords short of a whole triangle (a warning), strips and fans of fewer than 3 vertices (a
// warning each).
enum class TriangleSetKind : std::uint8_t { Triangles, Strips, Fans };
struct TriangleSetInput {
    TriangleSetKind kind = TriangleSetKind::Triangles;
    std::span<const glm::vec3> coord;
    // Indexed sets: `index` (strips and fans end at -1); the others use coord in order, strips
    // and fans cut by `counts` (stripCount, fanCount).
    bool indexed = false;
    std::span<const std::int32_t> index;
    std::span<const std::int32_t> counts;
    std::span<const glm::vec3> normal;
    bool normalPerVertex = true;
    std::span<const glm::vec2> texCoord;
    std::span<const glm::vec3> color;
    bool colorPerVertex = true;
    bool ccw = true;
    bool solid = true;
};
// The triangles as IndexedFaceSet coordIndex entries (three vertex numbers and -1 each).
std::vector<std::int32_t> triangleSetFaces(const TriangleSetInput& input,
                                           std::vector<std::string>& warnings);
TriangleMesh triangleSetMesh(const TriangleSetInput& input, std::vector<std::string>& warnings);

// 6.15 ElevationGrid: xDimension x zDimension heights, row by row along +Z.
struct ElevationGridInput {
    std::int32_t xDimension = 0;
    std::int32_t zDimension = 0;
    float xSpacing = 1.0f;
    float zSpacing = 1.0f;
    std::span<const float> height;
    std::span<const glm::vec3> color;
    bool colorPerVertex = true;
    std::span<const glm::vec3> normal;
    bool normalPerVertex = true;
    std::span<const glm::vec2> texCoord;
    bool ccw = true;
    bool solid = true;
    float creaseAngle = 0.0f;
};
TriangleMesh elevationGridMesh(const ElevationGridInput& input, std::vector<std::string>& warnings);

// 6.18 Extrusion: crossSection swept along spine with scale and orientation (axis-angle, radians)
// per spine point, the spine-aligned cross-section plane as 6.18.3 defines it. Side texture
// coordinates grow with arc length along crossSection (s) and spine (t); caps are drawn as the
// flags say (also on a closed spine) and ear-clipped when convex is FALSE.
struct ExtrusionInput {
    std::span<const glm::vec3> spine;
    std::span<const glm::vec2> crossSection;
    std::span<const glm::vec2> scale;
    std::span<const glm::vec4> orientation;
    bool beginCap = true;
    bool endCap = true;
    bool ccw = true;
    bool convex = true;
    bool solid = true;
    float creaseAngle = 0.0f;
};
TriangleMesh extrusionMesh(const ExtrusionInput& input, std::vector<std::string>& warnings);

// 6.24 IndexedLineSet: polylines end at -1.
struct IndexedLineSetInput {
    std::span<const glm::vec3> coord;
    std::span<const std::int32_t> coordIndex;
    std::span<const glm::vec3> color;
    std::span<const std::int32_t> colorIndex;
    bool colorPerVertex = true;
};
LineSet indexedLineSetLines(const IndexedLineSetInput& input, std::vector<std::string>& warnings);
// 6.36 PointSet.
LineSet pointSetPoints(std::span<const glm::vec3> coord, std::span<const glm::vec3> color,
                       std::vector<std::string>& warnings);

}  // namespace lumo::scene
