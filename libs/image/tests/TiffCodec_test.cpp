#include "lumo/image/TiffCodec.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tiffio.h>
#include <glm/common.hpp>
#include <glm/vec2.hpp>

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

Image readTiff(const std::filesystem::path& path, const ReadOptions& options = {}) {
    const auto bytes = readFile(path);
    return decodeTiff(bytes, path.filename().string(), options);
}

std::string decodeError(std::span<const std::uint8_t> bytes, const std::string& name,
                        const ReadOptions& options = {}) {
    return test::decodeErrorOf(decodeTiff, bytes, name, options);
}

// ---- writing test files with libtiff ------------------------------------------------------------

// libtiff's messages would clutter the test log; the tests check our error texts instead.
int quietHandler(TIFF*, void*, const char*, const char*, va_list) {
    return 1;
}

struct TiffFile {
    explicit TiffFile(const std::filesystem::path& path) {
        TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
        TIFFOpenOptionsSetErrorHandlerExtR(options, quietHandler, nullptr);
        TIFFOpenOptionsSetWarningHandlerExtR(options, quietHandler, nullptr);
        tif = TIFFOpenExt(path.c_str(), "w", options);
        TIFFOpenOptionsFree(options);
        EXPECT_NE(tif, nullptr);
    }
    ~TiffFile() { TIFFClose(tif); }
    TiffFile(const TiffFile&) = delete;
    TiffFile& operator=(const TiffFile&) = delete;
    TIFF* tif = nullptr;
};

struct Layout {
    std::uint32_t width = 0, height = 0;
    std::uint16_t samples = 1, bits = 8, format = SAMPLEFORMAT_UINT;
    std::uint16_t photometric = PHOTOMETRIC_MINISBLACK;
    std::uint16_t planar = PLANARCONFIG_CONTIG;
    std::uint16_t compression = COMPRESSION_NONE;
    std::uint16_t orientation = ORIENTATION_TOPLEFT;
    std::uint32_t tile = 0;  // tile width and height; 0: strips
    std::uint32_t rowsPerStrip = 5;
    // The directory first, pixel data after it (libtiff normally writes it last), so that
    // truncation cuts into pixel data.
    bool directoryFirst = false;
};

void setTags(TIFF* tif, const Layout& l) {
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, l.width);
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, l.height);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, l.samples);
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, l.bits);
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, l.format);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, l.photometric);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, l.planar);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, l.compression);
    TIFFSetField(tif, TIFFTAG_ORIENTATION, l.orientation);
    if (l.tile) {
        TIFFSetField(tif, TIFFTAG_TILEWIDTH, l.tile);
        TIFFSetField(tif, TIFFTAG_TILELENGTH, l.tile);
    } else {
        TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, l.rowsPerStrip);
    }
    const int colour = l.photometric == PHOTOMETRIC_RGB ? 3 : 1;
    if (l.samples > colour) {
        std::vector<std::uint16_t> extra(l.samples - colour, EXTRASAMPLE_UNSPECIFIED);
        extra[0] = EXTRASAMPLE_UNASSALPHA;
        TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, std::uint16_t(extra.size()), extra.data());
    }
}

// `sample(x, y, s)` gives the value of sample s of pixel (x, y) as raw bytes of `l.bits`.
using SampleFunction = std::function<void(std::uint32_t x, std::uint32_t y, int s, void* out)>;

// Packs one strip or tile of one plane (or all samples, contiguous).
std::vector<std::uint8_t> packBlock(const Layout& l, std::uint32_t x0, std::uint32_t y0,
                                    std::uint32_t w, std::uint32_t h, int plane,
                                    const SampleFunction& sample) {
    const int bytes = l.bits / 8;
    const int perPixel = l.planar == PLANARCONFIG_SEPARATE ? 1 : l.samples;
    std::vector<std::uint8_t> block(std::size_t(w) * h * perPixel * bytes);
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x)
            for (int s = 0; s < perPixel; ++s) {
                std::uint8_t* out =
                    block.data() + ((std::size_t(y) * w + x) * perPixel + s) * bytes;
                // Pixels past the image edge (in edge tiles) are written as zeros.
                if (x0 + x < l.width && y0 + y < l.height)
                    sample(x0 + x, y0 + y, perPixel == 1 ? plane : s, out);
            }
    return block;
}

