// Numbers in error messages, written as %g writes them ("0", "0.5", "1e-07").
#pragma once

#include <cstdio>
#include <string>

namespace lumo::image {

inline std::string shortNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

}  // namespace lumo::image
