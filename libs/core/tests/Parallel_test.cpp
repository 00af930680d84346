#include "lumo/core/Parallel.h"

#include <atomic>
#include <vector>

#include <gtest/gtest.h>

namespace lumo {
namespace {

TEST(Parallel, CoversEveryIndexExactlyOnce) {
    std::vector<std::atomic<int>> hits(10007);
    parallelForRange(0, static_cast<std::int64_t>(hits.size()), 64,
                     [&](std::int64_t b, std::int64_t e) {
                         for (std::int64_t i = b; i < e; ++i) hits[i]++;
                     });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
}

TEST(Parallel, EmptyRangeCallsNothing) {
    bool called = false;
    parallelForRange(5, 5, 1, [&](std::int64_t, std::int64_t) { called = true; });
    EXPECT_FALSE(called);
}

}  // namespace
}  // namespace lumo
