#include "lumo/image/ExrCodec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfRgbaFile.h>
#include <ImfTiledOutputFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <half.h>
#include <glm/common.hpp>

#include "ImageTestSupport.h"
#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

using test::expectBitExact;
using test::kInf;
using test::kNaN;
using test::kSpecialValues;
using test::makeTestImage;

Image readExr(const std::filesystem::path& path, const ReadOptions& options = {}) {
    const auto bytes = readFile(path);
    return decodeExr(bytes, path.filename().string(), options);
}

std::string decodeError(std::span<const std::uint8_t> bytes, const std::string& name,
                        const ReadOptions& options = {}) {
    return test::decodeErrorOf(decodeExr, bytes, name, options);
}

// ---- round trips ------------------------------------------------------------------------------

struct RoundTripCase {
    int channels;
    ExrCompression compression;
};

std::string roundTripName(const testing::TestParamInfo<RoundTripCase>& info) {
    const char* names[] = {"None", "Zip", "Piz"};
    return std::to_string(info.param.channels) + "Channels" + names[int(info.param.compression)];
}

class ExrRoundTrip : public testing::TestWithParam<RoundTripCase> {};

TEST_P(ExrRoundTrip, RoundTripsFloatBitExact) {
    test::ScratchDir dir;
    const Image image = makeTestImage(37, 29, GetParam().channels);
    WriteOptions options;
    options.exrPixelType = ExrPixelType::Float;
    options.exrCompression = GetParam().compression;
    writeExr(dir / "a.exr", image, options);
    const Image back = readExr(dir / "a.exr");
    expectBitExact(back, image);
    EXPECT_EQ(back.metadata().sourceFormat, "OpenEXR");
    EXPECT_EQ(back.metadata().find("pixelType"), "float");
    EXPECT_EQ(back.metadata().envmap, EnvmapKind::None);
}

INSTANTIATE_TEST_SUITE_P(
    ExrCodec, ExrRoundTrip,
    testing::Values(RoundTripCase{1, ExrCompression::Zip}, RoundTripCase{3, ExrCompression::Zip},
                    RoundTripCase{4, ExrCompression::Zip}, RoundTripCase{1, ExrCompression::Piz},
                    RoundTripCase{3, ExrCompression::Piz}, RoundTripCase{4, ExrCompression::Piz},
                    RoundTripCase{3, ExrCompression::None}),
    roundTripName);

TEST(ExrCodec, RoundTripsEveryHalfValueExactly) {
    // All 65536 half bit patterns, one per value: finite ones (denormals included) come back
    // exactly; NaNs stay NaN.
    test::ScratchDir dir;
    Image image(256, 256, 1);
    for (int i = 0; i < 65536; ++i) {
        half h;
        h.setBits(static_cast<unsigned short>(i));
        image.data()[i] = float(h);
    }
    for (const ExrCompression compression : {ExrCompression::Zip, ExrCompression::Piz}) {
        WriteOptions options;
        options.exrPixelType = ExrPixelType::Half;
        options.exrCompression = compression;
        writeExr(dir / "h.exr", image, options);
        const Image back = readExr(dir / "h.exr");
        EXPECT_EQ(back.metadata().find("pixelType"), "half");
        EXPECT_EQ(back.metadata().find("compression"),
                  compression == ExrCompression::Zip ? "zip" : "piz");
        ASSERT_EQ(back.valueCount(), image.valueCount());
        for (int i = 0; i < 65536; ++i) {
            const float expected = image.data()[i];
            const float actual = back.data()[i];
            if (std::isnan(expected)) {
                EXPECT_TRUE(std::isnan(actual)) << "half bits " << i;
            } else {
                EXPECT_EQ(std::signbit(actual), std::signbit(expected)) << "half bits " << i;
                EXPECT_EQ(actual, expected) << "half bits " << i;
            }
        }
    }
}

TEST(ExrCodec, HalfClipsFiniteValuesBeyondItsRange) {
    test::ScratchDir dir;
    Image image(6, 1, 1);
    const float values[] = {1e5f, -1e9f, kInf, -kInf, 65504.0f, 65519.0f};
    std::copy(std::begin(values), std::end(values), image.data());
    WriteOptions options;
    options.exrPixelType = ExrPixelType::Half;
    writeExr(dir / "c.exr", image, options);
    const Image back = readExr(dir / "c.exr");
    const float expected[] = {65504.0f, -65504.0f, kInf, -kInf, 65504.0f, 65504.0f};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(back.data()[i], expected[i]) << i;
}

