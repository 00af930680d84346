// A progress bar on stderr for work that takes more than about a second. It draws nothing when
// stderr is not a terminal, and nothing before the first second has passed, so quick work and
// logs stay clean. Thread-safe: workers call advance() concurrently.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace lumo {

class Progress {
public:
    Progress(std::string label, std::uint64_t total);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void advance(std::uint64_t steps = 1);
    // Completes the bar (draws 100% if anything was drawn) and ends the line.
    void finish();

    // Overrides terminal detection, for tests and for --quiet.
    static void setEnabled(bool enabled);

private:
    void draw(std::uint64_t done, bool final);

    std::string label_;
    std::uint64_t total_;
    std::atomic<std::uint64_t> done_{0};
    std::chrono::steady_clock::time_point start_;
    std::atomic<std::int64_t> nextDrawMs_;
    std::mutex drawMutex_;
    bool drawn_ = false;
    bool finished_ = false;
};

}  // namespace lumo
