#include "lumo/image/TestPatterns.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

namespace lumo::image {

Image makeSkyPanorama(int width, int height) {
    Image image(width, height, 3);
    const float sunElevation = glm::radians(35.0f);
    const float sunAzimuth = glm::radians(45.0f);  // clockwise from -Z towards +X
    const glm::vec3 sun(std::sin(sunAzimuth) * std::cos(sunElevation), std::sin(sunElevation),
                        -std::cos(sunAzimuth) * std::cos(sunElevation));
    const float sunCos = std::cos(glm::radians(1.5f));  // disc angular radius: 1.5 degrees
    const glm::vec3 zenith(0.25f, 0.45f, 1.1f), horizon(1.4f, 1.6f, 1.9f);
    const glm::vec3 ground(0.18f, 0.15f, 0.12f), sunRadiance(2.0e4f, 1.8e4f, 1.5e4f);
    for (int y = 0; y < height; ++y) {
        const float theta = glm::pi<float>() * (static_cast<float>(y) + 0.5f) / height;  // from +Y
        for (int x = 0; x < width; ++x) {
            const float phi =
                glm::two_pi<float>() * ((static_cast<float>(x) + 0.5f) / width - 0.5f);
            const glm::vec3 d(std::sin(phi) * std::sin(theta), std::cos(theta),
                              -std::cos(phi) * std::sin(theta));
            glm::vec3 c;
            if (d.y >= 0) {
                const float t = std::pow(d.y, 0.5f);
                c = glm::mix(horizon, zenith, t);
                const float toSun = glm::dot(d, sun);
                c += glm::vec3(3.0f, 2.6f, 2.0f) * std::pow(std::max(toSun, 0.0f), 64.0f);  // glow
                if (toSun > sunCos) c = sunRadiance;
            } else {
                c = ground * (0.6f + 0.4f * std::exp(8.0f * d.y));
            }
            image.setRgb(x, y, c);
        }
    }
    return image;
}

}  // namespace lumo::image
