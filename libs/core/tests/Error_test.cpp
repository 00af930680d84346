#include "lumo/core/Error.h"

#include <gtest/gtest.h>

namespace lumo {
namespace {

TEST(Error, PrefixesFileLineAndColumn) {
    const Error e({"room.wrl", 42, 7}, "Cylinder.radius must be > 0, got -1");
    EXPECT_STREQ(e.what(), "room.wrl:42:7: Cylinder.radius must be > 0, got -1");
    EXPECT_EQ(e.message(), "Cylinder.radius must be > 0, got -1");
    EXPECT_EQ(e.location().line, 42);
}

TEST(Error, NamesDetailForBinaryInputs) {
    const Error e({"sky.hdr", 0, 0, "scanline 3"}, "bad RLE run length 0");
    EXPECT_STREQ(e.what(), "sky.hdr: scanline 3: bad RLE run length 0");
}

TEST(Error, WithoutLocationIsTheMessage) {
    EXPECT_STREQ(Error("no input").what(), "no input");
    EXPECT_STREQ(Error({"a.pfm"}, "empty").what(), "a.pfm: empty");
}

}  // namespace
}  // namespace lumo
