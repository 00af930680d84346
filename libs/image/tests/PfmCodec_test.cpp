#include "lumo/image/PfmCodec.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumo/core/Error.h"
#include "lumo/image/ImageIO.h"

namespace lumo::image {
namespace {

using Bytes = std::vector<std::uint8_t>;

Image decode(const Bytes& bytes) {
    return decodePfm(bytes, "test.pfm", ReadOptions{});
}

std::string errorOf(const Bytes& bytes) {
    try {
        decode(bytes);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

Bytes withHeader(const std::string& header, const std::vector<float>& values, bool bigEndian) {
    Bytes out(header.begin(), header.end());
    for (float v : values) {
        std::uint8_t b[4];
        std::memcpy(b, &v, 4);
        if (bigEndian) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
        out.insert(out.end(), b, b + 4);
    }
    return out;
}

bool sameBits(float a, float b) {
    return std::memcmp(&a, &b, 4) == 0;
}

TEST(PfmCodec, RoundTripsRgbAndGreyBitExact) {
    for (int channels : {1, 3}) {
        Image image(5, 3, channels);
        float v = -2.5f;
        for (float& x : image.values()) x = (v += 0.37f);
        image.values()[0] = std::numeric_limits<float>::quiet_NaN();
        image.values()[1] = std::numeric_limits<float>::infinity();
        image.values()[2] = std::numeric_limits<float>::denorm_min();
        const Image decoded = decode(encodePfm(image));
        ASSERT_EQ(decoded.channels(), channels);
        ASSERT_EQ(decoded.width(), 5);
        for (std::size_t i = 0; i < image.valueCount(); ++i)
            ASSERT_TRUE(sameBits(decoded.values()[i], image.values()[i])) << i;
    }
}

TEST(PfmCodec, StoresRowsBottomToTop) {
    // Two rows: the file's first row is the image's bottom row.
    const Image image = decode(withHeader("Pf\n1 2\n-1.0\n", {1.0f, 2.0f}, false));
    EXPECT_EQ(image.at(0, 0, 0), 2.0f);
    EXPECT_EQ(image.at(0, 1, 0), 1.0f);
}

TEST(PfmCodec, PositiveScaleMeansBigEndian) {
    const Image big = decode(withHeader("PF\n1 1\n1.0\n", {0.5f, 1.5f, -3.0f}, true));
    EXPECT_EQ(big.rgb(0, 0), glm::vec3(0.5f, 1.5f, -3.0f));
    const Image little = decode(withHeader("PF 1 1 -2.0\n", {0.5f, 1.5f, -3.0f}, false));
    EXPECT_EQ(little.rgb(0, 0), glm::vec3(0.5f, 1.5f, -3.0f));
    EXPECT_EQ(little.metadata().find("scale"), "-2.0");
}

TEST(PfmCodec, EveryTruncationIsAnError) {
    Image image(4, 3, 3);
    const Bytes whole = encodePfm(image);
    for (std::size_t size = 0; size < whole.size(); ++size)
        EXPECT_THROW(
            decode(Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(size))), Error)
            << size;
}

TEST(PfmCodec, ReportsMalformedHeadersWithLineAndColumn) {
    EXPECT_EQ(errorOf(Bytes{'P', '6', '\n'}),
              "test.pfm:1:1: not a PFM file: expected \"PF\" or \"Pf\", got \"P6\"");
    const std::string zero = "PF\n0 4\n-1\n";
    EXPECT_EQ(errorOf(Bytes(zero.begin(), zero.end())),
              "test.pfm:2:1: the width must be > 0, got 0");
    const std::string word = "PF\n4 four\n-1\n";
    EXPECT_EQ(errorOf(Bytes(word.begin(), word.end())),
              "test.pfm:2:3: expected the height as a whole number, got \"four\"");
    const std::string scale = "PF\n4 4\n0\n";
    EXPECT_EQ(errorOf(Bytes(scale.begin(), scale.end())),
              "test.pfm:3:1: expected a non-zero scale (negative: little-endian), got \"0\"");
    const std::string ends = "PF\n4 4";
    EXPECT_EQ(errorOf(Bytes(ends.begin(), ends.end())),
              "test.pfm:2:4: file ends in the header: expected the scale");
}

TEST(PfmCodec, RejectsLyingDimensionsBeforeAllocating) {
    std::string header = "PF\n100000 100000\n-1\n";
    Bytes file(header.begin(), header.end());
    file.resize(1024, 0);
    EXPECT_EQ(errorOf(file),
              "test.pfm: image is 100000x100000, more than the limit of 268435456 pixels");
    header = "PF\n1000 1000\n-1\n";
    file.assign(header.begin(), header.end());
    file.resize(1024, 0);
    EXPECT_EQ(errorOf(file),
              "test.pfm: file is truncated: 1000x1000 needs 12000000 bytes of pixels, found 1008");
}

}  // namespace
}  // namespace lumo::image
