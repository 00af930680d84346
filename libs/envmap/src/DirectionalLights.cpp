#include "lumo/envmap/DirectionalLights.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/common.hpp>

#include "lumo/core/Check.h"
#include "lumo/core/JsonWriter.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ToneMap.h"

namespace lumo::envmap {
namespace {

// Six significant digits; -0 printed as 0 so outputs compare as text.
std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v + 0.0);
    return buffer;
}

std::string triple(glm::vec3 v) {
    return number(v.x) + " " + number(v.y) + " " + number(v.z);
}

void plot(image::Image& image, int x, int y, glm::vec3 colour) {
    // Longitude wraps; latitude clips.
    if (y < 0 || y >= image.height()) return;
    x = ((x % image.width()) + image.width()) % image.width();
    image.setRgb(x, y, colour);
}

}  // namespace

glm::dvec3 totalPower(std::span<const DirectionalLight> lights) {
    glm::dvec3 sum(0.0);
    for (const DirectionalLight& light : lights) sum += glm::dvec3(light.power);
    return sum;
}

std::string lightsToText(std::span<const DirectionalLight> lights) {
    std::string out = "# direction x y z (unit, towards the light)  power r g b (W m^-2)\n";
    for (const DirectionalLight& light : lights)
        out += triple(light.direction) + " " + triple(light.power) + "\n";
    return out;
}

void writeLightsJson(JsonWriter& json, std::span<const DirectionalLight> lights) {
    json.beginArray();
    for (const DirectionalLight& light : lights) {
        json.beginObject().key("direction").beginArray();
        for (int c = 0; c < 3; ++c) json.value(static_cast<double>(light.direction[c]));
        json.endArray().key("power").beginArray();
        for (int c = 0; c < 3; ++c) json.value(static_cast<double>(light.power[c]));
        json.endArray().endObject();
    }
    json.endArray();
}

std::string lightsToJson(std::span<const DirectionalLight> lights) {
    JsonWriter json;
    json.beginObject().key("lights");
    writeLightsJson(json, lights);
    json.endObject();
    return json.str() + "\n";
}

std::string lightsToVrml(std::span<const DirectionalLight> lights) {
    float scale = 0.0f;
    for (const DirectionalLight& light : lights)
        scale = std::max({scale, light.power.r, light.power.g, light.power.b});
    std::string out = "#VRML V2.0 utf8\n";
    out += "# lumo hdr lights: " + std::to_string(lights.size()) + " directional lights\n";
    out += "# power = S * intensity * color, S = " + number(scale) +
           " W m^-2 (the largest RGB component of any light; VRML97 limits intensity to [0, 1])\n";
    for (const DirectionalLight& light : lights) {
        const float peak = std::max({light.power.r, light.power.g, light.power.b});
        glm::vec3 colour(0.0f);
        float intensity = 0.0f;
        if (peak > 0.0f && scale > 0.0f) {
            colour = glm::max(light.power / peak, glm::vec3(0.0f));
            intensity = peak / scale;
        }
        out += "DirectionalLight { direction " + triple(-light.direction) + " color " +
               triple(colour) + " intensity " + number(intensity) + " }\n";
    }
    return out;
}

image::Image drawLightMap(const Environment& latLong, std::span<const DirectionalLight> lights,
                          std::span<const MapRegion> regions) {
    LUMO_CHECK(latLong.layout().projection == Projection::LatLong);
    image::ToneMapSettings settings;
    settings.autoExposure = true;
    image::Image display = image::toneMap(latLong.image(), settings);
    const glm::vec3 red(1.0f, 0.0f, 0.0f);
    const glm::vec3 green(0.0f, 1.0f, 0.0f);
    for (const MapRegion& r : regions) {
        for (int x = r.x0; x < r.x1; ++x) {
            plot(display, x, r.y0, red);
            plot(display, x, r.y1 - 1, red);
        }
        for (int y = r.y0; y < r.y1; ++y) {
            plot(display, r.x0, y, red);
            plot(display, r.x1 - 1, y, red);
        }
    }
    const MapGeometry& geometry = latLong.geometry();
    for (const DirectionalLight& light : lights) {
        const glm::ivec2 p = geometry.texelOf(light.direction);
        for (int k = -2; k <= 2; ++k) {
            plot(display, p.x + k, p.y, green);
            plot(display, p.x, p.y + k, green);
        }
    }
    return display;
}

void writeLightMap(const std::filesystem::path& path, const image::Image& display) {
    image::WriteOptions options;
    options.toneMap.op = image::ToneMapOperator::Clamp;
    options.toneMap.transfer = image::TransferFunction::Linear;
    image::writeImage(path, display, options);
}

}  // namespace lumo::envmap
