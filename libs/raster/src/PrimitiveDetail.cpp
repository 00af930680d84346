#include "lumo/raster/PrimitiveDetail.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "lumo/core/Check.h"
#include "lumo/scene/Tessellation.h"

namespace lumo::raster {

std::vector<DetailCut> coarserCuts(const scene::TriangleMesh& mesh) {
    std::vector<DetailCut> cuts;
    DetailCut cut{mesh.slices, mesh.stacks};
    const bool sphere = mesh.stacks > 0;
    while (mesh.slices > 0) {
        cut.slices /= 2;
        cut.stacks /= 2;
        if (cut.slices < kMinDetailSlices || (sphere && cut.stacks < kMinDetailSlices / 2)) break;
        cuts.push_back(cut);
    }
    return cuts;
}

scene::TriangleMesh cutPrimitive(const scene::Solid& solid, const DetailCut& cut) {
    scene::TessellationQuality quality;
    quality.slices = cut.slices;
    quality.stacks = cut.stacks;
    switch (solid.kind) {
        case scene::SolidKind::Sphere:
            return scene::sphereMesh(solid.radius, quality);
        case scene::SolidKind::Cylinder:
            return scene::cylinderMesh(solid.radius, solid.height, solid.side, solid.top,
                                       solid.bottom, quality);
        case scene::SolidKind::Cone:
            return scene::coneMesh(solid.radius, solid.height, solid.side, solid.bottom, quality);
        default:
            break;
    }
    LUMO_CHECK(false);  // hasDetailCuts admits only these
    return {};
}

bool hasDetailCuts(const scene::Solid& solid, const scene::TriangleMesh& mesh) {
    const bool curved = solid.kind == scene::SolidKind::Sphere ||
                        solid.kind == scene::SolidKind::Cylinder ||
                        solid.kind == scene::SolidKind::Cone;
    const bool leaf = solid.operands[0] < 0 && solid.operands[1] < 0;
    const bool sphereMesh = mesh.stacks > 0;
    return curved && leaf && solid.parentFromSolid == glm::mat4(1.0f) && mesh.slices > 0 &&
           sphereMesh == (solid.kind == scene::SolidKind::Sphere) && mesh.colors.empty();
}

float cutDeviationPixels(float radiusPixels, const DetailCut& cut) {
    constexpr float kPi = std::numbers::pi_v<float>;
    // Around the axis the polygon's edges fall short of the circle by r (1 - cos(pi / slices)).
    // A sphere's triangles span a step of 2 pi / slices by pi / stacks; the surface lies
    // farthest from a triangle at the middle of its long edge, half a diagonal from its corners,
    // at angular radius rho with cos rho = cos(pi / slices) cos(pi / (2 stacks)) (spherical
    // Pythagoras; widest at the equator).
    float cosine = std::cos(kPi / float(cut.slices));
    if (cut.stacks > 0) cosine *= std::cos(kPi / (2.0f * float(cut.stacks)));
    return radiusPixels * (1.0f - cosine);
}

namespace {

float largestScale(const glm::mat4& m) {
    // The largest singular value of the linear part, bounded by the largest Gershgorin row sum
    // of M^T M: exact when the columns are orthogonal (rotation and scale), above it under shear.
    const glm::mat3 linear(m);
    const glm::mat3 gram = glm::transpose(linear) * linear;
    float bound = 0.0f;
    for (int i = 0; i < 3; ++i)
        bound = std::max(bound, std::abs(gram[i][0]) + std::abs(gram[i][1]) + std::abs(gram[i][2]));
    return std::sqrt(bound);
}

}  // namespace

std::optional<float> projectedRadiusPixels(const ViewSetup& view, const glm::mat4& worldFromObject,
                                           const Bounds& objectBounds, float radius) {
    if (objectBounds.empty()) return std::nullopt;
    const float scale = largestScale(worldFromObject);
    const glm::vec3 centre = 0.5f * (objectBounds.lower + objectBounds.upper);
    const float reach = scale * 0.5f * glm::length(objectBounds.upper - objectBounds.lower);
    const glm::vec3 viewCentre(view.viewFromWorld * (worldFromObject * glm::vec4(centre, 1.0f)));
    const float nearest = -viewCentre.z - reach;  // distance along the view axis
    if (!(nearest > view.nearDistance) || !(view.unitsPerPixel > 0.0f)) return std::nullopt;
    // Off the view axis, at angle theta, perspective stretches the image radially by
    // 1 / cos theta = |centre| / depth.
    const float offAxis = glm::length(viewCentre) / -viewCentre.z;
    return scale * radius * offAxis / (nearest * view.unitsPerPixel);
}

int chooseCut(std::span<const DetailCut> cuts, std::optional<float> radiusPixels,
              float tolerancePixels) {
    if (!radiusPixels || !(tolerancePixels > 0.0f)) return -1;
    int chosen = -1;
    for (int i = 0; i < int(cuts.size()); ++i)
        if (cutDeviationPixels(*radiusPixels, cuts[std::size_t(i)]) <= tolerancePixels) chosen = i;
    return chosen;
}

}  // namespace lumo::raster
