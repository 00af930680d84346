// OpenEXR through the OpenEXR 3 library. Every library exception becomes lumo::Error. Before
// OpenEXR sees a file, ExrFileCheck checks what the library would trust blindly.
#include "lumo/image/ExrCodec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include <Iex.h>
#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfPartType.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>
#include <ImfThreading.h>
#include <ImfTileDescription.h>
#include <ImfVersion.h>
#include <half.h>

#include "ExrFileCheck.h"
#include "ExrMemoryStream.h"
#include "lumo/core/Error.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

using detail::boxText;
using detail::checkExrFile;
using detail::ExrHeaderInfo;
using detail::MemoryIStream;

// OpenEXR's worker threads, started once for the whole process on first use.
int exrThreadCount() {
    static const int count = [] {
        Imf::setGlobalThreadCount(
            static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
        return Imf::globalThreadCount();
    }();
    return count;
}

std::string compressionName(Imf::Compression compression) {
    switch (compression) {
        case Imf::NO_COMPRESSION:
            return "none";
        case Imf::RLE_COMPRESSION:
            return "rle";
        case Imf::ZIPS_COMPRESSION:
            return "zips";
        case Imf::ZIP_COMPRESSION:
            return "zip";
        case Imf::PIZ_COMPRESSION:
            return "piz";
        case Imf::PXR24_COMPRESSION:
            return "pxr24";
        case Imf::B44_COMPRESSION:
            return "b44";
        case Imf::B44A_COMPRESSION:
            return "b44a";
        case Imf::DWAA_COMPRESSION:
            return "dwaa";
        case Imf::DWAB_COMPRESSION:
            return "dwab";
        default:
            return "unknown (" + std::to_string(int(compression)) + ")";
    }
}

std::string pixelTypeName(Imf::PixelType type) {
    switch (type) {
        case Imf::UINT:
            return "uint";
        case Imf::HALF:
            return "half";
        case Imf::FLOAT:
            return "float";
        default:
            return "unknown (" + std::to_string(int(type)) + ")";
    }
}

// The channels read for one layer ("" is the top level), by base name ("R", "Y", "RY", ...).
struct Layer {
    std::string prefix;  // "" or "diffuse."
    std::map<std::string, const Imf::Channel*> channels;

    bool has(const char* base) const { return channels.count(base) != 0; }
    bool hasRgb() const { return has("R") || has("G") || has("B"); }
    bool hasColour() const { return hasRgb() || has("Y"); }
    bool isLuminanceChroma() const { return has("RY") || has("BY"); }
};

// The top level if it has colour channels, else the first layer (in OpenEXR's sorted channel
// order) that does.
Layer chooseLayer(const Imf::ChannelList& list, const std::string& name) {
    std::map<std::string, Layer> layers;
    std::string found;
    for (auto it = list.begin(); it != list.end(); ++it) {
        const std::string full = it.name();
        const std::size_t dot = full.rfind('.');
        const std::string prefix = dot == std::string::npos ? "" : full.substr(0, dot + 1);
        Layer& layer = layers[prefix];
        layer.prefix = prefix;
        layer.channels[full.substr(prefix.size())] = &it.channel();
        found += (found.empty() ? "" : ", ") + full;
    }
    if (auto top = layers.find(""); top != layers.end() && top->second.hasColour())
        return top->second;
    for (const auto& [prefix, layer] : layers)
        if (layer.hasColour()) return layer;
    throw Error({name}, "no R, G, B or Y channels in any layer; channels found: " +
                            (found.empty() ? std::string("none") : found));
}

std::string channelNames(const Imf::ChannelList& list) {
    std::string names;
    for (auto it = list.begin(); it != list.end(); ++it)
        names += (names.empty() ? "" : ",") + std::string(it.name());
    return names;
}

// "half", "float", "uint", or "mixed" when the layer's channels differ.
std::string layerPixelType(const Layer& layer) {
    std::set<std::string> types;
    for (const auto& [base, channel] : layer.channels) types.insert(pixelTypeName(channel->type));
    return types.size() == 1 ? *types.begin() : "mixed";
}

void checkSampling(const Layer& layer, const std::string& name) {
    for (const auto& [base, channel] : layer.channels)
        if (channel->xSampling != 1 || channel->ySampling != 1)
            throw Error({name}, "channel " + layer.prefix + base + " is subsampled (" +
                                    std::to_string(channel->xSampling) + "x" +
                                    std::to_string(channel->ySampling) +
                                    "), which lumo reads only in luminance/chroma images");
}

// Plain channels: R, G, B (A) or Y (A dropped: lumo has no two-channel images), converted to
// float by OpenEXR. Missing colour channels of an RGB image read as 0.
Image readPlainChannels(std::span<const std::uint8_t> bytes, const std::string& name,
                        const Layer& layer, const Imath::Box2i& dataWindow) {
    checkSampling(layer, name);
    const bool rgb = layer.hasRgb();
    const int channels = rgb ? (layer.has("A") ? 4 : 3) : 1;
    static const char* const kRgbaNames[] = {"R", "G", "B", "A"};
    const int width = dataWindow.max.x - dataWindow.min.x + 1;
    const int height = dataWindow.max.y - dataWindow.min.y + 1;
    Image image = Image::uninitialized(width, height, channels);

    Imf::FrameBuffer frameBuffer;
    const std::size_t xStride = sizeof(float) * std::size_t(channels);
    const std::size_t yStride = xStride * std::size_t(width);
    for (int c = 0; c < channels; ++c) {
        const std::string base = rgb ? kRgbaNames[c] : "Y";
        frameBuffer.insert(layer.prefix + base,
                           Imf::Slice::Make(Imf::FLOAT, image.data() + c, dataWindow, xStride,
                                            yStride, 1, 1, base == "A" ? 1.0 : 0.0));
    }
    MemoryIStream stream(bytes, name);
    Imf::InputFile file(stream, exrThreadCount());
    file.setFrameBuffer(frameBuffer);
    file.readPixels(dataWindow.min.y, dataWindow.max.y);
    return image;
}

// Luminance/chroma images (Y, RY, BY): OpenEXR's RGBA interface converts them to RGB.
Image readLuminanceChroma(std::span<const std::uint8_t> bytes, const std::string& name,
                          const Layer& layer, const Imath::Box2i& dataWindow) {
    const std::string layerName =
        layer.prefix.empty() ? "" : layer.prefix.substr(0, layer.prefix.size() - 1);
    MemoryIStream stream(bytes, name);
    Imf::RgbaInputFile file(stream, layerName, exrThreadCount());
    const int channels = (file.channels() & Imf::WRITE_A) ? 4 : 3;
    const int width = dataWindow.max.x - dataWindow.min.x + 1;
    const int height = dataWindow.max.y - dataWindow.min.y + 1;
    std::vector<Imf::Rgba> pixels(std::size_t(width) * std::size_t(height));
    // OpenEXR addresses the buffer by absolute pixel coordinates: shift the base by the data
    // window's origin (integer arithmetic, so no out-of-range pointer is formed in our code).
    const std::intptr_t origin =
        std::intptr_t(dataWindow.min.x) + std::intptr_t(dataWindow.min.y) * width;
    auto* base = reinterpret_cast<Imf::Rgba*>(reinterpret_cast<std::intptr_t>(pixels.data()) -
                                              origin * std::intptr_t(sizeof(Imf::Rgba)));
    file.setFrameBuffer(base, 1, std::size_t(width));
    file.readPixels(dataWindow.min.y, dataWindow.max.y);

    Image image = Image::uninitialized(width, height, channels);
    float* out = image.data();
    for (const Imf::Rgba& p : pixels) {
        *out++ = float(p.r);
        *out++ = float(p.g);
        *out++ = float(p.b);
        if (channels == 4) *out++ = float(p.a);
    }
    return image;
}

void fillMetadata(ImageMetadata& metadata, const ExrHeaderInfo& info, const Layer& layer) {
    const Imf::Header& header = info.header;
    metadata.sourceFormat = "OpenEXR";
    auto& entries = metadata.header;
    entries.emplace_back("compression", compressionName(header.compression()));
    entries.emplace_back("pixelType", layerPixelType(layer));
    entries.emplace_back("storage", info.tiled ? "tiled" : "scanline");
    entries.emplace_back("dataWindow", boxText(header.dataWindow()));
    if (header.displayWindow() != header.dataWindow())
        entries.emplace_back("displayWindow", boxText(header.displayWindow()));
    entries.emplace_back("channels", channelNames(header.channels()));
    if (!layer.prefix.empty())
        entries.emplace_back("layer", layer.prefix.substr(0, layer.prefix.size() - 1));
    if (Imf::hasEnvmap(header)) {
        const Imf::Envmap envmap = Imf::envmap(header);
        if (envmap == Imf::ENVMAP_LATLONG) metadata.envmap = EnvmapKind::LatLong;
        if (envmap == Imf::ENVMAP_CUBE) metadata.envmap = EnvmapKind::Cube;
        entries.emplace_back("envmap", envmap == Imf::ENVMAP_LATLONG ? "latlong"
                                       : envmap == Imf::ENVMAP_CUBE  ? "cube"
                                                                     : "unknown");
    }
}

Image decodeExrUnchecked(std::span<const std::uint8_t> bytes, const std::string& name,
                         const ReadOptions& options) {
    const ExrHeaderInfo info = checkExrFile(bytes, name, options);
    const Imath::Box2i dataWindow = info.header.dataWindow();
    const Layer layer = chooseLayer(info.header.channels(), name);
    Image image = layer.isLuminanceChroma() ? readLuminanceChroma(bytes, name, layer, dataWindow)
                                            : readPlainChannels(bytes, name, layer, dataWindow);
    fillMetadata(image.metadata(), info, layer);
    return image;
}

Imf::Compression toImf(ExrCompression compression) {
    switch (compression) {
        case ExrCompression::None:
            return Imf::NO_COMPRESSION;
        case ExrCompression::Zip:
            return Imf::ZIP_COMPRESSION;
        case ExrCompression::Piz:
            return Imf::PIZ_COMPRESSION;
    }
    return Imf::ZIP_COMPRESSION;
}

// Half values as WriteOptions documents them: finite values beyond the half range clip to
// +-65504 instead of becoming infinite; the rest round to nearest.
std::vector<half> toHalf(const Image& image) {
    constexpr float kHalfMax = 65504.0f;
    std::vector<half> values(image.valueCount());
    const float* in = image.data();
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float v = in[i];
        values[i] = half(std::isfinite(v) ? std::clamp(v, -kHalfMax, kHalfMax) : v);
    }
    return values;
}

