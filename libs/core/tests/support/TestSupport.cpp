#include "TestSupport.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <random>

#include <unistd.h>

namespace lumo::test {

std::filesystem::path corpusDir() {
    if (const char* value = std::getenv("LUMO_CORPUS"); value && *value) {
        // An explicit folder that does not exist means: no corpus.
        if (!std::filesystem::is_directory(value)) return {};
        return std::filesystem::canonical(value);
    }
    // ../shared/corpus beside the checkout this test was built from.
    if (std::filesystem::is_directory(LUMO_SOURCE_CORPUS))
        return std::filesystem::canonical(LUMO_SOURCE_CORPUS);
    return {};
}

ScratchDir::ScratchDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "lumo";
    std::replace(name.begin(), name.end(), '/', '_');
    path_ =
        std::filesystem::temp_directory_path() /
        ("lumo-test-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

std::vector<std::string> ScratchDir::files() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace lumo::test
