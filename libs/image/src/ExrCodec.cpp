// OpenEXR through the OpenEXR 3 library. Every library exception becomes lumo::Error. Before
// OpenEXR sees a file, our own pass checks what it would trust blindly: header attribute sizes,
// the image and tile size (it allocates by them), and that every chunk of part 0 lies inside
// the file (it reads truncated files without complaint where it can).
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

#include "lumo/core/Error.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

// OpenEXR's worker threads, started once for the whole process on first use.
int exrThreadCount() {
    static const int count = [] {
        Imf::setGlobalThreadCount(
            static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
        return Imf::globalThreadCount();
    }();
    return count;
}

// An Imf::IStream over bytes in memory. Reading past the end throws, which is how OpenEXR learns
// that a file is truncated.
class MemoryIStream : public Imf::IStream {
public:
    MemoryIStream(std::span<const std::uint8_t> bytes, const std::string& name)
        : Imf::IStream(name.c_str()), bytes_(bytes) {}

    bool read(char c[], int n) override {
        if (n < 0 || position_ > bytes_.size() || bytes_.size() - position_ < std::size_t(n))
            throw Iex::InputExc("unexpected end of file (reading " + std::to_string(n) +
                                " bytes at offset " + std::to_string(position_) + " of " +
                                std::to_string(bytes_.size()) + ")");
        std::memcpy(c, bytes_.data() + position_, std::size_t(n));
        position_ += std::size_t(n);
        return position_ < bytes_.size();
    }
    std::uint64_t tellg() override { return position_; }
    void seekg(std::uint64_t position) override { position_ = position; }

private:
    std::span<const std::uint8_t> bytes_;
    std::uint64_t position_ = 0;
};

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

// As exrheader prints a box: "(0 0) - (99 49)".
std::string boxText(const Imath::Box2i& box) {
    return "(" + std::to_string(box.min.x) + " " + std::to_string(box.min.y) + ") - (" +
           std::to_string(box.max.x) + " " + std::to_string(box.max.y) + ")";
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

std::uint64_t readLittleEndian(std::span<const std::uint8_t> bytes, std::uint64_t offset,
                               int size) {
    std::uint64_t value = 0;
    for (int i = size - 1; i >= 0; --i) value = (value << 8) | bytes[offset + std::uint64_t(i)];
    return value;
}

struct ExrHeaderInfo {
    Imf::Header header;  // part 0
    bool tiled = false;
    bool multipart = false;
    bool deep = false;
    std::uint64_t tableOffset = 0;  // where part 0's chunk offset table starts
};

// A multipart file lists every part's header, then an empty one (a single null byte).
void skipOtherHeaders(MemoryIStream& stream, int version) {
    for (;;) {
        char next;
        stream.read(&next, 1);
        if (next == 0) return;
        stream.seekg(stream.tellg() - 1);
        Imf::Header other;
        other.readFrom(stream, version);
    }
}

// OpenEXR reads most attribute types by their own layout and ignores the size field; that size
// is then the only way to walk the header as OpenEXR will. In a well-formed file the two agree,
// so the size of every type OpenEXR 3.1 reads by layout is checked: bytes per fixed-size type.
std::size_t fixedAttributeSize(const std::string& type) {
    static const std::map<std::string, std::size_t> kSizes = {{"box2i", 16},
                                                              {"box2f", 16},
                                                              {"compression", 1},
                                                              {"chromaticities", 32},
                                                              {"deepImageState", 1},
                                                              {"double", 8},
                                                              {"envmap", 1},
                                                              {"float", 4},
                                                              {"int", 4},
                                                              {"keycode", 28},
                                                              {"lineOrder", 1},
                                                              {"m33d", 72},
                                                              {"m33f", 36},
                                                              {"m44d", 128},
                                                              {"m44f", 64},
                                                              {"rational", 8},
                                                              {"tiledesc", 9},
                                                              {"timecode", 8},
                                                              {"v2d", 16},
                                                              {"v2f", 8},
                                                              {"v2i", 8},
                                                              {"v3d", 24},
                                                              {"v3f", 12},
                                                              {"v3i", 12}};
    const auto it = kSizes.find(type);
    return it == kSizes.end() ? 0 : it->second;
}

// The bytes OpenEXR reads for a "chlist" value: (name, 16 bytes) per channel, then a null byte;
// more than `value` holds when the list does not end inside it.
std::size_t channelListLength(std::span<const std::uint8_t> value) {
    std::size_t offset = 0;
    while (offset < value.size() && value[offset] != 0) {
        const auto end = std::find(value.begin() + std::ptrdiff_t(offset), value.end(), 0);
        offset = std::size_t(end - value.begin()) + 1 + 16;
    }
    return offset < value.size() ? offset + 1 : value.size() + 1;
}

// The bytes OpenEXR reads for a value of `type` that claims `value.size()` bytes.
std::uint64_t layoutSize(const std::string& type, std::span<const std::uint8_t> value) {
    if (type == "chlist") return channelListLength(value);
    if (type == "preview") {  // width, height, then RGBA8 pixels
        if (value.size() < 8) return 8;
        return 8 + readLittleEndian(value, 0, 4) * readLittleEndian(value, 4, 4) * 4;
    }
    const std::size_t fixed = fixedAttributeSize(type);
    return fixed ? fixed : value.size();  // the other types read what the size says
}

// One header's attribute list, each (name, type, size, value), ends with an empty name. Returns
// the offset after it. Every attribute must fit in the file and agree with its type's layout:
// otherwise OpenEXR may read a value as a size and allocate it (up to 2 GiB from a tiny file).
std::size_t skipAttributeList(std::span<const std::uint8_t> bytes, const std::string& name,
                              std::size_t offset) {
    auto readString = [&](const char* what) {
        const auto* start = bytes.data() + offset;
        const auto* end = std::find(start, bytes.data() + bytes.size(), std::uint8_t{0});
        if (end == bytes.data() + bytes.size())
            throw Error({name}, std::string("file ends inside a header (") + what + ")");
        offset += std::size_t(end - start) + 1;
        return std::string(start, end);
    };
    for (std::string attribute = readString("attribute name"); !attribute.empty();
         attribute = readString("attribute name")) {
        const std::string type = readString("attribute type");
        if (bytes.size() - offset < 4)
            throw Error({name}, "file ends inside a header (attribute size)");
        const auto size = std::int32_t(readLittleEndian(bytes, offset, 4));
        offset += 4;
        if (size < 0 || std::size_t(size) > bytes.size() - offset)
            throw Error({name}, "header attribute " + attribute + " claims " +
                                    std::to_string(size) + " bytes, " +
                                    std::to_string(bytes.size() - offset) + " remain");
        const std::uint64_t expected = layoutSize(type, bytes.subspan(offset, std::size_t(size)));
        if (expected != std::uint64_t(size))
            throw Error({name}, "header attribute " + attribute + " of type " + type +
                                    " has size " + std::to_string(size) + ", its value needs " +
                                    std::to_string(expected));
        offset += std::size_t(size);
    }
    return offset;
}

// Checks every header before OpenEXR parses one. A multipart file's header list ends with an
// empty header (one more null byte).
void checkAttributeSizes(std::span<const std::uint8_t> bytes, const std::string& name,
                         bool multipart) {
    std::size_t offset = skipAttributeList(bytes, name, 8);  // after magic number and version
    while (multipart) {
        if (offset >= bytes.size()) throw Error({name}, "file ends inside the header list");
        if (bytes[offset] == 0) return;
        offset = skipAttributeList(bytes, name, offset);
    }
}

// Reads the magic number, the version field and the headers, without touching the pixels:
// enough to check the size and the chunk table before OpenEXR allocates anything.
ExrHeaderInfo readHeader(std::span<const std::uint8_t> bytes, const std::string& name) {
    MemoryIStream stream(bytes, name);
    char magic[4];
    stream.read(magic, 4);
    if (!Imf::isImfMagic(magic)) throw Error({name}, "not an OpenEXR file (bad magic number)");
    char versionBytes[4];
    stream.read(versionBytes, 4);
    int version = 0;
    for (int i = 3; i >= 0; --i) version = (version << 8) | std::uint8_t(versionBytes[i]);
    ExrHeaderInfo info;
    info.multipart = Imf::isMultiPart(version);
    checkAttributeSizes(bytes, name, info.multipart);
    info.header.readFrom(stream, version);
    if (info.multipart) skipOtherHeaders(stream, version);
    info.tableOffset = stream.tellg();
    info.tiled = info.header.hasTileDescription();
    info.deep =
        Imf::isNonImage(version) || (info.header.hasType() && Imf::isDeepData(info.header.type()));
    return info;
}

// Scanlines per chunk for each compression (OpenEXR file layout).
std::uint64_t linesPerChunk(Imf::Compression compression) {
    switch (compression) {
        case Imf::ZIP_COMPRESSION:
        case Imf::PXR24_COMPRESSION:
            return 16;
        case Imf::PIZ_COMPRESSION:
        case Imf::B44_COMPRESSION:
        case Imf::B44A_COMPRESSION:
        case Imf::DWAA_COMPRESSION:
            return 32;
        case Imf::DWAB_COMPRESSION:
            return 256;
        default:
            return 1;
    }
}

// Mip/rip level count along one axis: floor or ceil of log2(size), plus one.
int levelCount(std::uint64_t size, Imf::LevelRoundingMode rounding) {
    int log = 0;
    if (rounding == Imf::ROUND_DOWN)
        while ((size >> (log + 1)) > 0) ++log;
    else
        while ((std::uint64_t{1} << log) < size) ++log;
    return log + 1;
}

std::uint64_t tilesAlong(std::uint64_t size, int level, Imf::LevelRoundingMode rounding,
                         std::uint64_t tileSize) {
    const std::uint64_t scale = std::uint64_t{1} << level;
    const std::uint64_t levelSize = std::max<std::uint64_t>(
        1, rounding == Imf::ROUND_UP ? (size + scale - 1) / scale : size / scale);
    return (levelSize + tileSize - 1) / tileSize;
}

std::uint64_t tileChunkCount(const Imf::TileDescription& tiles, std::uint64_t width,
                             std::uint64_t height, const std::string& name) {
    if (tiles.xSize == 0 || tiles.ySize == 0) throw Error({name}, "tile size is zero");
    const Imf::LevelRoundingMode rounding = tiles.roundingMode;
    if (tiles.mode == Imf::ONE_LEVEL)
        return tilesAlong(width, 0, rounding, tiles.xSize) *
               tilesAlong(height, 0, rounding, tiles.ySize);
    std::uint64_t count = 0;
    if (tiles.mode == Imf::MIPMAP_LEVELS) {
        for (int l = 0; l < levelCount(std::max(width, height), rounding); ++l)
            count += tilesAlong(width, l, rounding, tiles.xSize) *
                     tilesAlong(height, l, rounding, tiles.ySize);
        return count;
    }
    for (int ly = 0; ly < levelCount(height, rounding); ++ly)
        for (int lx = 0; lx < levelCount(width, rounding); ++lx)
            count += tilesAlong(width, lx, rounding, tiles.xSize) *
                     tilesAlong(height, ly, rounding, tiles.ySize);
    return count;
}

std::uint64_t chunkCount(const ExrHeaderInfo& info, const std::string& name) {
    const Imf::Header& header = info.header;
    if (info.multipart && header.hasChunkCount()) {
        if (header.chunkCount() < 0) throw Error({name}, "negative chunkCount");
        return std::uint64_t(header.chunkCount());
    }
    const Imath::Box2i& window = header.dataWindow();
    const auto width = std::uint64_t(std::int64_t(window.max.x) - window.min.x + 1);
    const auto height = std::uint64_t(std::int64_t(window.max.y) - window.min.y + 1);
    if (info.tiled) return tileChunkCount(header.tileDescription(), width, height, name);
    const std::uint64_t lines = linesPerChunk(header.compression());
    return (height + lines - 1) / lines;
}

// OpenEXR rebuilds a damaged offset table and reads what it needs, so a file that ends early
// can still decode (a mip-mapped file cut after level 0, for one). A truncated file is an error
// here: every chunk of part 0 must lie inside the file.
void checkChunksInFile(std::span<const std::uint8_t> bytes, const std::string& name,
                       const ExrHeaderInfo& info) {
    if (info.deep) return;  // OpenEXR's InputFile rejects deep data itself
    const std::uint64_t size = bytes.size();
    const std::uint64_t chunks = chunkCount(info, name);
    if (info.tableOffset > size || chunks > (size - info.tableOffset) / 8)
        throw Error({name}, "file is truncated: " + std::to_string(chunks) +
                                " chunk offsets expected at byte " +
                                std::to_string(info.tableOffset) + ", file has " +
                                std::to_string(size) + " bytes");
    // Chunk header: [part number], then y (scanline) or 4 tile coordinates, then the data size.
    const std::uint64_t sizeField = (info.multipart ? 4 : 0) + (info.tiled ? 16 : 4);
    for (std::uint64_t i = 0; i < chunks; ++i) {
        const std::uint64_t offset = readLittleEndian(bytes, info.tableOffset + 8 * i, 8);
        const bool headerInside = offset <= size && size - offset >= sizeField + 4;
        const std::uint64_t dataSize =
            headerInside ? readLittleEndian(bytes, offset + sizeField, 4) : 0;
        if (!headerInside || dataSize > size - offset - sizeField - 4)
            throw Error({name}, "file is truncated or damaged: chunk " + std::to_string(i) +
                                    " of " + std::to_string(chunks) + " (at byte " +
                                    std::to_string(offset) + ") ends past the end of the file (" +
                                    std::to_string(size) + " bytes)");
    }
}

void checkSize(const Imath::Box2i& dataWindow, const std::string& name,
               const ReadOptions& options) {
    const std::int64_t width = std::int64_t(dataWindow.max.x) - dataWindow.min.x + 1;
    const std::int64_t height = std::int64_t(dataWindow.max.y) - dataWindow.min.y + 1;
    if (width <= 0 || height <= 0)
        throw Error({name}, "data window " + boxText(dataWindow) + " is empty");
    checkImageSize(name, width, height, options);
}

// OpenEXR allocates a whole tile per decoding thread: tiles far larger than the image they tile
// (up to 2^31 x 2^31 in the header) are not a real file.
void checkTileSize(const ExrHeaderInfo& info, const std::string& name) {
    if (!info.tiled) return;
    const Imath::Box2i& window = info.header.dataWindow();
    const std::int64_t imagePixels = (std::int64_t(window.max.x) - window.min.x + 1) *
                                     (std::int64_t(window.max.y) - window.min.y + 1);
    const Imf::TileDescription& tiles = info.header.tileDescription();
    constexpr std::int64_t kAlwaysAllowed = std::int64_t{1} << 20;  // 1024 x 1024
    if (std::int64_t(tiles.xSize) * tiles.ySize > std::max(imagePixels, kAlwaysAllowed))
        throw Error({name}, "tiles of " + std::to_string(tiles.xSize) + "x" +
                                std::to_string(tiles.ySize) + " pixels for an image of " +
                                std::to_string(imagePixels) + " pixels");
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
    const ExrHeaderInfo info = readHeader(bytes, name);
    const Imath::Box2i dataWindow = info.header.dataWindow();
    checkSize(dataWindow, name, options);
    checkTileSize(info, name);
    checkChunksInFile(bytes, name, info);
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