TEST(ExrCodec, KeepsEnvmapAttribute) {
    test::ScratchDir dir;
    for (const EnvmapKind kind : {EnvmapKind::LatLong, EnvmapKind::Cube, EnvmapKind::None}) {
        Image image = makeTestImage(8, kind == EnvmapKind::Cube ? 48 : 4, 3);
        image.metadata().envmap = kind;
        writeExr(dir / "e.exr", image, {});
        const Image back = readExr(dir / "e.exr");
        EXPECT_EQ(back.metadata().envmap, kind);
        EXPECT_EQ(back.metadata().find("envmap"), kind == EnvmapKind::LatLong ? "latlong"
                                                  : kind == EnvmapKind::Cube  ? "cube"
                                                                              : "");
    }
}

// ---- files written by OpenEXR itself -----------------------------------------------------------

// Level 0 holds `level0`; every other level holds 1000 + level, so reading a wrong level shows.
void writeTiledExr(const std::filesystem::path& path, const Image& level0, Imf::LevelMode mode) {
    Imf::Header header(level0.width(), level0.height());
    header.setTileDescription(Imf::TileDescription(16, 16, mode));
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* name : {"R", "G", "B"})
        header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::TiledOutputFile file(path.c_str(), header);
    for (int ly = 0; ly < file.numYLevels(); ++ly)
        for (int lx = 0; lx < file.numXLevels(); ++lx) {
            if (!file.isValidLevel(lx, ly)) continue;
            Image data(file.levelWidth(lx), file.levelHeight(ly), 3);
            if (lx == 0 && ly == 0)
                data = level0.clone();
            else
                for (float& v : data.values()) v = 1000.0f + float(lx + 10 * ly);
            Imf::FrameBuffer frameBuffer;
            const char* names[] = {"R", "G", "B"};
            for (int c = 0; c < 3; ++c)
                frameBuffer.insert(
                    names[c],
                    Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(data.data() + c),
                               3 * sizeof(float), 3 * sizeof(float) * std::size_t(data.width())));
            file.setFrameBuffer(frameBuffer);
            file.writeTiles(0, file.numXTiles(lx) - 1, 0, file.numYTiles(ly) - 1, lx, ly);
        }
}

TEST(ExrCodec, ReadsLevelZeroOfTiledFiles) {
    test::ScratchDir dir;
    const Image image = makeTestImage(45, 38, 3);
    for (const Imf::LevelMode mode : {Imf::ONE_LEVEL, Imf::MIPMAP_LEVELS, Imf::RIPMAP_LEVELS}) {
        writeTiledExr(dir / "t.exr", image, mode);
        const Image back = readExr(dir / "t.exr");
        expectBitExact(back, image);
        EXPECT_EQ(back.metadata().find("storage"), "tiled");
    }
}

// An RGB half image whose values are exact in half: x / 4 + y (+ offset).
void fillHalfPattern(std::vector<Imf::Rgba>& pixels, int width, float offset) {
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const float x = float(int(i) % width), y = float(int(i) / width);
        pixels[i] = Imf::Rgba(x / 4 + y + offset, y + offset, x + offset, 1.0f);
    }
}

void writePart(Imf::MultiPartOutputFile& file, int part, const std::vector<Imf::Rgba>& pixels,
               int width, int height) {
    Imf::OutputPart out(file, part);
    Imf::FrameBuffer frameBuffer;
    const char* names[] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c)
        frameBuffer.insert(
            names[c], Imf::Slice(Imf::HALF,
                                 const_cast<char*>(reinterpret_cast<const char*>(&pixels[0].r + c)),
                                 sizeof(Imf::Rgba), sizeof(Imf::Rgba) * width));
    out.setFrameBuffer(frameBuffer);
    out.writePixels(height);
}

