// Exposure lists, --times and EXIF exposure: values and exact error texts.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"
#include "lumo/image/ExposureList.h"

namespace lumo::image {
namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

std::filesystem::path writeText(const test::ScratchDir& dir, const std::string& name,
                                const std::string& text) {
    writeFileAtomically(dir / name, text.data(), text.size());
    return dir / name;
}

TEST(ExposureList, ReadsSecondsAndHdrShopLines) {
    test::ScratchDir dir;
    const auto seconds =
        readExposureList(writeText(dir, "s.txt", "# comment\n\na.png 0.5\nb.png 2\n"));
    ASSERT_EQ(seconds.size(), 2u);
    EXPECT_EQ(seconds[0].path, dir.path() / "a.png");
    EXPECT_DOUBLE_EQ(seconds[0].exposure, 0.5);
    EXPECT_DOUBLE_EQ(seconds[1].exposure, 2.0);
    // 1/shutter 4 (0.25 s), f/2, +20 dB gain (x10), ND 1 (/10): 0.25 / 4.
    const auto shop =
        readExposureList(writeText(dir, "h.txt",
                                   "# Number of Images\n2\n# name 1/shutter f gain ND\n"
                                   "a.png 4 2 20 1\nb.png 0.5 8 0 0\n"));
    ASSERT_EQ(shop.size(), 2u);
    EXPECT_NEAR(shop[0].exposure, 0.25 / 4, 1e-15);
    EXPECT_NEAR(shop[1].exposure, 2.0 / 64, 1e-15);
}

TEST(ExposureList, ReportsBadLinesWithFileLineAndColumn) {
    test::ScratchDir dir;
    const auto zero = writeText(dir, "zero.txt", "a.png 1\nb.png   0\n");
    EXPECT_EQ(errorOf([&] { readExposureList(zero); }),
              zero.string() + ":2:9: exposure time in seconds must be > 0, got 0");
    const auto negative = writeText(dir, "neg.txt", "a.png -1 8 0 0\n");
    EXPECT_EQ(errorOf([&] { readExposureList(negative); }),
              negative.string() + ":1:7: inverse shutter time (1/seconds) must be > 0, got -1");
    const auto word = writeText(dir, "word.txt", "a.png fast\n");
    EXPECT_EQ(errorOf([&] { readExposureList(word); }),
              word.string() + ":1:7: expected exposure time in seconds, got \"fast\"");
    const auto fields = writeText(dir, "fields.txt", "a.png 1 2 3\n");
    EXPECT_EQ(errorOf([&] { readExposureList(fields); }),
              fields.string() +
                  ":1:1: expected `name seconds` or `name 1/shutter f-stop gain ND`, got 4 fields");
    const auto count = writeText(dir, "count.txt", "3\na.png 1\nb.png 2\n");
    EXPECT_EQ(errorOf([&] { readExposureList(count); }),
              count.string() + ":1:1: list declares 3 images, found 2");
    const auto empty = writeText(dir, "empty.txt", "# nothing\n");
    EXPECT_EQ(errorOf([&] { readExposureList(empty); }),
              empty.string() + ": exposure list names no images");
    EXPECT_EQ(errorOf([&] { readExposureList(dir / "missing.txt"); }),
              (dir / "missing.txt").string() + ": cannot open exposure list");
}

TEST(ExposureList, ParsesCommaSeparatedTimes) {
    EXPECT_EQ(parseExposureTimes("0.5,1,2e1", "--times"), (std::vector<double>{0.5, 1, 20}));
    EXPECT_EQ(errorOf([] { parseExposureTimes("1,0,2", "--times"); }),
              "--times: value 2 is \"0\", expected an exposure time in seconds > 0");
    EXPECT_EQ(errorOf([] { parseExposureTimes("1,,2", "--times"); }),
              "--times: value 2 is \"\", expected an exposure time in seconds > 0");
}

// A JPEG-like file holding only SOI, an APP1 EXIF block and EOI: ExposureTime 1/250 s, FNumber
// 2.8, ISO 400, written byte by byte (TIFF little endian) so the test does not trust libexif.
std::vector<std::uint8_t> exifJpeg() {
    std::vector<std::uint8_t> tiff;
    auto u16 = [&](unsigned v) {
        tiff.push_back(static_cast<std::uint8_t>(v & 0xff));
        tiff.push_back(static_cast<std::uint8_t>(v >> 8));
    };
    auto u32 = [&](unsigned v) {
        u16(v & 0xffff);
        u16(v >> 16);
    };
    auto entry = [&](unsigned tag, unsigned type, unsigned count, unsigned value) {
        u16(tag);
        u16(type);
        u32(count);
        u32(value);
    };
    tiff.insert(tiff.end(), {'I', 'I', 42, 0});
    u32(8);                    // IFD0 at 8
    u16(1);                    // one entry
    entry(0x8769, 4, 1, 26);   // ExifIFD pointer
    u32(0);                    // no IFD1
    u16(3);                    // Exif IFD at 26, three entries
    entry(0x829A, 5, 1, 68);   // ExposureTime, RATIONAL at 68
    entry(0x829D, 5, 1, 76);   // FNumber, RATIONAL at 76
    entry(0x8827, 3, 1, 400);  // ISOSpeedRatings, SHORT inline
    u32(0);
    u32(1);
    u32(250);
    u32(28);
    u32(10);
    std::vector<std::uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xE1};
    const std::size_t length = 2 + 6 + tiff.size();
    jpeg.push_back(static_cast<std::uint8_t>(length >> 8));
    jpeg.push_back(static_cast<std::uint8_t>(length & 0xff));
    jpeg.insert(jpeg.end(), {'E', 'x', 'i', 'f', 0, 0});
    jpeg.insert(jpeg.end(), tiff.begin(), tiff.end());
    jpeg.insert(jpeg.end(), {0xFF, 0xD9});
    return jpeg;
}

TEST(ExposureList, ReadsExifExposureTimeApertureAndIso) {
    test::ScratchDir dir;
    const auto bytes = exifJpeg();
    writeFileAtomically(dir / "a.jpg", bytes.data(), bytes.size());
    EXPECT_NEAR(readExifExposure(dir / "a.jpg"), (1.0 / 250) * 4 / (2.8 * 2.8), 1e-12);
}

TEST(ExposureList, ExifErrorsNameTheFile) {
    test::ScratchDir dir;
    const auto plain = writeText(dir, "plain.jpg", "\xFF\xD8\xFF\xD9");
    EXPECT_EQ(errorOf([&] { readExifExposure(plain); }),
              plain.string() +
                  ": no EXIF data to take the exposure time from; give --times or "
                  "--list");
    EXPECT_EQ(errorOf([&] { readExifExposure(dir / "none.jpg"); }),
              (dir / "none.jpg").string() + ": cannot open image");
}

}  // namespace
}  // namespace lumo::image
