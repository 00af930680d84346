// A bounds-checked cursor over bytes in memory, for the own-code decoders (RGBE, PFM). It never
// reads past the end: callers ask how much remains, and text helpers track line and column for
// error messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace lumo::image::detail {

class ByteReader {
public:
    explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

    std::size_t offset() const { return offset_; }
    std::size_t remaining() const { return bytes_.size() - offset_; }
    bool atEnd() const { return offset_ >= bytes_.size(); }
    const std::uint8_t* current() const { return bytes_.data() + offset_; }
    void skip(std::size_t n) { offset_ += n; }  // caller checked remaining() >= n

    // 1-based line and column of the current offset (counts '\n' before it).
    int line() const { return line_; }
    int column() const { return static_cast<int>(offset_ - lineStart_) + 1; }

    // Reads up to (not including) '\n', consuming the '\n'. Returns false at end of data without
    // a newline; `maxLength` bounds the line so a binary blob cannot be read as one huge line.
    bool readLine(std::string_view& line, std::size_t maxLength) {
        const std::size_t start = offset_;
        const std::size_t limit = std::min(bytes_.size(), start + maxLength + 1);
        for (std::size_t i = start; i < limit; ++i) {
            if (bytes_[i] == '\n') {
                line = {reinterpret_cast<const char*>(bytes_.data()) + start, i - start};
                offset_ = i + 1;
                ++line_;
                lineStart_ = offset_;
                return true;
            }
        }
        return false;
    }

private:
    std::span<const std::uint8_t> bytes_;
    std::size_t offset_ = 0;
    int line_ = 1;
    std::size_t lineStart_ = 0;
};

}  // namespace lumo::image::detail