TEST(ExrCodec, ReadsPartZeroOfMultipartFiles) {
    test::ScratchDir dir;
    const int width = 20, height = 12;
    std::vector<Imf::Rgba> part0(width * height), part1(width * height);
    fillHalfPattern(part0, width, 0.0f);
    fillHalfPattern(part1, width, 500.0f);
    Imf::Header headers[2] = {Imf::Header(width, height), Imf::Header(width, height)};
    for (int p = 0; p < 2; ++p) {
        headers[p].setName(p == 0 ? "beauty" : "other");
        headers[p].setType(Imf::SCANLINEIMAGE);
        for (const char* name : {"R", "G", "B"})
            headers[p].channels().insert(name, Imf::Channel(Imf::HALF));
    }
    {
        Imf::MultiPartOutputFile file((dir / "m.exr").c_str(), headers, 2);
        writePart(file, 0, part0, width, height);
        writePart(file, 1, part1, width, height);
    }
    const Image back = readExr(dir / "m.exr");
    ASSERT_EQ(back.channels(), 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Imf::Rgba& p = part0[std::size_t(y) * width + x];
            ASSERT_EQ(back.rgb(x, y), glm::vec3(float(p.r), float(p.g), float(p.b)))
                << x << "," << y;
        }
}

TEST(ExrCodec, ConvertsUintChannelsToFloat) {
    test::ScratchDir dir;
    const std::vector<std::uint32_t> values = {0, 1, 12345, 16777216, 4000000000u, 7};
    Imf::Header header(3, 2);
    header.channels().insert("Y", Imf::Channel(Imf::UINT));
    {
        Imf::OutputFile file((dir / "u.exr").c_str(), header);
        Imf::FrameBuffer frameBuffer;
        frameBuffer.insert(
            "Y",
            Imf::Slice(Imf::UINT, const_cast<char*>(reinterpret_cast<const char*>(values.data())),
                       sizeof(std::uint32_t), 3 * sizeof(std::uint32_t)));
        file.setFrameBuffer(frameBuffer);
        file.writePixels(2);
    }
    const Image back = readExr(dir / "u.exr");
    ASSERT_EQ(back.channels(), 1);
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(back.data()[i], float(values[i]));
    EXPECT_EQ(back.metadata().find("pixelType"), "uint");
}

// Writes the given channels (all FLOAT, each filled with its index + 1) with OpenEXR.
void writeChannels(const std::filesystem::path& path, const std::vector<std::string>& names,
                   int width, int height) {
    Imf::Header header(width, height);
    for (const std::string& name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    std::vector<std::vector<float>> planes;
    Imf::FrameBuffer frameBuffer;
    for (std::size_t i = 0; i < names.size(); ++i) {
        planes.emplace_back(std::size_t(width) * height, float(i + 1));
        frameBuffer.insert(names[i],
                           Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes[i].data()),
                                      sizeof(float), sizeof(float) * width));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(height);
}

TEST(ExrCodec, ReadsYAndYWithAlphaAsOneChannel) {
    test::ScratchDir dir;
    writeChannels(dir / "ya.exr", {"A", "Y"}, 4, 3);
    const Image back = readExr(dir / "ya.exr");
    ASSERT_EQ(back.channels(), 1);
    EXPECT_EQ(back.at(3, 2, 0), 2.0f);  // Y is the second channel (sorted order: A, Y)
    EXPECT_EQ(back.metadata().find("channels"), "A,Y");
}

TEST(ExrCodec, FillsMissingColourChannelsWithZero) {
    test::ScratchDir dir;
    writeChannels(dir / "rg.exr", {"G", "R"}, 4, 3);
    const Image back = readExr(dir / "rg.exr");
    ASSERT_EQ(back.channels(), 3);
    EXPECT_EQ(back.rgb(1, 1), glm::vec3(2.0f, 1.0f, 0.0f));
}

TEST(ExrCodec, ReadsFirstLayerWhenTopLevelHasNoColour) {
    test::ScratchDir dir;
    // Sorted: Z, diffuse.B, diffuse.G, diffuse.R, specular.R -> values 1..5.
    writeChannels(dir / "l.exr", {"Z", "diffuse.B", "diffuse.G", "diffuse.R", "specular.R"}, 5, 4);
    const Image back = readExr(dir / "l.exr");
    ASSERT_EQ(back.channels(), 3);
    EXPECT_EQ(back.rgb(2, 3), glm::vec3(4.0f, 3.0f, 2.0f));
    EXPECT_EQ(back.metadata().find("layer"), "diffuse");
}

