// Loading the text of a VRML97 / X3D classic file: gzip is detected by content (bytes 1f 8b),
// whatever the extension, and a UTF-8 byte-order mark is removed. Line ends are left as they are
// (the Lexer accepts LF, CRLF and CR).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace lumo::scene {

// Largest scene text accepted, after inflation: 1 GiB.
inline constexpr std::uint64_t kMaxSceneBytes = std::uint64_t{1} << 30;

// True when `bytes` start with the gzip magic number 1f 8b.
bool isGzip(std::span<const std::uint8_t> bytes);

// Turns a file's bytes into its text: inflates gzip (all members of a multi-member stream),
// strips a UTF-8 BOM. `name` is used in error messages. Throws lumo::Error on a corrupt or
// truncated gzip stream, or when the text would exceed maxBytes.
std::string decodeSceneBytes(std::span<const std::uint8_t> bytes, const std::string& name,
                             std::uint64_t maxBytes = kMaxSceneBytes);

// Reads a file and decodes it with decodeSceneBytes; errors name the path.
std::string loadSceneText(const std::filesystem::path& path,
                          std::uint64_t maxBytes = kMaxSceneBytes);

}  // namespace lumo::scene
