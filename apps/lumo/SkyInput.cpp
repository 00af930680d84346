#include "SkyInput.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <regex>
#include <string_view>
#include <utility>
#include <vector>

#include "lumo/core/Error.h"
#include "lumo/envmap/SkyMap.h"
#include "lumo/envmap/SunPosition.h"

namespace lumo::app {
namespace {

using envmap::Projection;

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string optionName(const SkyCliOptions& o, const char* name) {
    return "--" + o.prefix + name;
}

// The usage rules CLI11 cannot say: one of the two ways of placing the sun, complete. False when
// neither is given.
bool checkSunUsage(const SkyCliOptions& o) {
    const auto n = [&o](const char* name) { return optionName(o, name); };
    const std::string clockNames = n("date") + ", " + n("time") + ", " + n("utc-offset") + ", " +
                                   n("lat") + " and " + n("lon");
    const bool angles = o.elevation || o.azimuth;
    const bool clock = o.date || o.time || o.utcOffset || o.latitude || o.longitude;
    if (angles && clock)
        throw CLI::ValidationError(n("elevation") + " and " + n("azimuth") +
                                   " cannot be combined with " + clockNames);
    if (angles && !o.elevation)
        throw CLI::ValidationError(n("azimuth") + " needs " + n("elevation"));
    if (angles && !o.azimuth) throw CLI::ValidationError(n("elevation") + " needs " + n("azimuth"));
    if (clock) {
        std::vector<std::string> missing;
        if (!o.date) missing.push_back(n("date"));
        if (!o.time) missing.push_back(n("time"));
        if (!o.utcOffset) missing.push_back(n("utc-offset"));
        if (!o.latitude) missing.push_back(n("lat"));
        if (!o.longitude) missing.push_back(n("lon"));
        if (!missing.empty()) {
            std::string list;
            for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
            throw CLI::ValidationError(clockNames + " go together: missing " + list);
        }
    }
    return angles || clock;
}

envmap::SolarTime parseSolarTime(const SkyCliOptions& o) {
    const auto n = [&o](const char* name) { return optionName(o, name); };
    envmap::SolarTime t;
    std::smatch m;
    static const std::regex dateForm(R"((\d{4})-(\d{2})-(\d{2}))");
    if (!std::regex_match(*o.date, m, dateForm))
        throw Error(n("date") + ": expected YYYY-MM-DD, got \"" + *o.date + "\"");
    t.year = std::stoi(m[1]);
    t.month = std::stoi(m[2]);
    t.day = std::stoi(m[3]);
    checkOptionRange(n("date") + ": year", t.year, 1901, 2099);
    checkOptionRange(n("date") + ": month", t.month, 1, 12);
    checkOptionRange(n("date") + ": day", t.day, 1, envmap::daysInMonth(t.year, t.month));
    static const std::regex timeForm(R"((\d{1,2}):(\d{2})(?::(\d{2}(?:\.\d*)?))?)");
    if (!std::regex_match(*o.time, m, timeForm))
        throw Error(n("time") + ": expected HH:MM or HH:MM:SS, got \"" + *o.time + "\"");
    const int hours = std::stoi(m[1]), minutes = std::stoi(m[2]);
    const double seconds = m[3].matched ? std::stod(m[3]) : 0.0;
    checkOptionRange(n("time") + ": hours", hours, 0, 23);
    checkOptionRange(n("time") + ": minutes", minutes, 0, 59);
    if (!(seconds < 60)) checkOptionRange(n("time") + ": seconds", seconds, 0, 59.999);
    t.hours = hours + minutes / 60.0 + seconds / 3600.0;
    checkOptionRange(n("utc-offset"), *o.utcOffset, -14, 14, " hours");
    checkOptionRange(n("lat"), *o.latitude, -90, 90, " degrees");
    checkOptionRange(n("lon"), *o.longitude, -180, 180, " degrees");
    t.utcOffsetHours = *o.utcOffset;
    t.latitudeDegrees = *o.latitude;
    t.longitudeDegrees = *o.longitude;
    return t;
}

image::Image renderSky(const envmap::SkyParameters& sky, envmap::MapLayout layout, int size) {
    envmap::SkyMapOptions map;
    map.layout = layout;
    map.size = size;
    map.samples = kSkySamples;
    map.progress = false;
    return envmap::renderSkyMap(envmap::PreethamSky(sky), map);
}

constexpr std::string_view kSkyUrn = "urn:lumo:sky:";
// VRML's face names in OpenGL face order (+X, -X, +Y, -Y, +Z, -Z).
constexpr std::array<std::string_view, 6> kFaceNames{"right",  "left", "top",
                                                     "bottom", "back", "front"};

// The images of one sky, each made on first use.
class SkyImages {
public:
    explicit SkyImages(const envmap::SkyParameters& sky) : sky_(sky) {}