void writeBlocks(TIFF* tif, const Layout& l, const SampleFunction& sample) {
    const int planes = l.planar == PLANARCONFIG_SEPARATE ? l.samples : 1;
    for (int p = 0; p < planes; ++p) {
        if (l.tile) {
            for (std::uint32_t y = 0; y < l.height; y += l.tile)
                for (std::uint32_t x = 0; x < l.width; x += l.tile) {
                    auto block = packBlock(l, x, y, l.tile, l.tile, p, sample);
                    ASSERT_GE(TIFFWriteTile(tif, block.data(), x, y, 0, std::uint16_t(p)), 0);
                }
        } else {
            for (std::uint32_t y = 0; y < l.height; y += l.rowsPerStrip) {
                const std::uint32_t rows = std::min(l.rowsPerStrip, l.height - y);
                auto block = packBlock(l, 0, y, l.width, rows, p, sample);
                ASSERT_GE(TIFFWriteEncodedStrip(tif, TIFFComputeStrip(tif, y, std::uint16_t(p)),
                                                block.data(), tmsize_t(block.size())),
                          0);
            }
        }
    }
}

void writeTiffFile(const std::filesystem::path& path, const Layout& l, const SampleFunction& sample,
                   const std::function<void(TIFF*)>& moreTags = {}) {
    TiffFile file(path);
    ASSERT_NE(file.tif, nullptr);
    setTags(file.tif, l);
    if (moreTags) moreTags(file.tif);
    if (l.directoryFirst) {
        // libtiff's cloud-optimised path: write the directory now, the strip arrays later.
        ASSERT_TRUE(TIFFDeferStrileArrayWriting(file.tif));
        ASSERT_TRUE(TIFFWriteCheck(file.tif, l.tile != 0, "test"));
        ASSERT_TRUE(TIFFWriteDirectory(file.tif));
        ASSERT_TRUE(TIFFSetDirectory(file.tif, 0));
        writeBlocks(file.tif, l, sample);
        ASSERT_TRUE(TIFFForceStrileArrayWriting(file.tif));
    } else {
        writeBlocks(file.tif, l, sample);
    }
}

// A float image's samples as a SampleFunction.
SampleFunction floatSamples(const Image& image) {
    return [&image](std::uint32_t x, std::uint32_t y, int s, void* out) {
        const float v = s < image.channels() ? image.at(int(x), int(y), s) : 99.0f;
        std::memcpy(out, &v, 4);
    };
}

// ---- float ------------------------------------------------------------------------------------

class TiffFloatRoundTrip : public testing::TestWithParam<int> {};

TEST_P(TiffFloatRoundTrip, RoundTripsFloatBitExact) {
    test::ScratchDir dir;
    // Tall enough for several 256 KiB strips.
    const Image image = makeTestImage(300, 500, GetParam());
    writeTiff(dir / "a.tif", image, {});
    const Image back = readTiff(dir / "a.tif");
    expectBitExact(back, image);
    EXPECT_EQ(back.metadata().sourceFormat, "TIFF");
    using Entry = std::pair<std::string, std::string>;
    EXPECT_THAT(back.metadata().header,
                testing::ElementsAre(Entry{"Compression", "AdobeDeflate"},
                                     Entry{"BitsPerSample", "32"}, Entry{"SampleFormat", "float"},
                                     Entry{"Photometric", GetParam() == 1 ? "MinIsBlack" : "RGB"},
                                     Entry{"PlanarConfig", "contig"}));
}

INSTANTIATE_TEST_SUITE_P(TiffCodec, TiffFloatRoundTrip, testing::Values(1, 3, 4),
                         [](const testing::TestParamInfo<int>& p) {
                             return std::to_string(p.param) + "Channels";
                         });

