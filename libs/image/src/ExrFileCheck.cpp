#include "ExrFileCheck.h"

#include <algorithm>
#include <map>
#include <vector>

#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfPartType.h>
#include <ImfTileDescription.h>
#include <ImfVersion.h>

#include "ExrMemoryStream.h"
#include "lumo/core/Error.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image::detail {

std::string boxText(const Imath::Box2i& box) {
    return "(" + std::to_string(box.min.x) + " " + std::to_string(box.min.y) + ") - (" +
           std::to_string(box.max.x) + " " + std::to_string(box.max.y) + ")";
}

namespace {

std::uint64_t readLittleEndian(std::span<const std::uint8_t> bytes, std::uint64_t offset,
                               int size) {
    std::uint64_t value = 0;
    for (int i = size - 1; i >= 0; --i) value = (value << 8) | bytes[offset + std::uint64_t(i)];
    return value;
}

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

}  // namespace

ExrHeaderInfo checkExrFile(std::span<const std::uint8_t> bytes, const std::string& name,
                           const ReadOptions& options) {
    ExrHeaderInfo info = readHeader(bytes, name);
    checkSize(info.header.dataWindow(), name, options);
    checkTileSize(info, name);
    checkChunksInFile(bytes, name, info);
    return info;
}

}  // namespace lumo::image::detail
