// lumo hdr lights: directional lights from an environment, by median cut (Debevec 2005) or
// energy-weighted spherical k-means (LightGen-like), as text, JSON or VRML97 (libs/envmap).
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"
#include "EnvironmentInput.h"
#include "lumo/core/Error.h"
#include "lumo/core/JsonWriter.h"
#include "lumo/envmap/AmbientCube.h"
#include "lumo/envmap/DirectionalLights.h"
#include "lumo/envmap/Environment.h"
#include "lumo/envmap/LightClusters.h"
#include "lumo/envmap/MedianCut.h"
#include "lumo/image/ImageIO.h"

namespace lumo::app {
namespace {

using envmap::CubeLayout;
using envmap::MapLayout;
using envmap::Projection;

struct LightsOptions {
    EnvironmentInput input;
    std::string method = "median-cut";
    int count = 16;
    std::string format = "text";
    std::string map;
    bool ambientCube = false;
};

constexpr std::array<const char*, 6> kFaceNames{"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

std::string number(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", static_cast<double>(v) + 0.0);
    return buffer;
}

std::string format(const LightsOptions& options,
                   const std::vector<envmap::DirectionalLight>& lights,
                   const envmap::AmbientCube* cube) {
    if (options.format == "json") {
        JsonWriter json;
        json.beginObject().key("lights");
        envmap::writeLightsJson(json, lights);
        if (cube) {
            json.key("ambientCube").beginObject();
            for (int f = 0; f < 6; ++f) {
                json.key(kFaceNames[f]).beginArray();
                for (int c = 0; c < 3; ++c) json.value(static_cast<double>((*cube)[f][c]));
                json.endArray();
            }
            json.endObject();
        }
        json.endObject();
        return json.str() + "\n";
    }
    std::string out =
        options.format == "vrml" ? envmap::lightsToVrml(lights) : envmap::lightsToText(lights);
    if (cube) {
        out += "# ambient cube (McTaggart 2004), radiance r g b per axis\n";
        for (int f = 0; f < 6; ++f)
            out += std::string("# ambient ") + kFaceNames[f] + " " + number((*cube)[f].r) + " " +
                   number((*cube)[f].g) + " " + number((*cube)[f].b) + "\n";
    }
    return out;
}

void runLights(const LightsOptions& options) {
    const bool medianCut = options.method == "median-cut";
    if (medianCut && (options.count & (options.count - 1)) != 0)
        throw Error("--count: median cut makes a power of two of lights (1, 2, 4, 8, ...), got " +
                    std::to_string(options.count));
    if (!options.map.empty() && image::formatFromExtension(options.map) != image::ImageFormat::Png)
        throw Error({options.map}, "--map writes a PNG image: expected a .png file name");
    const envmap::Environment source = loadEnvironment(options.input);

    std::vector<envmap::DirectionalLight> lights;
    std::vector<envmap::MapRegion> regions;
    std::unique_ptr<envmap::Environment> latLong;
    if (medianCut || !options.map.empty())
        latLong = std::make_unique<envmap::Environment>(envmap::latLongEnvironment(source));
    if (medianCut) {
        envmap::MedianCutResult cut = envmap::medianCut(*latLong, options.count);
        lights = std::move(cut.lights);
        regions = std::move(cut.regions);
    } else {
        envmap::ClusterOptions cluster;
        cluster.lightCount = options.count;
        lights = envmap::clusterLights(source, cluster);
    }
    envmap::AmbientCube cube{};
    if (options.ambientCube) cube = envmap::ambientCube(source);
    if (!options.map.empty())
        envmap::writeLightMap(options.map, envmap::drawLightMap(*latLong, lights, regions));
    const std::string text = format(options, lights, options.ambientCube ? &cube : nullptr);
    std::fwrite(text.data(), 1, text.size(), stdout);
}

}  // namespace

void addHdrLightsCommand(CLI::App& hdr) {
    auto lights = std::make_shared<LightsOptions>();
    CLI::App* cmd = hdr.add_subcommand(
        "lights",
        "Directional lights from a panorama: median cut (Debevec 2005) or energy-weighted "
        "k-means clustering; power = sum of radiance x solid angle (W m^-2)");
    addEnvironmentInput(*cmd, lights->input);
    cmd->add_option("--method", lights->method, "median-cut or cluster")
        ->check(CLI::IsMember({"median-cut", "cluster"}))
        ->capture_default_str();
    cmd->add_option("--count", lights->count, "Number of lights (median cut: a power of two)")
        ->check(CLI::Range(1, envmap::kMaxLights))
        ->capture_default_str();
    cmd->add_option("--format", lights->format, "Output on stdout: text, json or vrml")
        ->check(CLI::IsMember({"text", "json", "vrml"}))
        ->capture_default_str();
    cmd->add_option("--map", lights->map,
                    "Also write the tone-mapped lat-long map with the regions and lights drawn "
                    "(PNG)");
    cmd->add_flag("--ambient-cube", lights->ambientCube,
                  "Also print the six colours of a Half-Life 2 ambient cube");
    cmd->callback([lights] { runLights(*lights); });
}

}  // namespace lumo::app
