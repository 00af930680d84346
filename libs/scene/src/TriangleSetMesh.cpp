// X3D triangle sets (ISO/IEC 19775-1, 11.4) through the IndexedFaceSet tessellation.
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "lumo/scene/Tessellation.h"

namespace lumo::scene {
namespace {

// The set's vertex sequences: one per strip or fan (all of them one sequence for triangles).
std::vector<std::vector<std::int32_t>> vertexRuns(const TriangleSetInput& input,
                                                  std::vector<std::string>& warnings) {
    std::vector<std::vector<std::int32_t>> runs;
    if (input.kind == TriangleSetKind::Triangles) {
        runs.emplace_back();
        if (input.indexed) {
            runs.back().assign(input.index.begin(), input.index.end());
        } else {
            for (std::size_t i = 0; i < input.coord.size(); ++i)
                runs.back().push_back(static_cast<std::int32_t>(i));
        }
        return runs;
    }
    if (input.indexed) {
        runs.emplace_back();
        for (const std::int32_t i : input.index) {
            if (i == -1) {
                if (!runs.back().empty()) runs.emplace_back();
            } else {
                runs.back().push_back(i);
            }
        }
        if (runs.back().empty()) runs.pop_back();
        return runs;
    }
    const char* countName = input.kind == TriangleSetKind::Strips ? "stripCount" : "fanCount";
    std::int64_t next = 0;
    const auto coords = static_cast<std::int64_t>(input.coord.size());
    for (std::size_t k = 0; k < input.counts.size(); ++k) {
        const std::int64_t count = input.counts[k];
        if (count < 0 || next + count > coords) {
            warnings.push_back(std::string(countName) + "[" + std::to_string(k) +
                               "] = " + std::to_string(count) + " runs past the " +
                               std::to_string(coords) + " coords; it and the rest skipped");
            break;
        }
        runs.emplace_back();
        for (std::int64_t i = 0; i < count; ++i)
            runs.back().push_back(static_cast<std::int32_t>(next + i));
        next += count;
    }
    return runs;
}

void addTriangle(std::vector<std::int32_t>& faces, std::int32_t a, std::int32_t b, std::int32_t c) {
    faces.insert(faces.end(), {a, b, c, -1});
}

}  // namespace

std::vector<std::int32_t> triangleSetFaces(const TriangleSetInput& input,
                                           std::vector<std::string>& warnings) {
    std::vector<std::int32_t> faces;
    const auto runs = vertexRuns(input, warnings);
    const char* runName = input.kind == TriangleSetKind::Strips ? "strip" : "fan";
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const std::vector<std::int32_t>& v = runs[r];
        if (input.kind == TriangleSetKind::Triangles) {
            const std::size_t whole = v.size() / 3 * 3;
            for (std::size_t i = 0; i < whole; i += 3) addTriangle(faces, v[i], v[i + 1], v[i + 2]);
            if (whole != v.size())
                warnings.push_back(std::to_string(v.size() - whole) + " " +
                                   (input.indexed ? "index" : "coord") +
                                   " value(s) after the last whole triangle ignored");
            continue;
        }
        if (v.size() < 3) {
            warnings.push_back(std::string(runName) + " " + std::to_string(r) + " has " +
                               std::to_string(v.size()) + " vertices (3 needed); skipped");
            continue;
        }
        for (std::size_t i = 0; i + 2 < v.size(); ++i) {
            if (input.kind == TriangleSetKind::Fans)
                addTriangle(faces, v[0], v[i + 1], v[i + 2]);
            else if (i % 2 == 0)
                addTriangle(faces, v[i], v[i + 1], v[i + 2]);
            else
                addTriangle(faces, v[i + 1], v[i], v[i + 2]);
        }
    }
    return faces;
}

TriangleMesh triangleSetMesh(const TriangleSetInput& input, std::vector<std::string>& warnings) {
    const std::vector<std::int32_t> faces = triangleSetFaces(input, warnings);
    IndexedFaceSetInput ifs;
    ifs.coord = input.coord;
    ifs.coordIndex = faces;
    ifs.normal = input.normal;
    ifs.normalPerVertex = input.normalPerVertex;
    ifs.texCoord = input.texCoord;
    ifs.color = input.color;
    ifs.colorPerVertex = input.colorPerVertex;
    ifs.ccw = input.ccw;
    ifs.convex = true;
    ifs.solid = input.solid;
    // Averaging over every triangle at a vertex is a crease angle no two faces exceed.
    ifs.creaseAngle = input.normalPerVertex ? std::numbers::pi_v<float> : 0.0f;
    return indexedFaceSetMesh(ifs, warnings);
}

}  // namespace lumo::scene
