// Parallel loops over TBB. Work is split by index ranges, so results that each index writes on
// its own are identical whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>

namespace lumo {

// Calls body(begin, end) on disjoint sub-ranges of [begin, end) covering it, in parallel.
// `grain` is the smallest sub-range worth a task.
void parallelForRange(std::int64_t begin, std::int64_t end, std::int64_t grain,
                      const std::function<void(std::int64_t, std::int64_t)>& body);

// Caps the worker threads for the rest of the process (0 = all cores). Used by --threads.
void setMaxThreads(int threads);
int maxThreads();

}  // namespace lumo