TEST(TiffCodec, WritesPredictorAndAlphaTags) {
    test::ScratchDir dir;
    writeTiff(dir / "a.tif", makeTestImage(10, 10, 4), {});
    TIFF* tif = TIFFOpen((dir / "a.tif").c_str(), "r");
    ASSERT_NE(tif, nullptr);
    std::uint16_t predictor = 0, count = 0;
    std::uint16_t* extra = nullptr;
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_PREDICTOR, &predictor));
    EXPECT_EQ(predictor, PREDICTOR_FLOATINGPOINT);
    EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &count, &extra));
    ASSERT_EQ(count, 1);
    EXPECT_EQ(extra[0], EXTRASAMPLE_ASSOCALPHA);
    TIFFClose(tif);
}

struct BlockCase {
    std::uint16_t planar;
    std::uint32_t tile;
    std::uint16_t compression;
};

class TiffFloatLayouts : public testing::TestWithParam<BlockCase> {};

TEST_P(TiffFloatLayouts, ReadsTiledAndPlanarSeparateFiles) {
    test::ScratchDir dir;
    const Image image = makeTestImage(45, 37, 4);  // not a multiple of the 16x16 tiles
    Layout l;
    l.width = 45, l.height = 37, l.samples = 4, l.bits = 32, l.format = SAMPLEFORMAT_IEEEFP;
    l.photometric = PHOTOMETRIC_RGB;
    l.planar = GetParam().planar;
    l.tile = GetParam().tile;
    l.compression = GetParam().compression;
    writeTiffFile(dir / "t.tif", l, floatSamples(image));
    expectBitExact(readTiff(dir / "t.tif"), image);
}

INSTANTIATE_TEST_SUITE_P(
    TiffCodec, TiffFloatLayouts,
    testing::Values(BlockCase{PLANARCONFIG_CONTIG, 16, COMPRESSION_NONE},
                    BlockCase{PLANARCONFIG_CONTIG, 16, COMPRESSION_ADOBE_DEFLATE},
                    BlockCase{PLANARCONFIG_SEPARATE, 0, COMPRESSION_NONE},
                    BlockCase{PLANARCONFIG_SEPARATE, 0, COMPRESSION_LZW},
                    BlockCase{PLANARCONFIG_SEPARATE, 16, COMPRESSION_ADOBE_DEFLATE}),
    [](const testing::TestParamInfo<BlockCase>& p) {
        const BlockCase& c = p.param;
        return std::string(c.planar == PLANARCONFIG_SEPARATE ? "Separate" : "Contig") +
               (c.tile ? "Tiles" : "Strips") + TIFFFindCODEC(c.compression)->name;
    });

TEST(TiffCodec, IgnoresExtraSamplesBeyondFour) {
    test::ScratchDir dir;
    const Image image = makeTestImage(9, 7, 4);
    Layout l;
    l.width = 9, l.height = 7, l.samples = 6, l.bits = 32, l.format = SAMPLEFORMAT_IEEEFP;
    l.photometric = PHOTOMETRIC_RGB;
    writeTiffFile(dir / "x.tif", l, floatSamples(image));  // samples 4 and 5 are 99
    expectBitExact(readTiff(dir / "x.tif"), image);
}

// ---- integer ----------------------------------------------------------------------------------

TEST(TiffCodec, Decodes16BitAsLinear) {
    test::ScratchDir dir;
    Layout l;
    l.width = 256, l.height = 4, l.samples = 3, l.bits = 16, l.photometric = PHOTOMETRIC_RGB;
    l.compression = COMPRESSION_ADOBE_DEFLATE;
    // Sample s of pixel (x, y): spread over the whole 16-bit range, 0 and 65535 included.
    auto value = [](std::uint32_t x, std::uint32_t y, int s) {
        return std::uint16_t(std::min<std::uint32_t>(65535, (x * 257 + y * 97 + s * 1111) % 65536));
    };
    writeTiffFile(dir / "16.tif", l, [&](std::uint32_t x, std::uint32_t y, int s, void* out) {
        const std::uint16_t v = value(x, y, s);
        std::memcpy(out, &v, 2);
    });
    const Image back = readTiff(dir / "16.tif");
    ASSERT_EQ(back.channels(), 3);
    for (std::uint32_t y = 0; y < l.height; ++y)
        for (std::uint32_t x = 0; x < l.width; ++x)
            for (int s = 0; s < 3; ++s)
                ASSERT_EQ(back.at(int(x), int(y), s), float(value(x, y, s)) / 65535.0f);
    EXPECT_EQ(back.metadata().find("BitsPerSample"), "16");
    EXPECT_EQ(back.metadata().find("SampleFormat"), "uint");
}

