// ScreenCoverage: the part of a frame that its shapes can touch, as a few non-overlapping
// rectangles, so that a pass over the frame (the tone map) can skip the pixels that hold only a
// one-colour background and fill those with one clear. Each shape adds the screen rectangle of
// its object bounds' eight corners (conservatively the whole frame when a corner lies at or
// behind the camera's plane), widened by a pixel for lines and points, and marks the
// kTileSize-pixel tiles it overlaps; rects() merges the marked tiles into rectangles.
#pragma once

#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "lumo/gl/PipelineState.h"
#include "lumo/raster/ViewSetup.h"

namespace lumo::raster {

class ScreenCoverage {
public:
    // Pixels. 16 rather than 32: lights.x3dv's region falls from 16% to 13% of the frame.
    static constexpr int kTileSize = 16;

    // A width x height frame (pixels, > 0) with nothing covered.
    ScreenCoverage(int width, int height);

    // The pixels an object inside `objectBounds` can touch, drawn with `clipFromObject`.
    void add(const glm::mat4& clipFromObject, const Bounds& objectBounds);
    void addWholeFrame();

    // Non-overlapping rectangles (GL window coordinates: origin at the lower left) whose union
    // holds every marked tile, clipped to the frame: each tile row's runs of marked tiles,
    // runs of equal extent in consecutive rows merged into one rectangle.
    std::vector<gl::Rect> rects() const;
    // Pixels in rects().
    long long coveredPixels() const;

private:
    void mark(int x0, int y0, int x1, int y1);  // pixels [x0, x1) x [y0, y1), clipped

    int width_;
    int height_;
    int columns_;
    int rows_;
    std::vector<unsigned char> tiles_;  // rows_ x columns_, row 0 at the bottom
};

// Where a finished frame differs from its background: outside `rects` every pixel holds the
// HDR value `background` (a one-colour Background, as the target stores it); without one,
// `rects` covers the whole frame.
struct DrawnRegion {
    std::optional<glm::vec3> background;
    std::vector<gl::Rect> rects;
};

}  // namespace lumo::raster
