// Median-cut light extraction, Debevec 2005, "A Median Cut Algorithm for Light Probe Sampling".
//
// On a lat-long map, the energy of a texel is its luminance (Rec.709, negatives as 0) times its
// exact solid angle dOmega (per row, 2 pi / W (cos theta0 - cos theta1), Projection.h): the
// paper's cos(latitude) weighting made exact. A summed-area table of that energy lets every
// region's energy be read in O(1). Starting from the whole map, each region is cut in two across
// its longer side, measured as an angle (width x cos of the region's central latitude against
// height), at the column or row that best halves its energy; k rounds give 2^k regions.
// Each region becomes one DirectionalLight (DirectionalLights.h): direction = the
// energy-weighted mean of its texels' directions, normalised (the energy centroid on the
// sphere; the region's centre if it has no energy); power = sum of RGB L dOmega over its texels
// (W m^-2). Every texel is in exactly one region, so the lights' powers sum to the map's
// integral.
#pragma once

#include <vector>

#include "lumo/envmap/DirectionalLights.h"
#include "lumo/envmap/Environment.h"

namespace lumo::envmap {

struct MedianCutResult {
    std::vector<DirectionalLight> lights;  // one per region, in region order
    std::vector<MapRegion> regions;
};

// Largest light count median cut and clustering accept.
inline constexpr int kMaxLights = 65536;

// `lightCount` regions (a power of two, 1..kMaxLights) of a lat-long map (either convention).
// Throws lumo::Error otherwise: "median cut: the light count must be a power of two, got 12",
// "median cut needs a lat-long map, got angular". A region that shrinks to a single texel is not
// cut further; the regions it leaves missing are made up by cutting the largest (most texels)
// regions once more, so there are exactly lightCount regions unless the map has fewer texels.
MedianCutResult medianCut(const Environment& latLong, int lightCount);

// The environment as a lat-long map: a copy when it already is one, else resampled (Resample.h,
// HDR Shop convention, the size matching its texel count, 4 x 4 samples per pixel).
Environment latLongEnvironment(const Environment& environment);

}  // namespace lumo::envmap