// IEC 61966-2-1 in double precision: an answer independent of the library's srgbDecode.
double srgbToLinear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

TEST(TiffCodec, Decodes8BitWithTheSrgbCurve) {
    test::ScratchDir dir;
    Layout l;
    l.width = 256, l.height = 2, l.samples = 2, l.bits = 8, l.compression = COMPRESSION_LZW;
    // Grey with alpha: read as one channel.
    writeTiffFile(dir / "8.tif", l, [](std::uint32_t x, std::uint32_t, int s, void* out) {
        *static_cast<std::uint8_t*>(out) = std::uint8_t(s == 0 ? x : 255 - x);
    });
    const Image back = readTiff(dir / "8.tif");
    ASSERT_EQ(back.channels(), 1);
    for (int x = 0; x < 256; ++x) {
        const double expected = srgbToLinear(x / 255.0);
        EXPECT_NEAR(back.at(x, 1, 0), expected, 1e-6 + 1e-5 * expected) << x;
    }
}

// ---- LogLuv -----------------------------------------------------------------------------------

// Linear Rec.709 -> CIE XYZ (D65): the inverse of the matrix the decoder uses.
glm::vec3 rec709ToXyz(glm::vec3 c) {
    return {0.4124564f * c.r + 0.3575761f * c.g + 0.1804375f * c.b,
            0.2126729f * c.r + 0.7151522f * c.g + 0.0721750f * c.b,
            0.0193339f * c.r + 0.1191920f * c.g + 0.9503041f * c.b};
}

// Colours from 2^minStop to 2^maxStop times a base colour (inside the Rec.709 gamut), from
// orange-ish to blue-ish down the rows.
Image makeHdrColours(int width, int height, float minStop = -8.0f, float maxStop = 8.0f) {
    Image image(width, height, 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float stop = minStop + (maxStop - minStop) * float(x) / float(width - 1);
            const float t = float(y) / float(height - 1);
            image.setRgb(x, y,
                         std::exp2(stop) * glm::vec3(0.05f + 0.95f * t, 0.5f, 1.0f - 0.9f * t));
        }
    return image;
}

// CIE 1976 u'v' chromaticity, the coordinates LogLuv quantises.
glm::vec2 chromaticity(glm::vec3 xyz) {
    const float d = xyz.x + 15.0f * xyz.y + 3.0f * xyz.z;
    return {4.0f * xyz.x / d, 9.0f * xyz.y / d};
}

struct LogLuvError {
    float luminance = 0.0f;     // max |Y' - Y| / Y
    float chromaticity = 0.0f;  // max distance in u'v'
};

LogLuvError measureLogLuv(const std::filesystem::path& path, std::uint16_t compression,
                          bool luminanceOnly) {
    // LogLuv24 covers luminance 2^-12 to 2^4 (16 stops); LogLuv32 covers 2^-64 to 2^64.
    const bool is24 = compression == COMPRESSION_SGILOG24;
    const Image image = makeHdrColours(64, 16, is24 ? -10.0f : -20.0f, is24 ? 3.0f : 20.0f);
    Layout l;
    l.width = 64, l.height = 16, l.bits = 32, l.format = SAMPLEFORMAT_IEEEFP;
    l.samples = luminanceOnly ? 1 : 3;
    l.photometric = luminanceOnly ? PHOTOMETRIC_LOGL : PHOTOMETRIC_LOGLUV;
    l.compression = compression;
    writeTiffFile(
        path, l,
        [&](std::uint32_t x, std::uint32_t y, int s, void* out) {
            const glm::vec3 xyz = rec709ToXyz(image.rgb(int(x), int(y)));
            std::memcpy(out, &xyz[luminanceOnly ? 1 : s], 4);
        },
        [](TIFF* tif) {
            TIFFSetField(tif, TIFFTAG_SGILOGDATAFMT, SGILOGDATAFMT_FLOAT);
            TIFFSetField(tif, TIFFTAG_SGILOGENCODE, SGILOGENCODE_NODITHER);
        });
    const Image back = readTiff(path);
    EXPECT_EQ(back.channels(), luminanceOnly ? 1 : 3);
    LogLuvError error;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const float expectedY = rec709ToXyz(image.rgb(x, y)).y;
            const glm::vec3 actual = back.rgb(x, y);
            const float actualY = luminanceOnly ? actual.r : rec709ToXyz(actual).y;
            error.luminance = std::max(error.luminance, std::abs(actualY - expectedY) / expectedY);
            if (luminanceOnly) continue;
            const glm::vec2 d =
                chromaticity(rec709ToXyz(actual)) - chromaticity(rec709ToXyz(image.rgb(x, y)));
            error.chromaticity = std::max(error.chromaticity, std::hypot(d.x, d.y));
        }
    return error;
}

