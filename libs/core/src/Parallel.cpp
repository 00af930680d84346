#include "lumo/core/Parallel.h"

#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

namespace lumo {
namespace {
std::unique_ptr<tbb::global_control> gThreadLimit;
}

void parallelForRange(std::int64_t begin, std::int64_t end, std::int64_t grain,
                      const std::function<void(std::int64_t, std::int64_t)>& body) {
    if (end <= begin) return;
    tbb::parallel_for(tbb::blocked_range<std::int64_t>(begin, end, grain > 0 ? grain : 1),
                      [&](const tbb::blocked_range<std::int64_t>& r) { body(r.begin(), r.end()); });
}

void setMaxThreads(int threads) {
    gThreadLimit.reset();
    if (threads > 0)
        gThreadLimit = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
}

int maxThreads() {
    return static_cast<int>(
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

}  // namespace lumo
