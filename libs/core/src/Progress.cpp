#include "lumo/core/Progress.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace lumo {
namespace {

// -1: follow the terminal; 0/1: forced.
std::atomic<int> gForced{-1};

constexpr std::int64_t kFirstDrawMs = 1000;  // nothing is drawn for work shorter than this
constexpr std::int64_t kRedrawMs = 100;      // at most ten redraws a second
constexpr int kBarWidth = 30;

bool enabled() {
    const int forced = gForced.load();
    if (forced >= 0) return forced == 1;
    static const bool tty = ::isatty(STDERR_FILENO) == 1;
    return tty;
}

}  // namespace

void Progress::setEnabled(bool on) {
    gForced = on ? 1 : 0;
}

Progress::Progress(std::string label, std::uint64_t total)
    : label_(std::move(label)),
      total_(std::max<std::uint64_t>(total, 1)),
      start_(std::chrono::steady_clock::now()),
      nextDrawMs_(kFirstDrawMs) {}

Progress::~Progress() {
    finish();
}

void Progress::advance(std::uint64_t steps) {
    const std::uint64_t done = done_.fetch_add(steps) + steps;
    if (!enabled()) return;
    const auto elapsedMs = std::chrono::duration_cast<std::chrono::milliseconds>(
                               std::chrono::steady_clock::now() - start_)
                               .count();
    std::int64_t next = nextDrawMs_.load();
    if (elapsedMs < next) return;
    if (!nextDrawMs_.compare_exchange_strong(next, elapsedMs + kRedrawMs)) return;
    draw(done, false);
}

void Progress::finish() {
    std::lock_guard lock(drawMutex_);
    if (finished_) return;
    finished_ = true;
    if (drawn_) {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        std::fprintf(stderr, "\r%s [%s] 100%% %.1fs\033[K\n", label_.c_str(),
                     std::string(kBarWidth, '#').c_str(), seconds);
        std::fflush(stderr);
    }
}

void Progress::draw(std::uint64_t done, bool /*final*/) {
    std::lock_guard lock(drawMutex_);
    if (finished_) return;
    const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = fraction > 0 ? seconds * (1 - fraction) / fraction : 0;
    const int filled = static_cast<int>(fraction * kBarWidth);
    std::fprintf(stderr, "\r%s [%s%s] %3d%% ETA %.0fs\033[K", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(kBarWidth - filled, '.').c_str(),
                 static_cast<int>(fraction * 100), eta);
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace lumo