TEST(TiffCodec, DecodesSgiLogLuv32WithinTolerance) {
    // LogLuv32 (Larson 1998): log2 Y in 1/256-stop steps (0.27%), u' and v' in 1/410 steps;
    // rounding to nearest allows half a step: 0.136% and 0.0017 in u'v'. Measured over 40 stops:
    // luminance 0.135%, chromaticity 0.0016.
    test::ScratchDir dir;
    const LogLuvError error = measureLogLuv(dir / "l32.tif", COMPRESSION_SGILOG, false);
    EXPECT_LT(error.luminance, 0.0015f);
    EXPECT_LT(error.chromaticity, 0.0018f);
    RecordProperty("luminanceError", std::to_string(error.luminance));
    RecordProperty("chromaticityError", std::to_string(error.chromaticity));
    EXPECT_EQ(readTiff(dir / "l32.tif").metadata().find("Photometric"), "LogLuv");
}

TEST(TiffCodec, DecodesSgiLogLuv24WithinTolerance) {
    // LogLuv24: log2 Y in 1/64-stop steps (1.1%), u'v' as a 14-bit index into cells 0.0035
    // wide; half a step: 0.54% and 0.0025 in u'v'. Measured over 13 stops (the format covers
    // 2^-12..2^4): luminance 0.542%, chromaticity 0.0021.
    test::ScratchDir dir;
    const LogLuvError error = measureLogLuv(dir / "l24.tif", COMPRESSION_SGILOG24, false);
    EXPECT_LT(error.luminance, 0.006f);
    EXPECT_LT(error.chromaticity, 0.0025f);
    RecordProperty("luminanceError", std::to_string(error.luminance));
    RecordProperty("chromaticityError", std::to_string(error.chromaticity));
    EXPECT_EQ(readTiff(dir / "l24.tif").metadata().find("Compression"), "SGILog24");
}

TEST(TiffCodec, DecodesSgiLogLAsOneChannel) {
    // LogL16: the luminance half of LogLuv32, same precision (measured 0.135%).
    test::ScratchDir dir;
    const LogLuvError error = measureLogLuv(dir / "l16.tif", COMPRESSION_SGILOG, true);
    EXPECT_LT(error.luminance, 0.0015f);
    RecordProperty("luminanceError", std::to_string(error.luminance));
}

// ---- orientation ------------------------------------------------------------------------------

class TiffOrientation : public testing::TestWithParam<std::uint16_t> {};

