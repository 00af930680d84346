// A float RGB cube map and its mip chain for filtered importance sampling (GgxPrefilter.cpp):
// OpenGL face order and orientation (CubeLayout::Faces), every face of every level stored with a
// one-texel border copied from its neighbours (Filament's Cubemap::makeSeamless), so that a
// bilinear lookup never leaves its face and needs no edge logic.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/image/Image.h"

namespace lumo::envmap::detail {

// Where a direction meets the cube: its major-axis face and the position on that face in
// [0, 1]^2, x to the right and y down the rows (Projection.h, CubeLayout::Faces).
struct CubePoint {
    int face = 0;
    float x = 0.0f;
    float y = 0.0f;
};
CubePoint cubePoint(const glm::vec3& direction);

class CubeMipChain {
public:
    // Level 0 is `base`, a Faces stack (s x 6s) with s a power of two; level k + 1 has faces of
    // s >> (k + 1), each texel the solid-angle-weighted mean of its 2 x 2 children (the
    // integral of radiance over the parent texel is kept), down to 1-texel faces.
    explicit CubeMipChain(const image::Image& base);

    int levelCount() const { return static_cast<int>(levels_.size()); }
    int baseSize() const { return levels_.front().size; }

    // Bilinear radiance of `level` at p (texel centres at (i + 0.5) / size).
    glm::vec3 bilinear(int level, const CubePoint& p) const {
        const Level& l = levels_[static_cast<std::size_t>(level)];
        // +0.5: the border shifts texel i to index i + 1, and centres sit at i + 0.5.
        const float fx = p.x * l.size + 0.5f, fy = p.y * l.size + 0.5f;
        const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
        const float tx = fx - x0, ty = fy - y0;
        const int stride = l.size + 2;
        const float* row0 =
            l.rgb.data() + 3 * (static_cast<std::size_t>(p.face * stride + y0) * stride + x0);
        const float* row1 = row0 + 3 * stride;
        const float w00 = (1 - tx) * (1 - ty), w10 = tx * (1 - ty), w01 = (1 - tx) * ty,
                    w11 = tx * ty;
        return {w00 * row0[0] + w10 * row0[3] + w01 * row1[0] + w11 * row1[3],
                w00 * row0[1] + w10 * row0[4] + w01 * row1[1] + w11 * row1[4],
                w00 * row0[2] + w10 * row0[5] + w01 * row1[2] + w11 * row1[5]};
    }

private:
    struct Level {
        int size = 0;            // face edge without the border
        std::vector<float> rgb;  // 6 faces of (size + 2)^2 texels, face by face, rows down
    };
    static void fillBorders(Level& level);

    std::vector<Level> levels_;
};

}  // namespace lumo::envmap::detail