TEST(ExrCodec, NoColourChannelsIsAnErrorListingTheChannels) {
    test::ScratchDir dir;
    writeChannels(dir / "z.exr", {"Z", "depth.Z"}, 2, 2);
    const auto bytes = readFile(dir / "z.exr");
    EXPECT_EQ(decodeError(bytes, "z.exr"),
              "z.exr: no R, G, B or Y channels in any layer; channels found: Z, depth.Z");
}

// What OpenEXR's own RGBA interface reads from a file on disk.
std::vector<Imf::Rgba> readRgbaFromPath(const std::filesystem::path& path, int width, int height) {
    std::vector<Imf::Rgba> pixels(std::size_t(width) * height);
    Imf::RgbaInputFile file(path.c_str());
    file.setFrameBuffer(pixels.data(), 1, width);
    file.readPixels(0, height - 1);
    return pixels;
}

TEST(ExrCodec, ReadsLuminanceChromaAsRgbWithinTolerance) {
    // Y/RY/BY with 2x2 chroma subsampling in half precision (lossy by design). On this ramp
    // luminance stays within 0.5% (measured 0.31%) and each channel within 4% of the pixel's
    // luminance (measured 2.9%, worst at the borders where OpenEXR's chroma filter runs out of
    // neighbours). The decode must also equal OpenEXR's own RGBA reader exactly.
    test::ScratchDir dir;
    const int width = 64, height = 48;
    for (const Imf::RgbaChannels mode : {Imf::WRITE_YC, Imf::WRITE_YCA}) {
        std::vector<Imf::Rgba> pixels(std::size_t(width) * height);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                pixels[std::size_t(y) * width + x] =
                    Imf::Rgba(0.2f + x / 32.0f, 0.3f + y / 40.0f, 0.5f + (x + y) / 100.0f, 0.5f);
        {
            Imf::RgbaOutputFile file((dir / "yc.exr").c_str(), width, height, mode);
            file.setFrameBuffer(pixels.data(), 1, width);
            file.writePixels(height);
        }
        const Image back = readExr(dir / "yc.exr");
        ASSERT_EQ(back.channels(), mode == Imf::WRITE_YCA ? 4 : 3);
        const std::vector<Imf::Rgba> reference = readRgbaFromPath(dir / "yc.exr", width, height);
        float worstLuminance = 0.0f, worstChannel = 0.0f;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const Imf::Rgba& r = reference[std::size_t(y) * width + x];
                ASSERT_EQ(back.rgb(x, y), glm::vec3(float(r.r), float(r.g), float(r.b)));
                if (mode == Imf::WRITE_YCA) {
                    ASSERT_EQ(back.at(x, y, 3), 0.5f);
                }
                const Imf::Rgba& p = pixels[std::size_t(y) * width + x];
                const glm::vec3 expected(float(p.r), float(p.g), float(p.b));
                const float y0 = luminance(expected);
                const glm::vec3 error = glm::abs(back.rgb(x, y) - expected) / y0;
                worstChannel = std::max({worstChannel, error.r, error.g, error.b});
                worstLuminance =
                    std::max(worstLuminance, std::abs(luminance(back.rgb(x, y)) - y0) / y0);
            }
        EXPECT_LT(worstLuminance, 0.005f);
        EXPECT_LT(worstChannel, 0.04f);
        RecordProperty("worstLuminanceError", std::to_string(worstLuminance));
        RecordProperty("worstChannelError", std::to_string(worstChannel));
    }
}

TEST(ExrCodec, ReadsDataWindowAndFillsMetadata) {
    test::ScratchDir dir;
    Imf::Header header(64, 64);
    header.dataWindow() = Imath::Box2i(Imath::V2i(10, 20), Imath::V2i(41, 35));
    header.compression() = Imf::PIZ_COMPRESSION;
    for (const char* name : {"R", "G", "B"})
        header.channels().insert(name, Imf::Channel(Imf::HALF));
    const int width = 32, height = 16;
    std::vector<Imf::Rgba> pixels(std::size_t(width) * height);
    fillHalfPattern(pixels, width, 0.0f);
    {
        Imf::OutputFile file((dir / "w.exr").c_str(), header);
        Imf::FrameBuffer frameBuffer;
        const char* names[] = {"R", "G", "B"};
        for (int c = 0; c < 3; ++c)
            frameBuffer.insert(names[c],
                               Imf::Slice::Make(Imf::HALF, &pixels[0].r + c, header.dataWindow(),
                                                sizeof(Imf::Rgba), sizeof(Imf::Rgba) * width));
        file.setFrameBuffer(frameBuffer);
        file.writePixels(height);
    }
    const Image back = readExr(dir / "w.exr");
    ASSERT_EQ(back.width(), width);
    ASSERT_EQ(back.height(), height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Imf::Rgba& p = pixels[std::size_t(y) * width + x];
            ASSERT_EQ(back.rgb(x, y), glm::vec3(float(p.r), float(p.g), float(p.b)));
        }
    using Entry = std::pair<std::string, std::string>;
    EXPECT_THAT(back.metadata().header,
                testing::ElementsAre(
                    Entry{"compression", "piz"}, Entry{"pixelType", "half"},
                    Entry{"storage", "scanline"}, Entry{"dataWindow", "(10 20) - (41 35)"},
                    Entry{"displayWindow", "(0 0) - (63 63)"}, Entry{"channels", "B,G,R"}));
}

