// lumo hdr info, lumo hdr convert
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "Commands.h"
#include "ToneMapOptions.h"
#include "lumo/core/Error.h"
#include "lumo/core/JsonWriter.h"
#include "lumo/core/Progress.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ImageOps.h"
#include "lumo/image/ImageStatistics.h"

namespace lumo::app {
namespace {

struct InfoOptions {
    std::string input;
    bool json = false;
};

const char* envmapName(image::EnvmapKind kind) {
    switch (kind) {
        case image::EnvmapKind::LatLong:
            return "latlong";
        case image::EnvmapKind::Cube:
            return "cube";
        case image::EnvmapKind::None:
            break;
    }
    return "none";
}

void runInfo(const InfoOptions& options) {
    const image::Image img = image::readImage(options.input);
    const auto stats = image::computeStatistics(img);
    const char* names1[] = {"Y"};
    const char* names4[] = {"R", "G", "B", "A"};
    auto channelName = [&](int c) { return img.channels() == 1 ? names1[0] : names4[c]; };
    const auto& meta = img.metadata();
    if (options.json) {
        lumo::JsonWriter j;
        j.beginObject();
        j.key("file").value(options.input);
        j.key("format").value(meta.sourceFormat);
        j.key("width").value(img.width());
        j.key("height").value(img.height());
        j.key("channels").value(img.channels());
        j.key("envmap").value(envmapName(meta.envmap));
        j.key("statistics").beginObject();
        for (int c = 0; c < img.channels(); ++c) {
            j.key(channelName(c)).beginObject();
            j.key("min").value(stats[c].min);
            j.key("max").value(stats[c].max);
            j.key("mean").value(stats[c].mean);
            j.key("nan").value(static_cast<double>(stats[c].nanCount));
            j.key("inf").value(static_cast<double>(stats[c].infCount));
            j.endObject();
        }
        j.endObject();
        j.key("header").beginArray();
        for (const auto& [key, value] : meta.header) {
            j.beginArray().value(key).value(value).endArray();
        }
        j.endArray();
        j.endObject();
        std::printf("%s\n", j.str().c_str());
        return;
    }
    std::printf("file      %s\n", options.input.c_str());
    std::printf("format    %s\n", meta.sourceFormat.c_str());
    std::printf("size      %d x %d, %d channel%s\n", img.width(), img.height(), img.channels(),
                img.channels() == 1 ? "" : "s");
    if (meta.envmap != image::EnvmapKind::None)
        std::printf("envmap    %s\n", envmapName(meta.envmap));
    std::printf("%-9s %14s %14s %14s %10s %10s\n", "channel", "min", "max", "mean", "NaN", "Inf");
    for (int c = 0; c < img.channels(); ++c)
        std::printf("%-9s %14.6g %14.6g %14.6g %10zu %10zu\n", channelName(c), stats[c].min,
                    stats[c].max, stats[c].mean, stats[c].nanCount, stats[c].infCount);
    if (!meta.header.empty()) {
        std::printf("header\n");
        for (const auto& [key, value] : meta.header)
            std::printf("  %s = %s\n", key.c_str(), value.c_str());
    }
}

struct ConvertOptions {
    std::string input;
    std::string output;
    ToneMapCliOptions toneMap;
    bool half = false;
    bool floatPixels = false;
    std::string compression = "zip";
    int pngBits = 8;
    bool flipX = false;
    bool flipY = false;
    std::string resize;
};

std::pair<int, int> parseSize(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::istringstream s(text);
    if (!(s >> w >> x >> h) || (x != 'x' && x != 'X') || (s >> extra) || w <= 0 || h <= 0 ||
        static_cast<std::int64_t>(w) * h > image::kMaxPixels)
        throw Error("--resize: expected WIDTHxHEIGHT with positive sizes, such as 512x256, got \"" +
                    text + "\"");
    return {w, h};
}

void runConvert(const ConvertOptions& options) {
    image::WriteOptions write;
    write.toneMap = options.toneMap.settings();
    write.exrPixelType = options.half ? image::ExrPixelType::Half : image::ExrPixelType::Float;
    write.exrCompression = options.compression == "piz"    ? image::ExrCompression::Piz
                           : options.compression == "none" ? image::ExrCompression::None
                                                           : image::ExrCompression::Zip;
    write.pngBits = options.pngBits;
    const auto outputFormat = image::requireOutputFormat(options.output);
    std::optional<std::pair<int, int>> size;
    if (!options.resize.empty()) size = parseSize(options.resize);

    // Three coarse steps; the bar shows only when they take more than a second.
    Progress progress("convert", 3);
    image::Image img = image::readImage(options.input);
    progress.advance();
    if (options.flipX) image::flipHorizontal(img);
    if (options.flipY) image::flipVertical(img);
    if (size) img = image::resize(img, size->first, size->second);
    // HDR outputs carry the exposure in their values; 8-bit outputs apply it in the tone mapper.
    if (image::isHdrFormat(outputFormat) && options.toneMap.exposureEv != 0.0f)
        image::scaleColour(img, std::exp2(options.toneMap.exposureEv));
    progress.advance();
    image::writeImage(options.output, img, write);
    progress.advance();
}

}  // namespace

void addHdrInfoCommand(CLI::App& hdr) {
    auto info = std::make_shared<InfoOptions>();
    CLI::App* infoCmd = hdr.add_subcommand(
        "info",
        "Print an image's format, size, per-channel min/max/mean, NaN/Inf counts and "
        "header");
    infoCmd->add_option("file", info->input, "Image file")->required()->check(CLI::ExistingFile);
    infoCmd->add_flag("--json", info->json, "Print JSON");
    infoCmd->callback([info] { runInfo(*info); });
}

void addHdrConvertCommand(CLI::App& hdr) {
    auto convert = std::make_shared<ConvertOptions>();
    CLI::App* convertCmd =
        hdr.add_subcommand("convert",
                           "Convert between image formats (.hdr .pfm .exr .tif .png .jpg); 8-bit "
                           "outputs are tone mapped");
    convertCmd->add_option("input", convert->input, "Input image")
        ->required()
        ->check(CLI::ExistingFile);
    convertCmd->add_option("output", convert->output, "Output image; format from extension")
        ->required();
    addToneMapOptions(*convertCmd, convert->toneMap);
    auto* half = convertCmd->add_flag("--half", convert->half, "OpenEXR output: 16-bit half");
    convertCmd->add_flag("--float", convert->floatPixels, "OpenEXR output: 32-bit float (default)")
        ->excludes(half);
    convertCmd->add_option("--compression", convert->compression, "OpenEXR compression")
        ->check(CLI::IsMember({"zip", "piz", "none"}))
        ->capture_default_str();
    convertCmd->add_option("--png-bits", convert->pngBits, "PNG output: 8 or 16 bits")
        ->check(CLI::IsMember({8, 16}))
        ->capture_default_str();
    convertCmd->add_flag("--flip-x", convert->flipX, "Mirror left and right");
    convertCmd->add_flag("--flip-y", convert->flipY, "Mirror top and bottom");
    convertCmd->add_option("--resize", convert->resize, "Resample to WIDTHxHEIGHT");
    convertCmd->callback([convert] { runConvert(*convert); });
}

}  // namespace lumo::app
