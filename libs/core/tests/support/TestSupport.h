// Helpers shared by every lumo test: where the shared corpus is, and scratch folders.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace lumo::test {

// The corpus folder: $LUMO_CORPUS, else ../shared/corpus beside the checkout. Empty when absent.
std::filesystem::path corpusDir();

// A fresh, empty folder removed (with its contents) when this object goes.
class ScratchDir {
public:
    ScratchDir();
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
    // Names of the files in the folder, sorted (to prove no partial output was left behind).
    std::vector<std::string> files() const;

private:
    std::filesystem::path path_;
};

}  // namespace lumo::test

// Skips the current test, saying why, when the shared corpus is absent.
#define LUMO_REQUIRE_CORPUS()                                                      \
    do {                                                                           \
        if (::lumo::test::corpusDir().empty())                                     \
            GTEST_SKIP() << "shared corpus not found (set LUMO_CORPUS or provide " \
                            "../shared/corpus); skipping";                         \
    } while (false)
