// Screen-adaptive detail for the curved VRML primitives (Sphere, Cylinder, Cone). The scene
// builder cuts each into a fixed number of slices (and, for a Sphere, stacks: Tessellation.h);
// far away, most of those triangles cover a pixel or two, and on Mesa llvmpipe a triangle costs
// about 0.35 us whatever its size (setup, and a fragment shader run over every 4x4 block it
// touches: docs/BENCHMARKS.md). GpuScene therefore also uploads coarser cuts of the same
// primitive (the slices and stacks halved, down to kMinDetailSlices), and the Renderer draws,
// per shape and frame (Phong shading only: Gouraud and flat shading would show the coarser
// faces in their lighting), the coarsest cut whose polygon stays within a tolerance (pixels) of
// the exact outline: r (1 - cos rho) for the r pixels the primitive's radius projects to at its
// nearest point (largest axis scale, stretched by perspective off the view axis), rho the
// angular radius of the cut's largest gap from the exact surface (cutDeviationPixels). The normals
// and texture coordinates of every cut are the primitive's exact ones at its vertices; a
// textured shape keeps the builder's mesh all the same (Renderer: a cut moves the texture under
// the pixels by up to the tolerance, which a detailed texture shows).
#pragma once

#include <optional>
#include <span>

#include <glm/mat4x4.hpp>

#include "lumo/raster/ViewSetup.h"
#include "lumo/scene/RenderScene.h"

namespace lumo::raster {

// Coarsest cut uploaded: slices around the axis (a Sphere's stacks stop at half of it), so
// that neighbouring vertex normals stay within 22.5 degrees. Measured at 96x72 against the ray
// tracer (RasterCorpus.PhongWithScreenAdaptiveDetailMatchesTheRayTracer): with 8 slices, and
// textured shapes cut too, kings_head.wrl's relative MSE rose to 1.5e-2; as now, 2.3e-3.
inline constexpr int kMinDetailSlices = 16;

// The cuts coarser than `mesh` (a curved primitive's, TriangleMesh::slices > 0) that GpuScene
// uploads, finest first: slices and stacks halved while slices stays >= kMinDetailSlices (and a
// Sphere's stacks >= kMinDetailSlices / 2). Empty for other meshes.
struct DetailCut {
    int slices = 0;
    int stacks = 0;  // 0 for a Cylinder or Cone
};
std::vector<DetailCut> coarserCuts(const scene::TriangleMesh& mesh);

// The primitive cut as `cut` says: the scene library's own tessellation of `solid` (a Sphere,
// Cylinder or Cone leaf).
scene::TriangleMesh cutPrimitive(const scene::Solid& solid, const DetailCut& cut);

// Whether a shape's mesh is its primitive's and may be drawn by coarser cuts: a leaf Sphere,
// Cylinder or Cone solid at the shape's origin, and a mesh that records its slices.
bool hasDetailCuts(const scene::Solid& solid, const scene::TriangleMesh& mesh);

// The most pixels by which the cut's outline falls inside the exact one of `radiusPixels`:
// r (1 - cos(pi / slices)) for a Cylinder or Cone, r (1 - cos(pi / slices) cos(pi / (2 stacks)))
// for a Sphere, whose triangles span two directions.
float cutDeviationPixels(float radiusPixels, const DetailCut& cut);

// The radius (object units, about the primitive's axis) in pixels at the nearest point of the
// object bounds (drawn with worldFromObject: a bound on its largest singular value), times the
// radial stretch of perspective at the bounds' centre (1 / cos of its angle off the view axis);
// nullopt when the bounds reach the near plane (then only the finest cut will do).
std::optional<float> projectedRadiusPixels(const ViewSetup& view, const glm::mat4& worldFromObject,
                                           const Bounds& objectBounds, float radius);

// The index in `cuts` (finest first) of the coarsest cut within `tolerancePixels`, or -1 for the
// builder's own mesh (none is, or the radius is unknown, or the tolerance is 0).
int chooseCut(std::span<const DetailCut> cuts, std::optional<float> radiusPixels,
              float tolerancePixels);

}  // namespace lumo::raster
