// lumo::Error: the one exception type for a user's mistake (bad file, bad option).
// Programming errors are LUMO_CHECK failures (Check.h), never exceptions.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace lumo {

// Where in a text input an error was found. line and column are 1-based; 0 means unknown.
// For binary inputs `detail` names the place instead ("scanline 37", "byte 4096").
struct SourceLocation {
    SourceLocation() = default;
    SourceLocation(std::string file_, int line_ = 0, int column_ = 0, std::string detail_ = {})
        : file(std::move(file_)), line(line_), column(column_), detail(std::move(detail_)) {}

    std::string file;
    int line = 0;
    int column = 0;
    std::string detail;

    // "file:line:column", "file:line", "file: detail" or "file", whichever is known.
    std::string str() const;
};

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message);
    Error(SourceLocation location, const std::string& message);

    const SourceLocation& location() const { return location_; }
    // The message without the location prefix.
    const std::string& message() const { return message_; }

private:
    SourceLocation location_;
    std::string message_;
};

}  // namespace lumo
