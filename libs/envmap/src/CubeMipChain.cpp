#include "CubeMipChain.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "lumo/core/Check.h"
#include "lumo/envmap/Projection.h"

namespace lumo::envmap::detail {
namespace {

// Solid angle of [0, a] x [0, b] on the plane at distance 1 (Projection.cpp's corner function).
double cubeCorner(double a, double b) {
    return std::atan2(a * b, std::sqrt(a * a + b * b + 1.0));
}

// Exact solid angle of texel (i, j) of an s-texel face, steradians (the same for every face).
std::vector<double> texelSolidAngles(int s) {
    std::vector<double> w(static_cast<std::size_t>(s) * s);
    for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) {
            const double a0 = 2.0 * i / s - 1.0, a1 = 2.0 * (i + 1) / s - 1.0;
            const double b0 = 2.0 * j / s - 1.0, b1 = 2.0 * (j + 1) / s - 1.0;
            w[static_cast<std::size_t>(j) * s + i] =
                cubeCorner(a1, b1) - cubeCorner(a0, b1) - cubeCorner(a1, b0) + cubeCorner(a0, b0);
        }
    return w;
}

}  // namespace

CubePoint cubePoint(const glm::vec3& d) {
    const int face = majorAxisFace(d);
    const FaceFrame& f = faceFrame(CubeLayout::Faces, face);
    const float inverse = 1.0f / std::abs(d[face / 2]);
    const float x = 0.5f * (glm::dot(d, f.right) * inverse + 1.0f);
    const float y = 0.5f * (1.0f - glm::dot(d, f.up) * inverse);
    return {face, std::clamp(x, 0.0f, 1.0f), std::clamp(y, 0.0f, 1.0f)};
}

CubeMipChain::CubeMipChain(const image::Image& base) {
    const int s0 = base.width();
    LUMO_CHECK(s0 > 0 && (s0 & (s0 - 1)) == 0 && base.height() == 6 * s0);
    for (int s = s0; s >= 1; s /= 2) {
        Level level;
        level.size = s;
        const int stride = s + 2;
        level.rgb.assign(static_cast<std::size_t>(6) * stride * stride * 3, 0.0f);
        auto at = [&](Level& l, int face, int x, int y) {
            const int st = l.size + 2;
            return l.rgb.data() + 3 * (static_cast<std::size_t>(face * st + y + 1) * st + x + 1);
        };
        if (s == s0) {
            for (int f = 0; f < 6; ++f)
                for (int y = 0; y < s; ++y)
                    for (int x = 0; x < s; ++x) {
                        const glm::vec3 c = base.rgb(x, f * s + y);
                        float* t = at(level, f, x, y);
                        t[0] = c.r, t[1] = c.g, t[2] = c.b;
                    }
        } else {
            Level& parent = levels_.back();
            const std::vector<double> w = texelSolidAngles(2 * s);
            for (int f = 0; f < 6; ++f)
                for (int y = 0; y < s; ++y)
                    for (int x = 0; x < s; ++x) {
                        double sum[3] = {0, 0, 0}, total = 0;
                        for (int j = 0; j < 2; ++j)
                            for (int i = 0; i < 2; ++i) {
                                const double wt =
                                    w[static_cast<std::size_t>(2 * y + j) * 2 * s + 2 * x + i];
                                const float* c = at(parent, f, 2 * x + i, 2 * y + j);
                                for (int k = 0; k < 3; ++k) sum[k] += wt * c[k];
                                total += wt;
                            }
                        float* t = at(level, f, x, y);
                        for (int k = 0; k < 3; ++k) t[k] = static_cast<float>(sum[k] / total);
                    }
        }
        fillBorders(level);
        levels_.push_back(std::move(level));
    }
}

void CubeMipChain::fillBorders(Level& level) {
    const int s = level.size, stride = s + 2;
    auto texel = [&](int face, int x, int y) {  // x, y in [-1, s]
        return level.rgb.data() +
               3 * (static_cast<std::size_t>(face * stride + y + 1) * stride + x + 1);
    };
    for (int f = 0; f < 6; ++f) {
        const FaceFrame& frame = faceFrame(CubeLayout::Faces, f);
        for (int y = -1; y <= s; ++y)
            for (int x = -1; x <= s; ++x) {
                if (x >= 0 && x < s && y >= 0 && y < s) continue;
                // The texel of the neighbouring face that the extended face plane points at
                // (as Environment::bilinearCube): at most half a texel off.
                const float a = 2.0f * (x + 0.5f) / s - 1.0f, b = 1.0f - 2.0f * (y + 0.5f) / s;
                const CubePoint q = cubePoint(frame.axis + a * frame.right + b * frame.up);
                const int qx = std::min(static_cast<int>(q.x * s), s - 1);
                const int qy = std::min(static_cast<int>(q.y * s), s - 1);
                const float* from = texel(q.face, qx, qy);
                float* to = texel(f, x, y);
                to[0] = from[0], to[1] = from[1], to[2] = from[2];
            }
    }
}

}  // namespace lumo::envmap::detail
