// The tone-mapping options shared by every subcommand that writes 8-bit images.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "lumo/image/ToneMap.h"

namespace lumo::app {

struct ToneMapCliOptions {
    float exposureEv = 0.0f;
    std::string op = "aces";
    bool autoExposure = false;
    float key = 0.18f;
    std::optional<float> white;
    std::optional<float> gamma;  // plain gamma instead of the sRGB curve

    image::ToneMapSettings settings() const;
};

void addToneMapOptions(CLI::App& command, ToneMapCliOptions& options);

}  // namespace lumo::app