// ---- bad input -------------------------------------------------------------------------------

TEST(ExrCodec, RejectsHugeDataWindowBeforeAllocating) {
    test::ScratchDir dir;
    {
        // A header for 10^10 pixels and no pixel data.
        Imf::Header header(100000, 100000);
        header.compression() = Imf::NO_COMPRESSION;
        header.channels().insert("Y", Imf::Channel(Imf::HALF));
        Imf::OutputFile file((dir / "huge.exr").c_str(), header);
    }
    const auto bytes = readFile(dir / "huge.exr");
    EXPECT_EQ(decodeError(bytes, "huge.exr"),
              "huge.exr: image is 100000x100000, more than the limit of 268435456 pixels");
    ReadOptions small;
    small.maxPixels = 1000;
    writeExr(dir / "small.exr", Image(40, 30, 3), {});
    EXPECT_EQ(decodeError(readFile(dir / "small.exr"), "small.exr", small),
              "small.exr: image is 40x30, more than the limit of 1000 pixels");
}

TEST(ExrCodec, RejectsFilesThatAreNotExr) {
    const std::string text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n";
    const std::vector<std::uint8_t> bytes(text.begin(), text.end());
    EXPECT_EQ(decodeError(bytes, "x.exr"), "x.exr: not an OpenEXR file (bad magic number)");
    EXPECT_THAT(decodeError({}, "empty.exr"),
                testing::StartsWith("empty.exr: unexpected end of file"));
}

TEST(ExrCodec, RejectsHeaderAttributesLargerThanTheFile) {
    // OpenEXR would allocate the claimed 1 GiB for this unknown attribute before reading it.
    std::vector<std::uint8_t> bytes = {0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0};
    for (const char c : std::string("foo\0bar\0", 8)) bytes.push_back(std::uint8_t(c));
    for (const std::uint8_t b : {0x00, 0x00, 0x00, 0x40}) bytes.push_back(b);
    EXPECT_EQ(decodeError(bytes, "x.exr"),
              "x.exr: header attribute foo claims 1073741824 bytes, 0 remain");
}

TEST(ExrCodec, RejectsHeaderAttributeSizesThatDisagreeWithTheirType) {
    // OpenEXR reads a compression value as one byte whatever the size says, so a wrong size
    // would make it and us walk the header differently.
    test::ScratchDir dir;
    writeExr(dir / "a.exr", Image(4, 4, 3), {});
    auto bytes = readFile(dir / "a.exr");
    const std::string key("compression\0compression\0", 24);
    const auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
    ASSERT_NE(at, bytes.end());
    *(at + std::ptrdiff_t(key.size())) = 0;  // the size field, little-endian 1 -> 0
    EXPECT_EQ(decodeError(bytes, "a.exr"),
              "a.exr: header attribute compression of type compression has size 0, its value "
              "needs 1");
}

TEST(ExrCodec, RejectsTilesFarLargerThanTheImage) {
    // OpenEXR would allocate a 16 x 2^24 pixel tile buffer for a 45 x 38 image.
    test::ScratchDir dir;
    writeTiledExr(dir / "t.exr", makeTestImage(45, 38, 3), Imf::ONE_LEVEL);
    auto bytes = readFile(dir / "t.exr");
    const std::string key("tiles\0tiledesc\0", 15);
    const auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
    ASSERT_NE(at, bytes.end());
    auto ySize = at + std::ptrdiff_t(key.size()) + 4 + 4;  // after the size field and xSize
    const std::uint8_t huge[] = {0, 0, 0, 1};              // 2^24, little-endian
    std::copy(std::begin(huge), std::end(huge), ySize);
    EXPECT_EQ(decodeError(bytes, "t.exr"),
              "t.exr: tiles of 16x16777216 pixels for an image of 1710 pixels");
}

