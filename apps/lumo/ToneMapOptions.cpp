#include "ToneMapOptions.h"

#include "lumo/core/Error.h"

namespace lumo::app {

image::ToneMapSettings ToneMapCliOptions::settings() const {
    image::ToneMapSettings s;
    const auto parsed = image::parseToneMapOperator(op);
    if (!parsed) throw Error("--tonemap: unknown operator \"" + op + "\"");
    s.op = *parsed;
    s.exposureEv = exposureEv;
    s.autoExposure = autoExposure;
    s.key = key;
    s.whitePoint = white;
    if (gamma) {
        s.transfer = image::TransferFunction::Gamma;
        s.gamma = *gamma;
    }
    return s;
}

void addToneMapOptions(CLI::App& command, ToneMapCliOptions& options) {
    command.add_option("--exposure", options.exposureEv, "Exposure in stops (scale = 2^EV)")
        ->capture_default_str();
    command
        .add_option("--tonemap", options.op,
                    "Tone-mapping operator for 8-bit outputs (HDR outputs are never tone mapped)")
        ->check(CLI::IsMember(image::toneMapOperatorNames()))
        ->capture_default_str();
    command.add_flag("--auto-exposure", options.autoExposure,
                     "Scale so the log-average luminance maps to --key");
    command.add_option("--key", options.key, "Middle-grey key for photographic / auto exposure")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    command
        .add_option("--white", options.white,
                    "White point (scene luminance after exposure) for reinhard/photographic")
        ->check(CLI::PositiveNumber);
    command.add_option("--gamma", options.gamma, "Encode with plain gamma G instead of sRGB")
        ->check(CLI::PositiveNumber);
}

}  // namespace lumo::app
