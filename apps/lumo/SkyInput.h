// The procedural clear sky on the command line, one definition for `lumo hdr sky`, `lumo trace`
// and `lumo demo`: its options, the sky as an environment, and the images that scenes name with
// `urn:lumo:sky:NAME` urls (so a scene lit by the sky needs no file).
//
// The sky is envmap::PreethamSky (Preetham et al. 1999, sun disc, diffuse ground; units kcd/m^2,
// luminance-scaled Rec.709). Its default parameters, envmap::SkyParameters{} (sun 35 deg up at
// azimuth 135, turbidity 3, ground albedo 0.3), are lumo's default sky and the sky of the demo
// scene examples/showroom.wrl, whose sun DirectionalLight is checked against them by
// apps/lumo/tests/Demo_test.cpp.
//
// urn:lumo:sky:NAME, NAME one of
//   latlong     HDR Shop lat-long, kSkyLatLongWidth x kSkyLatLongWidth / 2 (the centre looks north,
//               -Z)
//   spheremap   the OpenGL sphere map (GL_SPHERE_MAP, Blinn & Newell; TexGen SPHERE_MAP) of the
//               sky for an eye looking north (-Z) with +Y up: the mirror ball seen from the south,
//               kSkySphereMapSize across. The HDR Shop mirror ball looks the other way (its centre
//               is -Z); the sphere map is the mirror ball of the sky mirrored front to back,
//               z -> -z, which is the same sky with the sun at azimuth 180 - a.
//   right left top bottom front back
//               cube faces named as VRML's Background and HDRICubeMapTexture name them (right +X,
//               left -X, top +Y, bottom -Y, front -Z, back +Z), in OpenGL's orientation as every
//               cube face in lumo (DESIGN.md), kSkyCubeFaceSize square.
// Other names under urn:lumo:sky: are an error naming the url and the names; other urls are not
// the resolver's (the scene builder reads them as files).
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "lumo/envmap/Environment.h"
#include "lumo/envmap/PreethamSky.h"
#include "lumo/scene/SceneBuilder.h"

namespace lumo::app {

inline constexpr int kSkyLatLongWidth = 1024;
inline constexpr int kSkySphereMapSize = 512;
inline constexpr int kSkyCubeFaceSize = 256;
// The cube face edge of the environment `--sky` puts behind a scene: 5.7 texels per degree (the
// 256-texel faces of the urls would show a soft horizon in a 960-pixel image of a 50 degree
// view; a lat-long as sharp at the horizon would take 5 times the texels).
inline constexpr int kSkyEnvironmentFaceSize = 512;
// Sub-samples per texel, N x N (SkyMap.h).
inline constexpr int kSkySamples = 2;

// The sky's options: the sun by angles or by date, clock and place, and the atmosphere.
struct SkyCliOptions {
    std::optional<double> elevation;  // degrees above the horizon
    std::optional<double> azimuth;    // compass degrees, clockwise from north (-Z)
    std::optional<std::string> date;  // YYYY-MM-DD
    std::optional<std::string> time;  // local clock HH:MM[:SS]
    std::optional<double> utcOffset;  // hours
    std::optional<double> latitude;   // degrees, north positive
    std::optional<double> longitude;  // degrees, east positive
    double turbidity = envmap::SkyParameters{}.turbidity;
    double groundAlbedo = envmap::SkyParameters{}.groundAlbedo;
    // What addSkyOptions put before each option's name ("" gives --elevation, "sky-" gives
    // --sky-elevation); error messages use the same names.
    std::string prefix;
};

// Adds --PREFIXelevation, --PREFIXazimuth, --PREFIXdate, --PREFIXtime, --PREFIXutc-offset,
// --PREFIXlat, --PREFIXlon, --PREFIXturbidity and --PREFIXground-albedo to `command`.
void addSkyOptions(CLI::App& command, SkyCliOptions& options, const std::string& prefix = "");

enum class SunPosition {
    Required,         // one of the two ways of placing the sun must be given
    DefaultIfAbsent,  // neither: SkyParameters{}' sun
};

// The sky the options describe. Usage mistakes (angles and clock mixed, an incomplete set) throw
// CLI::ValidationError; values out of range throw lumo::Error naming the option, its range and
// the value. A sun placed by date and place is printed on stdout ("sun: elevation ...").
envmap::SkyParameters skyParameters(const SkyCliOptions& options, SunPosition position);

// lumo::Error "OPTION must be in [LO, HI]UNIT, got VALUE" unless lo <= value <= hi.
void checkOptionRange(const std::string& option, double value, double lo, double hi,
                      const char* unit = "");

// The sky as a cube environment with kSkyEnvironmentFaceSize faces.
envmap::Environment skyEnvironment(const envmap::SkyParameters& sky);

// The resolver of urn:lumo:sky: urls for scene::SceneBuildOptions::resolveImageUrl. Each image is
// made the first time it is asked for and kept by the resolver (the six faces are made together).
scene::ImageUrlResolver skyUrlResolver(const envmap::SkyParameters& sky);

}  // namespace lumo::app
