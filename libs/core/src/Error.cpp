#include "lumo/core/Error.h"

namespace lumo {

std::string SourceLocation::str() const {
    std::string s = file;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (column > 0) s += ":" + std::to_string(column);
    }
    if (!detail.empty()) s += (s.empty() ? "" : ": ") + detail;
    return s;
}

namespace {
std::string withLocation(const SourceLocation& location, const std::string& message) {
    const std::string where = location.str();
    return where.empty() ? message : where + ": " + message;
}
}  // namespace

Error::Error(const std::string& message) : std::runtime_error(message), message_(message) {}

Error::Error(SourceLocation location, const std::string& message)
    : std::runtime_error(withLocation(location, message)),
      location_(std::move(location)),
      message_(message) {}

}  // namespace lumo
