// Images made in code: the demo picture (until a renderer exists) and inputs for tests.
#pragma once

#include "lumo/image/Image.h"

namespace lumo::image {

// A lat-long sky panorama (HDR Shop layout: centre looks along -Z, top is +Y): a blue gradient
// from a bright horizon to a deeper zenith, a dim ground, and a sun disc 35 degrees up,
// 45 degrees to the right of -Z, with radiance about 1e4 times the sky's. Not a physical sky
// model (the HDR toolkit's procedural sky is): a plausible, high-dynamic-range test image.
Image makeSkyPanorama(int width, int height);

}  // namespace lumo::image
