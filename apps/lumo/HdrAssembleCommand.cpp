// lumo hdr assemble: bracketed 8-bit exposures -> linear HDR radiance (HdrAssembly.h).
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"
#include "lumo/core/Error.h"
#include "lumo/core/Progress.h"
#include "lumo/image/ExposureAlignment.h"
#include "lumo/image/ExposureList.h"
#include "lumo/image/HdrAssembly.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ResponseCurve.h"

namespace lumo::app {
namespace {

struct AssembleOptions {
    std::string list;
    std::vector<std::string> images;
    std::string times;
    std::string output;
    std::string method = "debevec";
    float lambda = 10.0f;
    std::string saveResponse;
    std::string response;
    bool align = false;
};

// The frames' paths and exposures, from --list, --times or the images' EXIF.
image::ExposureStack loadStack(const AssembleOptions& options) {
    std::vector<image::ExposureEntry> entries;
    if (!options.list.empty()) {
        entries = image::readExposureList(options.list);
    } else if (options.images.empty()) {
        throw Error("no images: give --list FILE or IMAGES... with --times");
    } else {
        std::vector<double> times;
        if (!options.times.empty()) {
            times = image::parseExposureTimes(options.times, "--times");
            if (times.size() != options.images.size())
                throw Error("--times: got " + std::to_string(times.size()) +
                            " exposure times for " + std::to_string(options.images.size()) +
                            " images");
        }
        for (std::size_t j = 0; j < options.images.size(); ++j)
            entries.push_back({options.images[j], times.empty()
                                                      ? image::readExifExposure(options.images[j])
                                                      : times[j]});
    }
    image::ExposureStack stack;
    Progress progress("read", entries.size());
    for (const auto& entry : entries) {
        stack.frames.push_back(image::readCodeImage(entry.path));
        stack.exposures.push_back(entry.exposure);
        progress.advance();
    }
    image::checkStack(stack);
    return stack;
}

void runAssemble(const AssembleOptions& options) {
    const auto format = image::formatFromExtension(options.output);
    if (format == image::ImageFormat::Unknown || !image::isHdrFormat(format))
        throw Error({options.output},
                    "an assembled HDR image needs an HDR output: expected .hdr, .exr or .pfm");
    image::ExposureStack stack = loadStack(options);
    if (options.align) image::alignStack(stack);
    image::ResponseCurve curve;
    if (!options.response.empty()) {
        curve = image::loadResponseCurve(options.response);
        if (curve.channels() != stack.frames.front().channels)
            throw Error({options.response}, "response curve has " +
                                                std::to_string(curve.channels()) +
                                                " channels, the images " +
                                                std::to_string(stack.frames.front().channels));
    } else if (options.method == "robertson") {
        curve = image::recoverResponseRobertson(stack);
    } else {
        curve = image::recoverResponseDebevec(stack, {.lambda = options.lambda});
    }
    if (!options.saveResponse.empty()) image::saveResponseCurve(options.saveResponse, curve);
    const image::MergeMethod method = options.method == "robertson" ? image::MergeMethod::Robertson
                                      : options.method == "debevec-hat"
                                          ? image::MergeMethod::DebevecHat
                                          : image::MergeMethod::Debevec;
    image::writeImage(options.output, image::mergeExposures(stack, curve, method));
}

}  // namespace

void addHdrAssembleCommand(CLI::App& hdr) {
    auto options = std::make_shared<AssembleOptions>();
    CLI::App* cmd = hdr.add_subcommand(
        "assemble",
        "Merge bracketed 8-bit exposures into linear HDR radiance (Debevec & Malik 1997, "
        "Robertson et al. 2003)");
    auto* list = cmd->add_option("--list", options->list,
                                 "Exposure list: `name seconds` or HDR Shop's "
                                 "`name 1/shutter f-stop gain ND` lines")
                     ->check(CLI::ExistingFile);
    cmd->add_option("images", options->images, "8-bit images (PNG, JPEG, ...)")->excludes(list);
    cmd->add_option("--times", options->times,
                    "Exposure times in seconds, T1,T2,... (else EXIF of JPEGs)")
        ->excludes(list);
    cmd->add_option("-o,--output", options->output, "HDR output (.hdr .exr .pfm)")->required();
    cmd->add_option("--method", options->method,
                    "debevec (SNR-weighted eq. 6), debevec-hat (eq. 6 as printed) or robertson")
        ->check(CLI::IsMember({"debevec", "debevec-hat", "robertson"}))
        ->capture_default_str();
    cmd->add_option("--lambda", options->lambda, "Debevec smoothness weight, > 0")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--save-response", options->saveResponse,
                    "Write the response curve (text, ResponseCurve.h)");
    cmd->add_option("--response", options->response,
                    "Use this response curve instead of recovering one")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--align", options->align,
                  "Align hand-held frames first (Ward 2003 median threshold bitmaps, translation)");
    cmd->callback([options] { runAssemble(*options); });
}

}  // namespace lumo::app
