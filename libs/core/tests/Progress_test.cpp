#include "lumo/core/Progress.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TestSupport.h"

namespace lumo {
namespace {

// Runs `body` with stderr redirected to a file and returns what was written.
template <typename Body>
std::string captureStderr(const test::ScratchDir& dir, Body body) {
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    std::FILE* file = std::fopen((dir / "err").c_str(), "w");
    ::dup2(::fileno(file), STDERR_FILENO);
    body();
    std::fflush(stderr);
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
    std::fclose(file);
    std::ifstream in(dir / "err");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Progress, QuickWorkDrawsNothing) {
    test::ScratchDir dir;
    Progress::setEnabled(true);
    const std::string err = captureStderr(dir, [] {
        Progress progress("quick", 10);
        for (int i = 0; i < 10; ++i) progress.advance();
    });
    Progress::setEnabled(false);
    EXPECT_EQ(err, "");
}

TEST(Progress, SlowWorkDrawsABarAndFinishesAtHundredPercent) {
    test::ScratchDir dir;
    Progress::setEnabled(true);
    const std::string err = captureStderr(dir, [] {
        Progress progress("slow", 4);
        progress.advance();
        std::this_thread::sleep_for(std::chrono::milliseconds(1100));
        progress.advance();  // past the first second: draws 50%
    });
    Progress::setEnabled(false);
    EXPECT_THAT(err, testing::HasSubstr("slow [###############...............]  50%"));
    EXPECT_THAT(err, testing::HasSubstr("100%"));
    EXPECT_EQ(err.back(), '\n');
}

TEST(Progress, DisabledDrawsNothingEvenWhenSlow) {
    test::ScratchDir dir;
    Progress::setEnabled(false);
    const std::string err = captureStderr(dir, [] {
        Progress progress("slow", 2);
        std::this_thread::sleep_for(std::chrono::milliseconds(1100));
        progress.advance();
    });
    EXPECT_EQ(err, "");
}

}  // namespace
}  // namespace lumo