// Files of each kind the decoder reads, written by OpenEXR, for the truncation tests.
std::vector<std::filesystem::path> writeVarietyOfFiles(const test::ScratchDir& dir) {
    std::vector<std::filesystem::path> paths;
    const Image image = makeTestImage(40, 35, 4);
    for (const ExrCompression compression :
         {ExrCompression::Zip, ExrCompression::Piz, ExrCompression::None}) {
        WriteOptions options;
        options.exrCompression = compression;
        options.exrPixelType =
            compression == ExrCompression::Piz ? ExrPixelType::Half : ExrPixelType::Float;
        paths.push_back(dir / ("s" + std::to_string(paths.size()) + ".exr"));
        writeExr(paths.back(), image, options);
    }
    paths.push_back(dir / "tiled.exr");
    writeTiledExr(paths.back(), makeTestImage(40, 35, 3), Imf::MIPMAP_LEVELS);
    paths.push_back(dir / "yc.exr");
    std::vector<Imf::Rgba> pixels(40 * 36);  // YC needs even sizes (2x2 chroma)
    fillHalfPattern(pixels, 40, 0.5f);
    {
        Imf::RgbaOutputFile file(paths.back().c_str(), 40, 36, Imf::WRITE_YCA);
        file.setFrameBuffer(pixels.data(), 1, 40);
        file.writePixels(36);
    }
    return paths;
}

// Every 7th length, and each of the last 8 (the end of the last chunk).
std::vector<std::size_t> truncationSizes(std::size_t fileSize) {
    std::vector<std::size_t> sizes;
    for (std::size_t size = 0; size < fileSize; size += 7) sizes.push_back(size);
    for (std::size_t size = fileSize > 8 ? fileSize - 8 : 0; size < fileSize; ++size)
        sizes.push_back(size);
    return sizes;
}

TEST(ExrCodec, TruncatedFilesAreErrors) {
    test::ScratchDir dir;
    for (const auto& path : writeVarietyOfFiles(dir)) {
        const auto bytes = readFile(path);
        ASSERT_NO_THROW(decodeExr(bytes, "whole", {}));
        for (const std::size_t size : truncationSizes(bytes.size()))
            decodeError(std::span(bytes).first(size),
                        path.filename().string() + "@" + std::to_string(size));
    }
}

TEST(ExrCodec, GarbageAndCorruptedFilesAreErrorsNotCrashes) {
    test::ScratchDir dir;
    std::mt19937 random(7);
    std::uniform_int_distribution<int> byte(0, 255);
    // Random bytes behind a valid magic number and version.
    for (int i = 0; i < 200; ++i) {
        std::vector<std::uint8_t> bytes = {0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0};
        const int size = std::uniform_int_distribution<int>(0, 2000)(random);
        for (int k = 0; k < size; ++k) bytes.push_back(std::uint8_t(byte(random)));
        decodeError(bytes, "garbage" + std::to_string(i));
    }
    // Valid files with a few bytes changed: either decoded or a lumo::Error.
    for (const auto& path : writeVarietyOfFiles(dir)) {
        const auto original = readFile(path);
        std::uniform_int_distribution<std::size_t> offset(0, original.size() - 1);
        for (int i = 0; i < 150; ++i) {
            auto bytes = original;
            for (int k = 0; k < 1 + i % 8; ++k) bytes[offset(random)] = std::uint8_t(byte(random));
            try {
                decodeExr(bytes, "corrupt", {});
            } catch (const Error&) {
            } catch (const std::exception& e) {
                ADD_FAILURE() << path.filename() << " try " << i << ": " << e.what();
            }
        }
    }
}

TEST(ExrCodec, WriteErrorIsLumoErrorNamingThePath) {
    test::ScratchDir dir;
    const auto path = dir / "missing" / "a.exr";
    try {
        writeExr(path, Image(4, 4, 3), {});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.location().file, path.string());
    }
    try {
        writeExr(dir / "empty.exr", Image(), {});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "cannot write an empty image");
    }
}

}  // namespace
}  // namespace lumo::image
