// Directional lights extracted from an environment (median cut, clustering) and their writers.
//
// Units: an environment holds radiance L (W m^-2 sr^-1, or whatever scene-referred unit the map
// uses per steradian). A light's `power` is the radiance of the part of the sphere it stands for
// integrated over solid angle, P = sum L dOmega: W m^-2 (sr^0), the irradiance the light
// delivers to a surface facing it. The lights of one map sum to the map's integral of L dOmega.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "lumo/core/JsonWriter.h"
#include "lumo/envmap/Environment.h"
#include "lumo/image/Image.h"

namespace lumo::envmap {

struct DirectionalLight {
    glm::vec3 direction{0.0f, 1.0f, 0.0f};  // unit, pointing FROM the scene TO the light
    glm::vec3 power{0.0f};                  // RGB, sum of L dOmega, W m^-2
};

// A rectangle of lat-long pixels [x0, x1) x [y0, y1), for drawing median-cut regions.
struct MapRegion {
    int x0 = 0;
    int y0 = 0;
    int x1 = 0;
    int y1 = 0;
};

// Sum of the lights' powers, in double precision.
glm::dvec3 totalPower(std::span<const DirectionalLight> lights);

// One comment line, then one line per light: "x y z r g b" (direction, power).
std::string lightsToText(std::span<const DirectionalLight> lights);
// {"lights":[{"direction":[x,y,z],"power":[r,g,b]},...]}.
std::string lightsToJson(std::span<const DirectionalLight> lights);
// The array of lightsToJson, written as the next value of `json` (to embed it in a larger
// document).
void writeLightsJson(JsonWriter& json, std::span<const DirectionalLight> lights);
// A VRML97 file of DirectionalLight nodes. VRML's direction is the way the light travels (from
// the light into the scene): minus ours. VRML limits color and intensity to [0, 1], so power =
// S * intensity * color with color = power / max(power.rgb) and one common scale S = the largest
// RGB component over all lights (the brightest light gets intensity 1); S is written in a
// comment line. Lights whose largest component is <= 0 get color 0 0 0, intensity 0.
std::string lightsToVrml(std::span<const DirectionalLight> lights);

// The lat-long map `latLong` tone mapped (ACES, automatic exposure, sRGB-encoded values in
// [0, 1]) with the regions' borders drawn in red and each light's position as a green cross,
// as in Debevec 2005, Fig. 3. Requires a lat-long environment.
image::Image drawLightMap(const Environment& latLong, std::span<const DirectionalLight> lights,
                          std::span<const MapRegion> regions);
// Writes an image of display values (drawLightMap's) as an 8-bit PNG without tone mapping it
// again. Atomic, like every image writer.
void writeLightMap(const std::filesystem::path& path, const image::Image& display);

}  // namespace lumo::envmap
