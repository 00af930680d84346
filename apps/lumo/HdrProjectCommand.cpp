// lumo hdr project: resample a panorama into another projection (libs/envmap).
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Commands.h"
#include "EnvironmentInput.h"
#include "lumo/core/Error.h"
#include "lumo/envmap/Environment.h"
#include "lumo/envmap/Resample.h"
#include "lumo/image/ImageFormat.h"
#include "lumo/image/ImageIO.h"

namespace lumo::app {
namespace {

using envmap::CubeLayout;
using envmap::MapLayout;
using envmap::Projection;

struct ProjectOptions {
    EnvironmentInput input;
    std::string output;
    std::string to;
    int size = 0;
    std::string rotate;
    int samples = 4;
};

glm::vec3 parseRotation(const std::string& text) {
    glm::vec3 r(0.0f);
    char c1 = 0, c2 = 0, extra = 0;
    std::istringstream s(text);
    if (!(s >> r.x >> c1 >> r.y >> c2 >> r.z) || c1 != ',' || c2 != ',' || (s >> extra))
        throw Error("--rotate: expected YAW,PITCH,ROLL in degrees, such as 90,0,0, got \"" + text +
                    "\"");
    return r;
}

void runProject(const ProjectOptions& options) {
    image::requireOutputFormat(options.output);
    envmap::ResampleOptions resample;
    resample.layout = outputLayout(options.to, options.output);
    resample.size = options.size;
    resample.samples = options.samples;
    if (!options.rotate.empty()) resample.rotationDegrees = parseRotation(options.rotate);

    const envmap::Environment source = loadEnvironment(options.input);
    writeEnvironmentImage(options.output, resample.layout, envmap::resample(source, resample));
}

}  // namespace

void addHdrProjectCommand(CLI::App& hdr) {
    auto project = std::make_shared<ProjectOptions>();
    CLI::App* cmd = hdr.add_subcommand(
        "project",
        "Resample a panorama into another projection: lat-long, angular map, mirror ball, "
        "vertical or horizontal cross, six faces, OpenEXR cube-face map");
    addEnvironmentInput(*cmd, project->input);
    cmd->add_option("output", project->output,
                    "Output image; format from extension. --to faces writes NAME_px NAME_nx "
                    "NAME_py NAME_ny NAME_pz NAME_nz; .exr lat-long follows OpenEXR's envmap "
                    "convention (centre +Z)")
        ->required();
    cmd->add_option("--to", project->to, "Output projection")
        ->required()
        ->check(CLI::IsMember(layoutOptionNames()));
    cmd->add_option("--size", project->size,
                    "Lat-long width, disc diameter or cube face edge in pixels (default: about "
                    "the input's texel count)")
        ->check(CLI::Range(1, 65536));
    cmd->add_option("--rotate", project->rotate,
                    "YAW,PITCH,ROLL in degrees: the output's direction d shows the input's "
                    "Ry(yaw) Rx(pitch) Rz(roll) d");
    cmd->add_option("--samples", project->samples, "N x N sub-samples per output pixel")
        ->check(CLI::Range(1, 16))
        ->capture_default_str();
    cmd->callback([project] { runProject(*project); });
}

}  // namespace lumo::app
