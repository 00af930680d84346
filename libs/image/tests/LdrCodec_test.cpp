#include "lumo/image/LdrCodec.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ToneMap.h"

namespace lumo::image {
namespace {

using Bytes = std::vector<std::uint8_t>;

Image decode(const Bytes& bytes, const std::string& name = "test") {
    return decodeLdr(bytes, name, ReadOptions{});
}

// 2x1 pixels: red, and mid-grey 128 (sRGB-decoded to 0.2158605).
const std::uint8_t kPixels[] = {255, 0, 0, 128, 128, 128};
constexpr float kGrey128 = 0.2158605f;

void appendToBytes(void* context, void* data, int size) {
    auto* out = static_cast<Bytes*>(context);
    const auto* p = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}

void expectRedAndGrey(const Image& image, float tolerance) {
    ASSERT_EQ(image.width(), 2);
    ASSERT_EQ(image.height(), 1);
    EXPECT_NEAR(image.at(0, 0, 0), 1.0f, tolerance);
    EXPECT_NEAR(image.at(0, 0, 1), 0.0f, tolerance);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(1, 0, c), kGrey128, tolerance);
}

TEST(LdrCodec, DecodesPpmWithTheSrgbCurve) {
    const std::string header = "P6\n2 1\n255\n";
    Bytes ppm(header.begin(), header.end());
    ppm.insert(ppm.end(), std::begin(kPixels), std::end(kPixels));
    const Image image = decode(ppm);
    EXPECT_EQ(image.channels(), 3);
    expectRedAndGrey(image, 1e-6f);
    EXPECT_EQ(image.metadata().sourceFormat, "PNM");
}

TEST(LdrCodec, DecodesBmpAndTga) {
    Bytes bmp, tga;
    ASSERT_TRUE(stbi_write_bmp_to_func(appendToBytes, &bmp, 2, 1, 3, kPixels));
    ASSERT_TRUE(stbi_write_tga_to_func(appendToBytes, &tga, 2, 1, 3, kPixels));
    expectRedAndGrey(decode(bmp), 1e-6f);
    EXPECT_EQ(decode(bmp).metadata().sourceFormat, "BMP");
    // TGA has no signature: it is recognised by its extension.
    expectRedAndGrey(decodeImage(tga, "picture.tga"), 1e-6f);
}

TEST(LdrCodec, DecodesGifAsRgba) {
    // 1x1 GIF89a, palette [red, blue], pixel index 0 (LZW: clear, 0, end).
    const Bytes gif = {'G', 'I',  'F', '8', '9', 'a', 1, 0, 1, 0, 0x80, 0, 0, 255,  0,    0, 0,   0,
                       255, 0x2c, 0,   0,   0,   0,   1, 0, 1, 0, 0,    2, 2, 0x44, 0x01, 0, 0x3b};
    const Image image = decode(gif);
    ASSERT_EQ(image.channels(), 4);
    EXPECT_EQ(image.at(0, 0, 0), 1.0f);
    EXPECT_EQ(image.at(0, 0, 2), 0.0f);
    EXPECT_EQ(image.at(0, 0, 3), 1.0f);
}

TEST(LdrCodec, KeepsGreyAndAlphaLinear) {
    const std::uint8_t greyAlpha[] = {128, 51};
    Bytes png;
    ASSERT_TRUE(stbi_write_png_to_func(appendToBytes, &png, 1, 1, 2, greyAlpha, 2));
    const Image image = decode(png);
    ASSERT_EQ(image.channels(), 4);
    EXPECT_NEAR(image.at(0, 0, 0), kGrey128, 1e-6f);
    EXPECT_NEAR(image.at(0, 0, 3), 0.2f, 1e-6f);  // alpha is not sRGB-encoded
}

TEST(LdrCodec, JpegRoundTripIsCloseToTheToneMappedInput) {
    test::ScratchDir dir;
    Image image(16, 16, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) image.setRgb(x, y, glm::vec3(0.2f, 0.5f, 0.05f));
    WriteOptions options;
    options.toneMap.op = ToneMapOperator::Clamp;
    writeImage(dir / "flat.jpg", image, options);
    const Image decoded = readImage(dir / "flat.jpg");
    EXPECT_EQ(decoded.metadata().sourceFormat, "JPEG");
    // A flat colour survives JPEG at quality 95 within a few code values of sRGB.
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(srgbEncode(decoded.at(8, 8, c)), srgbEncode(image.at(8, 8, c)), 3.0f / 255)
            << c;
}

TEST(LdrCodec, ReportsUndecodableData) {
    const Bytes notPng = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 0};
    try {
        decode(notPng, "broken.png");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.location().file, "broken.png");
        EXPECT_NE(e.message().find("cannot decode image"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace lumo::image
