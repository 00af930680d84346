// lumo hdr sky: the procedural clear sky (Preetham et al. 1999 with the sun disc and a diffuse
// ground, libs/envmap PreethamSky.h) written as an environment map of any layout.
#include <memory>
#include <optional>
#include <string>

#include "Commands.h"
#include "EnvironmentInput.h"
#include "SkyInput.h"
#include "lumo/core/Error.h"
#include "lumo/envmap/PreethamSky.h"
#include "lumo/envmap/SkyMap.h"
#include "lumo/image/ImageFormat.h"

namespace lumo::app {
namespace {

using envmap::Projection;

struct SkyOptions {
    std::string output;
    SkyCliOptions sky;
    std::optional<int> size;
    std::string to = "latlong";
    int samples = 4;
};

int defaultSize(const envmap::MapLayout& layout) {
    switch (layout.projection) {
        case Projection::LatLong:
            return 1024;
        case Projection::Angular:
        case Projection::MirrorBall:
            return 512;
        case Projection::Cube:
            break;
    }
    return 256;
}

void runSky(const SkyOptions& o) {
    const envmap::SkyParameters sky = skyParameters(o.sky, SunPosition::Required);
    image::requireOutputFormat(o.output);

    envmap::SkyMapOptions map;
    map.layout = outputLayout(o.to, o.output);
    map.size = o.size.value_or(defaultSize(map.layout));
    checkOptionRange("--size", map.size, 1, 16384);
    if (map.layout.projection == Projection::LatLong && map.size % 2 != 0)
        throw Error("--size must be even for a lat-long map (its width), got " +
                    std::to_string(map.size));
    checkOptionRange("--samples", o.samples, 1, 16);
    map.samples = o.samples;
    writeEnvironmentImage(o.output, map.layout,
                          envmap::renderSkyMap(envmap::PreethamSky(sky), map));
}

}  // namespace

void addHdrSkyCommand(CLI::App& hdr) {
    auto options = std::make_shared<SkyOptions>();
    CLI::App* cmd = hdr.add_subcommand(
        "sky",
        "Write a procedural clear sky (Preetham et al. 1999, sun disc, diffuse ground) as an "
        "environment map; values are luminance in kcd/m^2 (Rec.709)");
    cmd->add_option("output", options->output,
                    "Output image; format from extension (.exr/.hdr/.pfm/.tif keep the HDR "
                    "values). --to faces writes NAME_px ... NAME_nz")
        ->required();
    addSkyOptions(*cmd, options->sky);
    cmd->add_option("--size", options->size,
                    "Lat-long width (even), disc diameter or cube face edge in pixels (default "
                    "1024, 512, 256)");
    cmd->add_option("--to", options->to, "Output projection")
        ->check(CLI::IsMember(layoutOptionNames()))
        ->capture_default_str();
    cmd->add_option("--samples", options->samples, "N x N sky sub-samples per pixel, 1..16")
        ->capture_default_str();
    cmd->callback([options] { runSky(*options); });
}

}  // namespace lumo::app
