#include "lumo/core/Check.h"

#include <cstdio>
#include <cstdlib>

namespace lumo::detail {

void checkFailed(const char* file, int line, const std::string& what) {
    std::fprintf(stderr, "%s:%d: LUMO_CHECK failed: %s\n", file, line, what.c_str());
    std::fflush(stderr);
    std::abort();
}

}  // namespace lumo::detail
