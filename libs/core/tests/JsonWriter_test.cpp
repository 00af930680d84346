#include "lumo/core/JsonWriter.h"

#include <limits>

#include <gtest/gtest.h>

namespace lumo {
namespace {

TEST(JsonWriter, WritesNestedContainersWithCommas) {
    JsonWriter j;
    j.beginObject().key("a").value(1).key("b").beginArray().value("x").value(2.5).endArray();
    j.key("c").beginObject().endObject().endObject();
    EXPECT_EQ(j.str(), R"({"a":1,"b":["x",2.5],"c":{}})");
}

TEST(JsonWriter, EscapesStringsAndWritesNonFiniteAsNull) {
    JsonWriter j;
    j.beginArray().value("q\"\\\n\x01").value(std::numeric_limits<double>::infinity());
    j.value(std::numeric_limits<double>::quiet_NaN()).value(true).endArray();
    EXPECT_EQ(j.str(), R"(["q\"\\\n\u0001",null,null,true])");
}

}  // namespace
}  // namespace lumo
