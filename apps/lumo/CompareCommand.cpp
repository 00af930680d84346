// lumo compare A B: error metrics of image A against the reference B, and an error heat map.
#include <cstdio>
#include <memory>

#include "Commands.h"
#include "lumo/image/ImageCompare.h"
#include "lumo/image/ImageIO.h"

namespace lumo::app {
namespace {

struct CompareCliOptions {
    std::string a;
    std::string b;
    bool json = false;
    std::string heatmap;
    std::string heatmapMetric = "relative";
    float heatmapMax = 0.0f;
    float epsilon = 1e-2f;
    int ignoreBorder = 0;
    std::string mask;
};

void runCompare(const CompareCliOptions& options) {
    const image::Image a = image::readImage(options.a);
    const image::Image b = image::readImage(options.b);
    image::Image mask;
    image::CompareOptions compare;
    compare.epsilon = options.epsilon;
    compare.ignoreBorder = options.ignoreBorder;
    if (!options.mask.empty()) {
        mask = image::convertChannels(image::readImage(options.mask), 1);
        compare.mask = &mask;
    }
    const image::ImageDifference difference = image::compareImages(a, b, compare);
    if (!options.heatmap.empty()) {
        const auto metric = options.heatmapMetric == "absolute" ? image::HeatmapMetric::Absolute
                                                                : image::HeatmapMetric::Relative;
        const image::Image heat = image::errorHeatmap(a, b, metric, options.heatmapMax, compare);
        // The heat map is already display-encoded: write it without tone mapping.
        image::WriteOptions write;
        write.toneMap.op = image::ToneMapOperator::Clamp;
        write.toneMap.transfer = image::TransferFunction::Linear;
        image::writeImage(options.heatmap, heat, write);
    }
    if (options.json)
        std::printf("%s\n", image::toJson(difference).c_str());
    else
        std::fputs(image::toText(difference).c_str(), stdout);
}

}  // namespace

void addCompareCommand(CLI::App& app) {
    auto options = std::make_shared<CompareCliOptions>();
    CLI::App* cmd = app.add_subcommand(
        "compare",
        "Error metrics of image A against reference B: RMSE, relative MSE, PSNR, max "
        "error, mean relative error, log-luminance correlation, best-fit scale");
    cmd->add_option("a", options->a, "Image to test")->required()->check(CLI::ExistingFile);
    cmd->add_option("b", options->b, "Reference image")->required()->check(CLI::ExistingFile);
    cmd->add_flag("--json", options->json, "Print JSON");
    cmd->add_option("--heatmap", options->heatmap, "Write a per-pixel error heat map (.png)");
    cmd->add_option("--heatmap-metric", options->heatmapMetric, "Heat map error measure")
        ->check(CLI::IsMember({"relative", "absolute"}))
        ->capture_default_str();
    cmd->add_option("--heatmap-max", options->heatmapMax,
                    "Error at the top of the heat map scale (0: the 99th percentile)")
        ->capture_default_str();
    cmd->add_option("--epsilon", options->epsilon,
                    "Added to the reference in relative metrics: (a-b)^2/(b^2+eps)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--ignore-border", options->ignoreBorder, "Skip pixels this close to the edge")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--mask", options->mask, "Compare only where this image is > 0.5")
        ->check(CLI::ExistingFile);
    cmd->callback([options] { runCompare(*options); });
}

}  // namespace lumo::app
