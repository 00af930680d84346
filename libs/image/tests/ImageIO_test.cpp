#include "lumo/image/ImageIO.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ImageTestSupport.h"
#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"
#include "lumo/image/ToneMap.h"

namespace lumo::image {
namespace {

Image gradient(int width, int height, int channels) {
    Image image(width, height, channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c)
                image.at(x, y, c) = 0.01f + static_cast<float>(x + 2 * y + 3 * c) / 17.0f;
    return image;
}

TEST(ImageIO, FloatFormatsRoundTripBitExact) {
    test::ScratchDir dir;
    for (const char* name : {"a.pfm", "a.exr", "a.tif"}) {
        for (int channels : {1, 3}) {
            Image image = gradient(19, 7, channels);
            image.at(3, 2, 0) = -1.5f;
            image.at(4, 2, 0) = std::numeric_limits<float>::denorm_min();
            writeImage(dir / name, image);
            SCOPED_TRACE(std::string(name) + " " + std::to_string(channels));
            test::expectBitExact(readImage(dir / name), image);
        }
    }
    Image rgba = gradient(5, 4, 4);
    for (const char* name : {"b.exr", "b.tif"}) {
        writeImage(dir / name, rgba);
        SCOPED_TRACE(name);
        test::expectBitExact(readImage(dir / name), rgba);
    }
}

TEST(ImageIO, RadianceRoundTripsWithinRgbePrecision) {
    test::ScratchDir dir;
    const Image image = gradient(40, 9, 3);
    writeImage(dir / "a.hdr", image);
    const Image decoded = readImage(dir / "a.hdr");
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const glm::vec3 original = image.rgb(x, y);
            // 8-bit mantissas share the exponent of the largest channel.
            const float tolerance = std::max(original.r, std::max(original.g, original.b)) / 128;
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(decoded.rgb(x, y)[c], original[c], tolerance) << x << "," << y;
        }
    }
}

TEST(ImageIO, PngRoundTripsWithinQuantisation) {
    test::ScratchDir dir;
    const Image image = gradient(16, 8, 3);  // values in (0, 2]: clamp keeps those <= 1
    WriteOptions options;
    options.toneMap.op = ToneMapOperator::Clamp;
    for (int bits : {8, 16}) {
        options.pngBits = bits;
        writeImage(dir / "a.png", image, options);
        const Image decoded = readImage(dir / "a.png");
        ASSERT_EQ(decoded.channels(), 3);
        // Half a code value in sRGB space; the sRGB slope is at most 12.92, and at most 1/2.4
        // times the value over it in the power segment.
        const float code = 0.5f / static_cast<float>((1 << bits) - 1);
        for (std::size_t i = 0; i < image.valueCount(); ++i) {
            const float expected = std::min(image.values()[i], 1.0f);
            const float encoded = srgbEncode(expected);
            EXPECT_NEAR(srgbEncode(decoded.values()[i]), encoded, code * 1.01f) << bits << " " << i;
        }
        EXPECT_EQ(decoded.metadata().sourceFormat, "PNG");
    }
}

TEST(ImageIO, ChoosesTheFormatByContentBeforeExtension) {
    test::ScratchDir dir;
    writeImage(dir / "real.hdr", gradient(8, 2, 3));
    std::filesystem::copy_file(dir / "real.hdr", dir / "disguised.png");
    EXPECT_EQ(readImage(dir / "disguised.png").metadata().sourceFormat, "Radiance RGBE");
    EXPECT_EQ(formatFromContent(std::vector<std::uint8_t>{'P', 'f', '\n'}), ImageFormat::Pfm);
    EXPECT_EQ(formatFromContent(std::vector<std::uint8_t>{0x76, 0x2f, 0x31, 0x01}),
              ImageFormat::OpenExr);
    EXPECT_EQ(formatFromContent(std::vector<std::uint8_t>{'M', 'M', 0, 42}), ImageFormat::Tiff);
    EXPECT_EQ(formatFromExtension("x/Y.TIFF"), ImageFormat::Tiff);
    EXPECT_EQ(formatFromExtension("sky.pic"), ImageFormat::Rgbe);
}

TEST(ImageIO, ReportsUnknownAndEmptyFiles) {
    test::ScratchDir dir;
    writeFileAtomically(dir / "notes.txt", "hello world", 11);
    writeFileAtomically(dir / "empty.hdr", "", 0);
    try {
        readImage(dir / "notes.txt");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.message(),
                  "unknown image format: expected Radiance .hdr, .pfm, .exr, .tif, .png, .jpg, "
                  ".gif, .bmp, .ppm/.pgm or .tga");
    }
    try {
        readImage(dir / "empty.hdr");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "file is empty: expected an image");
    }
}

TEST(ImageIO, FailedWritesLeaveNoFile) {
    test::ScratchDir dir;
    const Image image = gradient(4, 4, 3);
    EXPECT_THROW(writeImage(dir / "a.bmp", image), Error);  // no BMP writer
    EXPECT_THROW(writeImage(dir / "a.xyz", image), Error);
    EXPECT_THROW(writeImage(dir / "missing-folder" / "a.exr", image), Error);
    EXPECT_THROW(writeImage(dir / "b.exr", Image()), Error);
    WriteOptions badBits;
    badBits.pngBits = 12;
    EXPECT_THROW(writeImage(dir / "a.png", image, badBits), Error);
    EXPECT_THAT(dir.files(), testing::IsEmpty());
}

// A cut file either fails with lumo::Error or, when only trailing bytes that hold no pixels
// are gone (PNG's IEND chunk, say), decodes to exactly the whole file's pixels: never garbage.
TEST(ImageIO, EveryFormatsTruncationIsAnErrorOrLosesNothing) {
    test::ScratchDir dir;
    const Image image = gradient(24, 12, 3);
    for (const char* name : {"t.hdr", "t.pfm", "t.exr", "t.tif", "t.png"}) {
        writeImage(dir / name, image);
        const auto bytes = readFile(dir / name);
        const Image whole = decodeImage(bytes, name);
        for (std::size_t size = 0; size < bytes.size(); size += 1 + bytes.size() / 97) {
            const std::span<const std::uint8_t> cut(bytes.data(), size);
            try {
                const Image decoded = decodeImage(cut, name);
                SCOPED_TRACE(std::string(name) + " cut to " + std::to_string(size));
                test::expectBitExact(decoded, whole);
            } catch (const Error&) {
            }
        }
    }
}

TEST(ImageIO, GarbageIsAnError) {
    std::vector<std::uint8_t> garbage(4096);
    std::uint32_t state = 12345;
    for (auto& b : garbage)
        b = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
    for (const auto& magic : std::vector<std::vector<std::uint8_t>>{
             {'#', '?', 'R', 'A', 'D', 'I', 'A', 'N', 'C', 'E', '\n'},
             {'P', 'F', '\n'},
             {0x76, 0x2f, 0x31, 0x01},
             {'I', 'I', 42, 0},
             {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'},
             {0xff, 0xd8, 0xff}}) {
        std::vector<std::uint8_t> bytes = magic;
        bytes.insert(bytes.end(), garbage.begin(), garbage.end());
        EXPECT_THROW(decodeImage(bytes, "garbage"), Error) << static_cast<int>(magic[0]);
    }
}

}  // namespace
}  // namespace lumo::image