TEST_P(TiffOrientation, ShowsTheImageAsTheOrientationTagSays) {
    // A 3x2 stored image with distinct pixels; where stored (c, r) appears on screen.
    test::ScratchDir dir;
    const std::uint16_t orientation = GetParam();
    Image stored(3, 2, 1);
    for (int i = 0; i < 6; ++i) stored.data()[i] = float(i + 1);
    Layout l;
    l.width = 3, l.height = 2, l.bits = 32, l.format = SAMPLEFORMAT_IEEEFP;
    l.orientation = orientation;
    writeTiffFile(dir / "o.tif", l, floatSamples(stored));
    const Image back = readTiff(dir / "o.tif");
    const bool transposed = orientation >= ORIENTATION_LEFTTOP;
    ASSERT_EQ(back.width(), transposed ? 2 : 3);
    ASSERT_EQ(back.height(), transposed ? 3 : 2);
    // The screen corner where stored pixel (0, 0) lands (TIFF 6.0, Orientation): 1 top-left,
    // 2 top-right, 3 bottom-right, 4 bottom-left, 5 top-left, 6 top-right, 7 bottom-right,
    // 8 bottom-left. Stored (1, 0) is next to it, along the row for 1-4, down a column for 5-8.
    const int right = back.width() - 1, bottom = back.height() - 1;
    const int corners[9][2] = {{0, 0}, {0, 0},     {right, 0},      {right, bottom}, {0, bottom},
                               {0, 0}, {right, 0}, {right, bottom}, {0, bottom}};
    const int cx = corners[orientation][0], cy = corners[orientation][1];
    EXPECT_EQ(back.at(cx, cy, 0), 1.0f);
    const int dx = transposed ? 0 : (cx == 0 ? 1 : -1);
    const int dy = transposed ? (cy == 0 ? 1 : -1) : 0;
    EXPECT_EQ(back.at(cx + dx, cy + dy, 0), 2.0f);
    EXPECT_EQ(back.metadata().find("Orientation"),
              orientation == ORIENTATION_TOPLEFT ? "" : std::to_string(orientation));
}

INSTANTIATE_TEST_SUITE_P(TiffCodec, TiffOrientation, testing::Range<std::uint16_t>(1, 9));

// ---- bad input --------------------------------------------------------------------------------

TEST(TiffCodec, RejectsImagesAboveMaxPixels) {
    test::ScratchDir dir;
    writeTiff(dir / "big.tif", Image(64, 64, 3), {});
    ReadOptions options;
    options.maxPixels = 1000;
    EXPECT_EQ(decodeError(readFile(dir / "big.tif"), "big.tif", options),
              "big.tif: image is 64x64, more than the limit of 1000 pixels");
}

TEST(TiffCodec, RejectsUnsupportedSamples) {
    test::ScratchDir dir;
    Layout l;
    l.width = 4, l.height = 4, l.bits = 32, l.format = SAMPLEFORMAT_INT;
    writeTiffFile(dir / "i.tif", l,
                  [](std::uint32_t, std::uint32_t, int, void* out) { std::memset(out, 0, 4); });
    EXPECT_EQ(decodeError(readFile(dir / "i.tif"), "i.tif"),
              "i.tif: unsupported samples: 32-bit int (lumo reads 8- and 16-bit uint, 32-bit "
              "float and LogLuv)");
    l.bits = 8, l.format = SAMPLEFORMAT_UINT, l.photometric = PHOTOMETRIC_SEPARATED, l.samples = 4;
    writeTiffFile(dir / "c.tif", l,
                  [](std::uint32_t, std::uint32_t, int, void* out) { std::memset(out, 0, 1); });
    EXPECT_EQ(decodeError(readFile(dir / "c.tif"), "c.tif"),
              "c.tif: unsupported photometric interpretation Separated (lumo reads MinIsBlack, "
              "RGB, LogL and LogLuv)");
}

TEST(TiffCodec, RejectsFilesThatAreNotTiff) {
    const std::string text = "PF\n3 2\n-1.0\n";
    EXPECT_THAT(decodeError(std::vector<std::uint8_t>(text.begin(), text.end()), "x.tif"),
                testing::StartsWith("x.tif: not a readable TIFF file"));
}