void writeExrUnchecked(const std::filesystem::path& path, const Image& image,
                       const WriteOptions& options) {
    if (image.empty()) throw Error({path.string()}, "cannot write an empty image");
    Imf::Header header(image.width(), image.height());
    header.compression() = toImf(options.exrCompression);
    if (image.metadata().envmap == EnvmapKind::LatLong) Imf::addEnvmap(header, Imf::ENVMAP_LATLONG);
    if (image.metadata().envmap == EnvmapKind::Cube) Imf::addEnvmap(header, Imf::ENVMAP_CUBE);

    // OpenEXR does not convert when writing: the frame buffer has the file's pixel type.
    const bool isHalf = options.exrPixelType == ExrPixelType::Half;
    const Imf::PixelType type = isHalf ? Imf::HALF : Imf::FLOAT;
    const std::vector<half> halfValues = isHalf ? toHalf(image) : std::vector<half>();
    const char* base = isHalf ? reinterpret_cast<const char*>(halfValues.data())
                              : reinterpret_cast<const char*>(image.data());
    const std::size_t valueBytes = isHalf ? sizeof(half) : sizeof(float);
    const int channels = image.channels();
    const std::size_t xStride = valueBytes * std::size_t(channels);
    const std::size_t yStride = xStride * std::size_t(image.width());
    static const char* const kRgbaNames[] = {"R", "G", "B", "A"};
    Imf::FrameBuffer frameBuffer;
    for (int c = 0; c < channels; ++c) {
        const char* channelName = channels == 1 ? "Y" : kRgbaNames[c];
        header.channels().insert(channelName, Imf::Channel(type));
        frameBuffer.insert(channelName, Imf::Slice(type, const_cast<char*>(base + c * valueBytes),
                                                   xStride, yStride));
    }
    Imf::OutputFile file(path.c_str(), header, exrThreadCount());
    file.setFrameBuffer(frameBuffer);
    file.writePixels(image.height());
}

}  // namespace

Image decodeExr(std::span<const std::uint8_t> bytes, const std::string& name,
                const ReadOptions& options) {
    try {
        return decodeExrUnchecked(bytes, name, options);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error({name}, e.what());
    } catch (...) {
        throw Error({name}, "unknown error from OpenEXR");
    }
}

void writeExr(const std::filesystem::path& path, const Image& image, const WriteOptions& options) {
    try {
        writeExrUnchecked(path, image, options);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error({path.string()}, e.what());
    } catch (...) {
        throw Error({path.string()}, "unknown error from OpenEXR");
    }
}

}  // namespace lumo::image
