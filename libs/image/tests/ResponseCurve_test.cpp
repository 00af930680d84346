// Response curve files: round trip and exact error texts.
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"
#include "lumo/image/ResponseCurve.h"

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

TEST(ResponseCurve, HatWeightIsZeroAtTheEndsAndPeaksInTheMiddle) {
    EXPECT_EQ(hatWeight(0), 0.0f);
    EXPECT_EQ(hatWeight(255), 0.0f);
    EXPECT_EQ(hatWeight(127), 127.0f);
    EXPECT_EQ(hatWeight(128), 127.0f);
    EXPECT_EQ(hatWeight(10), 10.0f);
}

TEST(ResponseCurve, RoundTripsExactly) {
    test::ScratchDir dir;
    ResponseCurve curve;
    curve.logExposure.resize(3);
    for (int c = 0; c < 3; ++c)
        for (int z = 0; z < kCodeCount; ++z)
            curve.logExposure[c][z] = 0.0123456789f * static_cast<float>((z - 128) * (c + 1));
    saveResponseCurve(dir / "r.txt", curve);
    const ResponseCurve back = loadResponseCurve(dir / "r.txt");
    ASSERT_EQ(back.channels(), 3);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.logExposure[c], curve.logExposure[c]);
}

TEST(ResponseCurve, ReportsMalformedFilesWithLineAndColumn) {
    test::ScratchDir dir;
    auto write = [&](const std::string& text) {
        writeFileAtomically(dir / "bad.txt", text.data(), text.size());
        return dir / "bad.txt";
    };
    const std::string name = (dir / "bad.txt").string();
    EXPECT_EQ(errorOf([&] { loadResponseCurve(write("curve 1 3\n")); }),
              name +
                  ":1:1: expected the header `lumo-response-curve 1 CHANNELS` with 1 or 3 "
                  "channels");
    EXPECT_EQ(errorOf([&] { loadResponseCurve(write("lumo-response-curve 1 1\n0 -5\n2 -4\n")); }),
              name + ":3:1: expected code 1, got \"2\"");
    EXPECT_EQ(errorOf([&] { loadResponseCurve(write("lumo-response-curve 1 1\n0  nan\n")); }),
              name + ":2:4: expected a finite ln(exposure), got \"nan\"");
    EXPECT_EQ(errorOf([&] { loadResponseCurve(write("lumo-response-curve 1 3\n0 1 2\n")); }),
              name + ":2:1: expected 3 values after the code, got 2");
    EXPECT_EQ(errorOf([&] { loadResponseCurve(write("lumo-response-curve 1 1\n0 1\n")); }),
              name + ":2: expected 256 codes, found 1");
    EXPECT_EQ(errorOf([&] { loadResponseCurve(write("# only a comment\n")); }),
              name + ": missing the `lumo-response-curve` header");
}

}  // namespace
}  // namespace lumo::image