// Files of each kind the decoder reads, with the directory before the pixel data.
std::vector<std::filesystem::path> writeVarietyOfFiles(const test::ScratchDir& dir) {
    std::vector<std::filesystem::path> paths;
    const Image image = makeTestImage(40, 30, 4);
    const Image hdr = makeHdrColours(40, 30);
    const auto add = [&](Layout l, const SampleFunction& sample,
                         const std::function<void(TIFF*)>& moreTags = {}) {
        l.width = 40, l.height = 30, l.directoryFirst = true;
        paths.push_back(dir / ("v" + std::to_string(paths.size()) + ".tif"));
        writeTiffFile(paths.back(), l, sample, moreTags);
    };
    Layout floats;
    floats.samples = 4, floats.bits = 32, floats.format = SAMPLEFORMAT_IEEEFP;
    floats.photometric = PHOTOMETRIC_RGB;
    for (const std::uint16_t compression : {COMPRESSION_NONE, COMPRESSION_ADOBE_DEFLATE}) {
        floats.compression = compression;
        add(floats, floatSamples(image));
    }
    floats.tile = 16, floats.planar = PLANARCONFIG_SEPARATE;
    add(floats, floatSamples(image));
    Layout logLuv = floats;
    logLuv.tile = 0, logLuv.planar = PLANARCONFIG_CONTIG, logLuv.samples = 3;
    logLuv.photometric = PHOTOMETRIC_LOGLUV;
    const auto xyzSamples = [&](std::uint32_t x, std::uint32_t y, int s, void* out) {
        const glm::vec3 xyz = rec709ToXyz(hdr.rgb(int(x), int(y)));
        std::memcpy(out, &xyz[s], 4);
    };
    const auto floatInput = [](TIFF* tif) {
        TIFFSetField(tif, TIFFTAG_SGILOGDATAFMT, SGILOGDATAFMT_FLOAT);
    };
    for (const std::uint16_t compression : {COMPRESSION_SGILOG, COMPRESSION_SGILOG24}) {
        logLuv.compression = compression;
        add(logLuv, xyzSamples, floatInput);
    }
    // The writer's own output (directory last).
    paths.push_back(dir / "writer.tif");
    writeTiff(paths.back(), image, {});
    return paths;
}

std::vector<std::size_t> truncationSizes(std::size_t fileSize) {
    std::vector<std::size_t> sizes;
    for (std::size_t size = 0; size < fileSize; size += 7) sizes.push_back(size);
    for (std::size_t size = fileSize > 8 ? fileSize - 8 : 0; size < fileSize; ++size)
        sizes.push_back(size);
    return sizes;
}

TEST(TiffCodec, TruncatedFilesAreErrors) {
    test::ScratchDir dir;
    for (const auto& path : writeVarietyOfFiles(dir)) {
        const auto bytes = readFile(path);
        ASSERT_NO_THROW(decodeTiff(bytes, "whole", {})) << path.filename();
        for (const std::size_t size : truncationSizes(bytes.size()))
            decodeError(std::span(bytes).first(size),
                        path.filename().string() + "@" + std::to_string(size));
    }
}

TEST(TiffCodec, GarbageAndCorruptedFilesAreErrorsNotCrashes) {
    test::ScratchDir dir;
    std::mt19937 random(7);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 200; ++i) {
        std::vector<std::uint8_t> bytes = {'I', 'I', 42, 0};
        const int size = std::uniform_int_distribution<int>(0, 2000)(random);
        for (int k = 0; k < size; ++k) bytes.push_back(std::uint8_t(byte(random)));
        decodeError(bytes, "garbage" + std::to_string(i));
    }
    for (const auto& path : writeVarietyOfFiles(dir)) {
        const auto original = readFile(path);
        std::uniform_int_distribution<std::size_t> offset(0, original.size() - 1);
        for (int i = 0; i < 150; ++i) {
            auto bytes = original;
            for (int k = 0; k < 1 + i % 8; ++k) bytes[offset(random)] = std::uint8_t(byte(random));
            try {
                decodeTiff(bytes, "corrupt", {});
            } catch (const Error&) {
            } catch (const std::exception& e) {
                ADD_FAILURE() << path.filename() << " try " << i << ": " << e.what();
            }
        }
    }
}

TEST(TiffCodec, WriteErrorIsLumoErrorNamingThePath) {
    test::ScratchDir dir;
    const auto path = dir / "missing" / "a.tif";
    try {
        writeTiff(path, Image(4, 4, 3), {});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.location().file, path.string());
        EXPECT_THAT(e.message(), testing::StartsWith("cannot create TIFF file"));
    }
    EXPECT_THAT(dir.files(), testing::IsEmpty());
}

}  // namespace
}  // namespace lumo::image
