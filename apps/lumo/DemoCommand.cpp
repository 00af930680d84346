// lumo demo: until a renderer exists, writes a sky made in code (libs/image TestPatterns) as
// .hdr, .exr and a tone-mapped .png.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "Commands.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/TestPatterns.h"

namespace lumo::app {
namespace {

struct DemoOptions {
    std::string outputDir = "out";
    int width = 1024;
};

void runDemo(const DemoOptions& options) {
    const std::filesystem::path dir = options.outputDir;
    std::filesystem::create_directories(dir);
    const image::Image sky = image::makeSkyPanorama(options.width, options.width / 2);
    image::WriteOptions write;
    write.toneMap.autoExposure = true;
    for (const char* name : {"demo.hdr", "demo.exr", "demo.png"}) {
        image::writeImage(dir / name, sky, write);
        std::printf("wrote %s\n", (dir / name).c_str());
    }
}

}  // namespace

void addDemoCommand(CLI::App& app) {
    auto options = std::make_shared<DemoOptions>();
    CLI::App* demo = app.add_subcommand(
        "demo", "Write the demo image (a procedural sky panorama) as .hdr, .exr and .png");
    demo->add_option("-o,--output", options->outputDir, "Output folder")->capture_default_str();
    demo->add_option("--width", options->width, "Panorama width in pixels (height is half)")
        ->check(CLI::Range(16, 16384))
        ->capture_default_str();
    demo->callback([options] { runDemo(*options); });
}

}  // namespace lumo::app
