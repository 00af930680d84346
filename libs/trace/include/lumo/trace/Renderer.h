// The ray tracer's image loop: tiles rendered in parallel (TBB), each pixel the mean of its
// samples (Camera.h pixelSample: stratified, filter by placement), each sample the radiance of
// one camera ray by the chosen mode's integrator. Random numbers are counter-based
// (CounterRandom.h), and every pixel is summed in sample order on one thread, so the image is
// bit for bit the same for any thread count. Camera rays go to EmbreeScene's batch query a tile
// row at a time (packets of neighbouring rays); their first hits are the scalar query's bit for
// bit but for exact ties (EmbreeScene.h: a ray through the edge two triangles share), where
// another tile size, which regroups the packets, may keep the other triangle.
//
// AOVs (arbitrary output variables) of the camera ray's first hit, averaged over the pixel's
// samples like the image, 3 channels each, 0 where the ray hits nothing:
//   depth:  distance from the camera ray's origin to the hit along the ray, world units (R=G=B);
//   normal: the unit world-space shading normal turned toward the viewer, components in [-1, 1];
//   albedo: the diffuse colour the lighting uses (diffuseColor, or the texture / vertex colour
//           replacing it), or the colour of an unlit Shape.
// Cancellation: `cancel` is read before each tile starts; tiles not started stay black, and the
// result says how many tiles were rendered.
#pragma once

#include <atomic>
#include <cstdint>

#include "lumo/image/Image.h"
#include "lumo/trace/Camera.h"
#include "lumo/trace/CounterRandom.h"
#include "lumo/trace/EmbreeScene.h"
#include "lumo/trace/PathTracer.h"
#include "lumo/trace/VisibilityModes.h"
#include "lumo/trace/Whitted.h"

namespace lumo::trace {

enum class RenderMode { Whitted, Path, AmbientOcclusion, Shadow };

struct AovSelection {
    bool depth = false;
    bool normal = false;
    bool albedo = false;
    bool any() const { return depth || normal || albedo; }
};

struct RenderOptions {
    int width = 640;
    int height = 480;
    int samplesPerAxis = 1;  // samplesPerAxis^2 samples per pixel, unless samplesPerPixel is set
    // > 0: this many samples per pixel, stratified on an n x n grid when it is a perfect square
    // n^2, else each uniform over the pixel (as the filter places them).
    int samplesPerPixel = 0;
    // False: one sample per stratum at its centre (with samplesPerAxis 1, the pixel centre).
    bool jitter = true;
    PixelFilter filter = PixelFilter::Box;
    std::uint64_t seed = 0;
    Sampler sampler = Sampler::Sobol;  // CounterRandom.h
    int tileSize = 16;                 // pixels per tile edge
    int threads = 0;                   // 0: as many as TBB allows
    CameraOptions camera;
    RenderMode mode = RenderMode::Whitted;
    WhittedOptions whitted;
    PathOptions path;
    VisibilityOptions visibility;
    AovSelection aovs;
    const std::atomic<bool>* cancel = nullptr;  // set (by a signal handler) to stop early
    bool progress = false;                      // a bar with ETA on stderr (lumo/core/Progress.h)
};

struct RenderResult {
    image::Image image;  // linear RGB float radiance (or the visibility of ao / shadow modes)
    image::Image depth, normal, albedo;  // RGB where asked for, else empty
    int tilesDone = 0;
    int tilesTotal = 0;
    bool complete() const { return tilesDone == tilesTotal; }
};

// The scene's camera seen through a width x height image. Throws lumo::Error when the size or
// sample count is not positive, or the mode's options are out of range.
RenderResult renderImages(const EmbreeScene& scene, const RenderOptions& options);
// The image alone.
image::Image render(const EmbreeScene& scene, const RenderOptions& options);

}  // namespace lumo::trace
