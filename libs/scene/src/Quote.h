// Quoting input text for error messages: bounded length, control bytes shown as '?', so hostile
// input cannot flood or garble a terminal.
#pragma once

#include <string>
#include <string_view>

namespace lumo::scene::detail {

inline std::string quoteForMessage(std::string_view text, std::size_t maxBytes = 60) {
    std::string out = "\"";
    const bool cut = text.size() > maxBytes;
    for (std::size_t i = 0; i < text.size() && i < maxBytes; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        out += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
    }
    out += cut ? "...\"" : "\"";
    return out;
}

}  // namespace lumo::scene::detail
