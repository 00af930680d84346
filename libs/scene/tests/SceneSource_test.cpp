#include "lumo/scene/SceneSource.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <string>
#include <vector>

#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"

namespace lumo::scene {
namespace {

std::vector<std::uint8_t> gzipped(const std::string& text) {
    z_stream stream{};
    EXPECT_EQ(deflateInit2(&stream, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY),
              Z_OK);
    std::vector<std::uint8_t> out(deflateBound(&stream, text.size()) + 64);
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
    stream.avail_in = static_cast<uInt>(text.size());
    stream.next_out = out.data();
    stream.avail_out = static_cast<uInt>(out.size());
    EXPECT_EQ(deflate(&stream, Z_FINISH), Z_STREAM_END);
    out.resize(stream.total_out);
    deflateEnd(&stream);
    return out;
}

std::vector<std::uint8_t> bytesOf(const std::string& s) {
    return {s.begin(), s.end()};
}

TEST(SceneSource, PassesPlainTextThrough) {
    EXPECT_EQ(decodeSceneBytes(bytesOf("#VRML V2.0 utf8\r\nShape {}"), "a.wrl"),
              "#VRML V2.0 utf8\r\nShape {}");
}

TEST(SceneSource, StripsUtf8Bom) {
    EXPECT_EQ(decodeSceneBytes(bytesOf("\xef\xbb\xbf#VRML V2.0 utf8\n"), "a.wrl"),
              "#VRML V2.0 utf8\n");
    EXPECT_EQ(decodeSceneBytes(gzipped("\xef\xbb\xbf#X3D V3.0 utf8\n"), "a.x3dv"),
              "#X3D V3.0 utf8\n");
}

TEST(SceneSource, DetectsGzipByContentWhateverTheName) {
    std::string text = "#VRML V2.0 utf8\n";
    for (int i = 0; i < 20000; ++i) text += "Shape { geometry Box {} }\n";
    const std::vector<std::uint8_t> gz = gzipped(text);
    EXPECT_TRUE(isGzip(gz));
    EXPECT_FALSE(isGzip(bytesOf(text)));
    test::ScratchDir dir;
    writeFileAtomically(dir / "scene.wrl", gz.data(), gz.size());  // no .gz in the name
    EXPECT_EQ(loadSceneText(dir / "scene.wrl"), text);
}

TEST(SceneSource, ReadsConcatenatedGzipMembers) {
    std::vector<std::uint8_t> gz = gzipped("#VRML V2.0 utf8\n");
    const std::vector<std::uint8_t> second = gzipped("Shape {}\n");
    gz.insert(gz.end(), second.begin(), second.end());
    EXPECT_EQ(decodeSceneBytes(gz, "a.wrl.gz"), "#VRML V2.0 utf8\nShape {}\n");
}

TEST(SceneSource, ReportsTruncatedAndCorruptGzip) {
    std::vector<std::uint8_t> gz = gzipped(std::string(10000, 'x') + "abcdefgh");
    gz.resize(gz.size() / 2);
    try {
        decodeSceneBytes(gz, "a.wrl.gz");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "a.wrl.gz: truncated gzip data");
    }
    std::vector<std::uint8_t> bad = {0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3, 0xff, 0xff, 0xff, 0xff};
    EXPECT_THROW(decodeSceneBytes(bad, "b.wrl.gz"), Error);
}

TEST(SceneSource, EnforcesTheTextLimit) {
    const std::vector<std::uint8_t> gz = gzipped(std::string(1 << 20, ' '));
    try {
        decodeSceneBytes(gz, "bomb.wrl.gz", 1000);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "bomb.wrl.gz: decompressed text exceeds the limit of 1000 bytes");
    }
    try {
        decodeSceneBytes(bytesOf(std::string(2000, ' ')), "big.wrl", 1000);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "big.wrl: file exceeds the limit of 1000 bytes");
    }
}

}  // namespace
}  // namespace lumo::scene
