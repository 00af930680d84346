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
    float angle = 2.0f * kPi / float(cut.slices);
    if (cut.stacks > 0) angle = std::max(angle, kPi / float(cut.stacks));
    return radiusPixels * (1.0f - std::cos(0.5f * angle));
}

std::optional<float> projectedRadiusPixels(const ViewSetup& view, const glm::mat4& worldFromObject,
                                           const Bounds& objectBounds, float radius) {
    if (objectBounds.empty()) return std::nullopt;
    const float scale = std::max({glm::length(glm::vec3(worldFromObject[0])),
                                  glm::length(glm::vec3(worldFromObject[1])),
                                  glm::length(glm::vec3(worldFromObject[2]))});
    const glm::vec3 centre = 0.5f * (objectBounds.lower + objectBounds.upper);
    const float reach = scale * 0.5f * glm::length(objectBounds.upper - objectBounds.lower);
    const glm::vec4 viewCentre = view.viewFromWorld * (worldFromObject * glm::vec4(centre, 1.0f));
    const float nearest = -viewCentre.z - reach;  // distance along the view axis
    if (!(nearest > view.nearDistance) || !(view.unitsPerPixel > 0.0f)) return std::nullopt;
    return scale * radius / (nearest * view.unitsPerPixel);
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
