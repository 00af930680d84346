// Resample.h: round trips through other projections on a smooth map, rotation, sizes.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lumo/core/Error.h"
#include "lumo/envmap/Resample.h"
#include "lumo/image/ImageCompare.h"

namespace lumo::envmap {
namespace {

// A smooth lat-long map (HDR Shop): a bright lobe towards +X+Y on a gradient, values 0.2..~3.
image::Image smoothLatLong(int width) {
    const MapGeometry g({Projection::LatLong}, width, width / 2);
    image::Image img(width, width / 2, 3);
    const glm::vec3 lobe = glm::normalize(glm::vec3(1, 1, -0.5f));
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const glm::vec3 d = *g.direction({x + 0.5f, y + 0.5f});
            const float c = glm::dot(d, lobe);
            const float l = 0.2f + 0.4f * (d.y + 1) + 2.0f * c * c * (c > 0 ? 1.0f : 0.0f);
            img.setRgb(x, y, glm::vec3(l, 0.8f * l + 0.1f * d.z, 0.6f * l + 0.05f));
        }
    return img;
}

double roundTripPsnr(const MapLayout& via, int viaSize) {
    image::Image original = smoothLatLong(256);
    const Environment source(original.clone(), MapLayout{Projection::LatLong});
    ResampleOptions there;
    there.layout = via;
    there.size = viaSize;
    there.progress = false;
    const Environment middle(resample(source, there), via);
    ResampleOptions back;
    back.layout = {Projection::LatLong};
    back.size = 256;
    back.progress = false;
    const double psnr = image::compareImages(resample(middle, back), original).psnr;
    std::printf("lat-long 256x128 -> %s %d -> lat-long: PSNR %.1f dB\n", layoutName(via).c_str(),
                viaSize, psnr);
    return psnr;
}

TEST(Resample, LatLongThroughCubeAndBackKeepsASmoothMap) {
    EXPECT_GE(roundTripPsnr({Projection::Cube, CubeLayout::VerticalCross}, 128), 45.0);
    EXPECT_GE(roundTripPsnr({Projection::Cube, CubeLayout::ExrStack}, 128), 45.0);
}

TEST(Resample, LatLongThroughAngularAndBackKeepsASmoothMap) {
    EXPECT_GE(roundTripPsnr({Projection::Angular}, 512), 45.0);
}

TEST(Resample, YawTurnsTheMapAboutY) {
    // A 90 degree yaw: the output's -Z shows the source's R(-Z) = -X.
    const glm::mat3 r = rotationFromYawPitchRoll({90, 0, 0});
    const glm::vec3 d = r * glm::vec3(0, 0, -1);
    EXPECT_NEAR(d.x, -1.0f, 1e-6f);
    const glm::vec3 up = rotationFromYawPitchRoll({0, 90, 0}) * glm::vec3(0, 0, -1);
    EXPECT_NEAR(up.y, 1.0f, 1e-6f);  // positive pitch looks up
    const Environment source(smoothLatLong(128), MapLayout{Projection::LatLong});
    ResampleOptions options;
    options.layout = {Projection::LatLong};
    options.size = 128;
    options.rotationDegrees = {90, 0, 0};
    options.progress = false;
    const image::Image turned = resample(source, options);
    // u = 0.5 of the result shows what u = 0.25 (-X) of the source showed.
    EXPECT_NEAR(turned.at(64, 20, 0), source.image().at(32, 20, 0), 0.02f);
}

TEST(Resample, MatchingSizeKeepsTheTexelCount) {
    EXPECT_EQ(matchingSize({Projection::LatLong}, 512 * 256), 512);
    EXPECT_EQ(matchingSize({Projection::Cube}, 6 * 64 * 64), 64);
}

TEST(Resample, BadSizeOrSamplesAreErrors) {
    const Environment source(smoothLatLong(16), MapLayout{Projection::LatLong});
    ResampleOptions options;
    options.progress = false;
    options.size = 15;
    EXPECT_THROW(resample(source, options), Error);
    options.size = 16;
    options.samples = 0;
    EXPECT_THROW(resample(source, options), Error);
}

TEST(Resample, SetsTheOpenExrEnvmapAttribute) {
    const Environment source(smoothLatLong(16), MapLayout{Projection::LatLong});
    ResampleOptions options;
    options.progress = false;
    options.size = 4;
    options.layout = {Projection::Cube, CubeLayout::ExrStack};
    EXPECT_EQ(resample(source, options).metadata().envmap, image::EnvmapKind::Cube);
    options.layout = {Projection::Cube, CubeLayout::VerticalCross};
    EXPECT_EQ(resample(source, options).metadata().envmap, image::EnvmapKind::None);
}

}  // namespace
}  // namespace lumo::envmap