    std::shared_ptr<const image::Image> image(std::string_view name) {
        if (name == "latlong") {
            if (!latLong_)
                latLong_ = std::make_shared<const image::Image>(
                    renderSky(sky_, {Projection::LatLong}, kSkyLatLongWidth));
            return latLong_;
        }
        if (name == "spheremap") {
            if (!sphereMap_) {
                envmap::SkyParameters mirrored = sky_;
                mirrored.sunAzimuthDegrees = std::fmod(540.0 - sky_.sunAzimuthDegrees, 360.0);
                sphereMap_ = std::make_shared<const image::Image>(
                    renderSky(mirrored, {Projection::MirrorBall}, kSkySphereMapSize));
            }
            return sphereMap_;
        }
        const auto face = std::find(kFaceNames.begin(), kFaceNames.end(), name);
        if (face == kFaceNames.end()) return nullptr;
        if (!faces_[0]) {
            auto split = envmap::splitFaces(
                renderSky(sky_, {Projection::Cube, envmap::CubeLayout::Faces}, kSkyCubeFaceSize));
            for (std::size_t f = 0; f < 6; ++f)
                faces_[f] = std::make_shared<const image::Image>(std::move(split[f]));
        }
        return faces_[static_cast<std::size_t>(face - kFaceNames.begin())];
    }

private:
    envmap::SkyParameters sky_;
    std::shared_ptr<const image::Image> latLong_;
    std::shared_ptr<const image::Image> sphereMap_;
    std::array<std::shared_ptr<const image::Image>, 6> faces_;
};

}  // namespace

void checkOptionRange(const std::string& option, double value, double lo, double hi,
                      const char* unit) {
    if (!(value >= lo && value <= hi))
        throw Error(option + " must be in [" + number(lo) + ", " + number(hi) + "]" + unit +
                    ", got " + number(value));
}

void addSkyOptions(CLI::App& cmd, SkyCliOptions& options, const std::string& prefix) {
    options.prefix = prefix;
    const auto n = [&options](const char* name) { return optionName(options, name); };
    cmd.add_option(n("elevation"), options.elevation,
                   "Sun elevation above the horizon in degrees, 0..90");
    cmd.add_option(n("azimuth"), options.azimuth,
                   "Sun azimuth in degrees clockwise from north (-Z; east = +X), 0..360");
    cmd.add_option(n("date"), options.date, "Date YYYY-MM-DD (1901..2099), instead of angles");
    cmd.add_option(n("time"), options.time, "Local clock time HH:MM or HH:MM:SS");
    cmd.add_option(n("utc-offset"), options.utcOffset,
                   "Hours the local clock is ahead of UTC (-7 for UTC-7)");
    cmd.add_option(n("lat"), options.latitude, "Latitude in degrees, north positive");
    cmd.add_option(n("lon"), options.longitude, "Longitude in degrees, east positive");
    cmd.add_option(n("turbidity"), options.turbidity, "Atmospheric turbidity, 1.7..10")
        ->capture_default_str();
    cmd.add_option(n("ground-albedo"), options.groundAlbedo,
                   "Albedo of the diffuse ground below the horizon, 0..1")
        ->capture_default_str();
}

envmap::SkyParameters skyParameters(const SkyCliOptions& o, SunPosition position) {
    const auto n = [&o](const char* name) { return optionName(o, name); };
    envmap::SkyParameters sky;
    if (!checkSunUsage(o)) {
        if (position == SunPosition::Required)
            throw CLI::ValidationError("expected the sun's position: " + n("elevation") + " and " +
                                       n("azimuth") + ", or " + n("date") + ", " + n("time") +
                                       ", " + n("utc-offset") + ", " + n("lat") + " and " +
                                       n("lon"));
    } else if (o.elevation) {
        checkOptionRange(n("elevation"), *o.elevation, 0, 90, " degrees");
        checkOptionRange(n("azimuth"), *o.azimuth, 0, 360, " degrees");
        sky.sunElevationDegrees = *o.elevation;
        sky.sunAzimuthDegrees = *o.azimuth;
    } else {
        const envmap::SolarPosition sun = envmap::solarPosition(parseSolarTime(o));
        if (sun.elevationDegrees < 0)
            throw Error("the sun is below the horizon then (elevation " +
                        number(sun.elevationDegrees) +
                        " degrees); the sky model needs an elevation in [0, 90] degrees");
        sky.sunElevationDegrees = std::min(sun.elevationDegrees, 90.0);
        sky.sunAzimuthDegrees = sun.azimuthDegrees;
        std::printf("sun: elevation %.4f degrees, azimuth %.4f degrees\n", sun.elevationDegrees,
                    sun.azimuthDegrees);
    }
    checkOptionRange(n("turbidity"), o.turbidity, 1.7, 10);
    checkOptionRange(n("ground-albedo"), o.groundAlbedo, 0, 1);
    sky.turbidity = o.turbidity;
    sky.groundAlbedo = o.groundAlbedo;
    return sky;
}

envmap::Environment skyEnvironment(const envmap::SkyParameters& sky) {
    const envmap::MapLayout cube{Projection::Cube, envmap::CubeLayout::Faces};
    return envmap::Environment(renderSky(sky, cube, kSkyEnvironmentFaceSize), cube);
}

scene::ImageUrlResolver skyUrlResolver(const envmap::SkyParameters& sky) {
    auto images = std::make_shared<SkyImages>(sky);
    return [images](const std::string& url) -> std::shared_ptr<const image::Image> {
        if (!url.starts_with(kSkyUrn)) return nullptr;
        const std::string_view name = std::string_view(url).substr(kSkyUrn.size());
        if (auto image = images->image(name)) return image;
        throw Error("lumo's sky has no image \"" + std::string(name) +
                    "\" (expected latlong, spheremap, right, left, top, bottom, front or back)");
    };
}

}  // namespace lumo::app
