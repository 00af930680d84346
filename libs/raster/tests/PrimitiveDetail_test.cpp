// Screen-adaptive detail of the curved primitives (PrimitiveDetail.h): which cuts exist, how far
// each strays from the outline, which one a shape gets, and that drawing them changes a frame
// by less than the ray-tracer comparisons allow. Also the light kinds the shader unrolls
// (GpuLightKind: hard-edged spots need no acos).
#include "lumo/raster/PrimitiveDetail.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "RasterTestSupport.h"
#include "lumo/raster/GpuScene.h"
#include "lumo/scene/Tessellation.h"

namespace lumo::raster {
namespace {

scene::Solid solidOf(scene::SolidKind kind) {
    scene::Solid solid;
    solid.kind = kind;
    solid.radius = 1.5f;
    solid.height = 2.0f;
    return solid;
}

TEST(PrimitiveDetail, CutsHalveSlicesAndStacksDownToTheMinimum) {
    const scene::TriangleMesh sphere = scene::sphereMesh(1.0f, {.slices = 32, .stacks = 16});
    static_assert(kMinDetailSlices == 16);
    const std::vector<DetailCut> sphereCuts = coarserCuts(sphere);
    ASSERT_EQ(sphereCuts.size(), 1u);
    EXPECT_EQ(sphereCuts[0].slices, 16);
    EXPECT_EQ(sphereCuts[0].stacks, 8);
    const scene::TriangleMesh cylinder =
        scene::cylinderMesh(1.0f, 2.0f, true, true, true, {.slices = 128});
    const std::vector<DetailCut> cylinderCuts = coarserCuts(cylinder);
    ASSERT_EQ(cylinderCuts.size(), 3u);
    EXPECT_EQ(cylinderCuts[0].slices, 64);
    EXPECT_EQ(cylinderCuts[2].slices, 16);
    EXPECT_EQ(cylinderCuts[2].stacks, 0);
    EXPECT_TRUE(coarserCuts(scene::boxMesh(glm::vec3(1.0f))).empty());
    EXPECT_TRUE(coarserCuts(scene::sphereMesh(1.0f, {.slices = 24, .stacks = 12})).empty());
    // A sphere's stacks stop the halving too.
    EXPECT_TRUE(coarserCuts(scene::sphereMesh(1.0f, {.slices = 64, .stacks = 12})).empty());
}

TEST(PrimitiveDetail, ACutIsTheSceneLibrarysOwnTessellationAtThoseSlices) {
    const scene::Solid cone = solidOf(scene::SolidKind::Cone);
    const scene::TriangleMesh cut = cutPrimitive(cone, {.slices = 16});
    const scene::TriangleMesh direct =
        scene::coneMesh(1.5f, 2.0f, cone.side, cone.bottom, {.slices = 16});
    ASSERT_EQ(cut.positions.size(), direct.positions.size());
    ASSERT_EQ(cut.triangles.size(), direct.triangles.size());
    for (std::size_t i = 0; i < cut.positions.size(); ++i) {
        EXPECT_EQ(cut.positions[i], direct.positions[i]);
        EXPECT_EQ(cut.normals[i], direct.normals[i]);
        EXPECT_EQ(cut.texCoords[i], direct.texCoords[i]);
    }
    EXPECT_EQ(cut.slices, 16);
}

TEST(PrimitiveDetail, OnlyLeafCurvedPrimitivesAtTheOriginHaveCuts) {
    const scene::TriangleMesh sphereMesh = scene::sphereMesh(1.5f, {});
    EXPECT_TRUE(hasDetailCuts(solidOf(scene::SolidKind::Sphere), sphereMesh));
    EXPECT_FALSE(hasDetailCuts(solidOf(scene::SolidKind::Box), scene::boxMesh(glm::vec3(1.0f))));
    scene::Solid csg = solidOf(scene::SolidKind::Sphere);
    csg.operands = {0, 1};
    EXPECT_FALSE(hasDetailCuts(csg, sphereMesh));
    scene::Solid moved = solidOf(scene::SolidKind::Sphere);
    moved.parentFromSolid[3] = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
    EXPECT_FALSE(hasDetailCuts(moved, sphereMesh));
    // A mesh of another kind (a cylinder's under a Sphere solid) is not cut.
    EXPECT_FALSE(hasDetailCuts(solidOf(scene::SolidKind::Sphere),
                               scene::cylinderMesh(1.0f, 2.0f, true, true, true, {})));
}

TEST(PrimitiveDetail, DeviationIsTheSagittaOfTheWidestGap) {
    // 16 slices around the axis: edges 22.5 degrees long, r (1 - cos 11.25 deg).
    const float r = 40.0f;
    EXPECT_NEAR(cutDeviationPixels(r, {.slices = 16}),
                r * (1.0 - std::cos(std::numbers::pi / 16.0)), 1e-4);
    // A sphere of 16 slices and 4 stacks: triangles 22.5 by 45 degrees, whose farthest point
    // from the surface is half a diagonal from the corners.
    EXPECT_NEAR(cutDeviationPixels(r, {.slices = 16, .stacks = 4}),
                r * (1.0 - std::cos(std::numbers::pi / 16.0) * std::cos(std::numbers::pi / 8.0)),
                1e-4);
    // Brute force: the point of a triangle of the 16 x 8 grid next to the equator (a ring)
    // nearest the centre.
    const auto onSphere = [](double longitude, double latitude) {
        return glm::dvec3(std::cos(latitude) * std::cos(longitude),
                          std::cos(latitude) * std::sin(longitude), std::sin(latitude));
    };
    const double a = 2.0 * std::numbers::pi / 16.0, b = std::numbers::pi / 8.0;
    const glm::dvec3 p0 = onSphere(0, 0), p1 = onSphere(a, 0), p2 = onSphere(a, b);
    double nearest = 1.0;
    for (int i = 0; i <= 200; ++i)
        for (int j = 0; i + j <= 200; ++j) {
            const glm::dvec3 q = p0 + (i / 200.0) * (p1 - p0) + (j / 200.0) * (p2 - p0);
            nearest = std::min(nearest, glm::length(q));
        }
    // The bound holds, and is tight to 2% (0.0381 against 0.0374).
    const double bound = cutDeviationPixels(1.0f, {.slices = 16, .stacks = 8});
    EXPECT_GE(bound, 1.0 - nearest);
    EXPECT_LE(bound, 1.03 * (1.0 - nearest));
}

TEST(PrimitiveDetail, TheCoarsestCutWithinTheToleranceIsChosen) {
    const std::vector<DetailCut> cuts{{16, 8}, {8, 4}};
    // The 16 x 8 sphere strays 0.0381 r, the 8 x 4 one 0.146 r.
    EXPECT_EQ(chooseCut(cuts, 3.0f, 0.5f), 1);     // 0.44 px
    EXPECT_EQ(chooseCut(cuts, 10.0f, 0.5f), 0);    // 1.46 px at 8 x 4, 0.38 at 16 x 8
    EXPECT_EQ(chooseCut(cuts, 100.0f, 0.5f), -1);  // 3.8 px at 16 x 8: the builder's mesh
    EXPECT_EQ(chooseCut(cuts, std::nullopt, 0.5f), -1);
    EXPECT_EQ(chooseCut(cuts, 3.0f, 0.0f), -1);
}

TEST(PrimitiveDetail, ProjectedRadiusIsTakenAtTheNearestPointOfTheBounds) {
    scene::Camera camera;
    camera.position = {0.0f, 0.0f, 10.0f};
    Bounds bounds;
    bounds.extend(glm::vec3(-1.0f));
    bounds.extend(glm::vec3(1.0f));
    const ViewSetup view = makeViewSetup(camera, 200, 100, bounds);
    const float reach = std::sqrt(3.0f);  // the bounds' half-diagonal
    const std::optional<float> r = projectedRadiusPixels(view, glm::mat4(1.0f), bounds, 1.0f);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR(*r, 1.0f / ((10.0f - reach) * view.unitsPerPixel), 1e-3f);
    // Scaled by 2 along one axis: the largest scale counts.
    glm::mat4 stretched(1.0f);
    stretched[1][1] = 2.0f;
    const std::optional<float> s = projectedRadiusPixels(view, stretched, bounds, 1.0f);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(*s, 2.0f / ((10.0f - 2.0f * reach) * view.unitsPerPixel), 1e-3f);
    // Off the view axis, perspective stretches the image radially by 1 / cos theta.
    glm::mat4 aside(1.0f);
    aside[3] = glm::vec4(5.0f, 0.0f, 0.0f, 1.0f);
    const std::optional<float> o = projectedRadiusPixels(view, aside, bounds, 1.0f);
    ASSERT_TRUE(o.has_value());
    EXPECT_NEAR(*o, std::sqrt(125.0f) / 10.0f / ((10.0f - reach) * view.unitsPerPixel), 1e-3f);
    // Sheared (x += y): the bound on the largest singular value (1.618) is sqrt(3).
    glm::mat4 sheared(1.0f);
    sheared[1][0] = 1.0f;
    const std::optional<float> h = projectedRadiusPixels(view, sheared, bounds, 1.0f);
    ASSERT_TRUE(h.has_value());
    const float root3 = std::sqrt(3.0f);
    EXPECT_NEAR(*h, root3 / ((10.0f - root3 * reach) * view.unitsPerPixel), 1e-3f);
    // Bounds reaching the near plane: no radius, the finest mesh.
    glm::mat4 near(1.0f);
    near[3] = glm::vec4(0.0f, 0.0f, 9.0f, 1.0f);
    EXPECT_FALSE(projectedRadiusPixels(view, near, bounds, 1.0f).has_value());
}

TEST(GpuLightKind, ASpotWhoseBeamIsAtLeastItsCutOffHasAHardEdge) {
    scene::Light spot;
    spot.type = scene::LightType::Spot;
    spot.beamWidth = 1.570796f;  // VRML's defaults
    spot.cutOffAngle = 0.785398f;
    EXPECT_EQ(gpuLightKind(spot), GpuLightKind::HardEdgedSpot);
    EXPECT_FLOAT_EQ(packLight(spot).spotAngles.z, std::cos(0.785398f));
    spot.beamWidth = 0.3f;
    EXPECT_EQ(gpuLightKind(spot), GpuLightKind::Spot);
    spot.type = scene::LightType::Point;
    EXPECT_EQ(gpuLightKind(spot), GpuLightKind::Point);
}

using PrimitiveDetailFrame = test::RasterTest;

// Small spheres, cylinders and cones far away, and a large sphere near the camera.
const char* const kDetailScene = R"(#VRML V2.0 utf8
NavigationInfo { headlight FALSE }
Viewpoint { position 0 0 12 }
DirectionalLight { direction -0.3 -0.5 -1 }
PointLight { location 3 3 6 color 0.6 0.7 1 }
Transform { translation -3 1.5 -20 children Shape {
  appearance Appearance { material Material { diffuseColor 0.8 0.3 0.2 } } geometry Sphere { } } }
Transform { translation 0 1.5 -20 children Shape {
  appearance Appearance { material Material { diffuseColor 0.3 0.8 0.2 } } geometry Cylinder { } } }
Transform { translation 3 1.5 -20 children Shape {
  appearance Appearance { material Material { diffuseColor 0.2 0.3 0.8 } } geometry Cone { } } }
Transform { translation 0 -1 2 children Shape {
  appearance Appearance { material Material { diffuseColor 0.7 0.7 0.7 } }
  geometry Sphere { radius 1.2 } } }
)";

TEST_F(PrimitiveDetailFrame, ATexturedPrimitiveKeepsItsMesh) {
    // The far sphere of kDetailScene with a texture: a coarser cut would move the texture.
    const scene::RenderScene scene = test::sceneFromText(R"(#VRML V2.0 utf8
Viewpoint { position 0 0 12 }
Transform { translation 0 0 -20 children Shape {
  appearance Appearance { texture PixelTexture { image 2 1 3 0xFF0000 0x00FF00 } }
  geometry Sphere { } } }
)");
    renderRaster(scene, 320, 240, {.detailTolerancePixels = 0.5f});
    EXPECT_EQ(renderer_->trianglesDrawn(), 960u);
}

TEST_F(PrimitiveDetailFrame, SmallPrimitivesAreDrawnCoarserAndTheFrameBarelyChanges) {
    const scene::RenderScene scene = test::sceneFromText(kDetailScene);
    constexpr int kWidth = 320, kHeight = 240;
    const image::Image exact = renderRaster(scene, kWidth, kHeight, {.detailTolerancePixels = 0});
    const std::size_t exactTriangles = renderer_->trianglesDrawn();
    const std::vector<unsigned char> band = silhouetteBand(scene, kWidth, kHeight);
    const image::Image adaptive =
        renderRaster(scene, kWidth, kHeight, {.detailTolerancePixels = 0.5f});
    const std::size_t adaptiveTriangles = renderer_->trianglesDrawn();
    // The builder's meshes: 32 x 16 spheres (2 * 32 * 15), a capped 32-slice cylinder (4 * 32)
    // and cone (2 * 32).
    EXPECT_EQ(exactTriangles, 2u * 960u + 128u + 64u);
    // The near sphere (about 44 pixels of radius at its nearest: 16 x 8 would stray 1.7) keeps
    // its mesh; the far ones (about 10 pixels) are cut into 16 slices (8 stacks), which stray
    // 0.37 pixels (the sphere) and 0.18 (cylinder, cone).
    EXPECT_EQ(adaptiveTriangles, 960u + 2u * 16u * 7u + 4u * 16u + 2u * 16u);
    // Outside the silhouettes the frames agree far inside the ray-tracer comparisons' 1%.
    const double mse = test::relativeMse(adaptive, exact, band);
    std::printf("relative MSE of the adaptive cuts against the builder's meshes: %.2e\n", mse);
    EXPECT_LE(mse, 1e-4);
    EXPECT_GT(mse, 0.0);  // the cuts were drawn
}

TEST_F(PrimitiveDetailFrame, OnlyPhongShadingDrawsCuts) {
    // Gouraud and flat shading light the faces themselves, so a coarser cut would show.
    const scene::RenderScene scene = test::sceneFromText(kDetailScene);
    for (ShadingMode shading : {ShadingMode::Gouraud, ShadingMode::Flat}) {
        renderRaster(scene, 320, 240, {.shading = shading, .detailTolerancePixels = 1.0f});
        EXPECT_EQ(renderer_->trianglesDrawn(), 2u * 960u + 128u + 64u);
    }
}

}  // namespace
}  // namespace lumo::raster
