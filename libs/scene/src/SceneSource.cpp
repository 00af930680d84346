#include "lumo/scene/SceneSource.h"

#include <zlib.h>

#include <algorithm>
#include <limits>

#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"

namespace lumo::scene {
namespace {

std::string inflateGzip(std::span<const std::uint8_t> bytes, const std::string& name,
                        std::uint64_t maxBytes) {
    z_stream stream{};
    // 15 + 16: gzip wrapper only (the caller has seen the magic number).
    if (inflateInit2(&stream, 15 + 16) != Z_OK) throw Error(name + ": cannot start gzip inflate");
    std::string out;
    std::size_t consumed = 0;
    char buffer[1 << 16];
    int status = Z_OK;
    try {
        while (true) {
            const std::size_t chunk =
                std::min<std::size_t>(bytes.size() - consumed, std::numeric_limits<uInt>::max());
            stream.next_in = const_cast<Bytef*>(bytes.data() + consumed);
            stream.avail_in = static_cast<uInt>(chunk);
            stream.next_out = reinterpret_cast<Bytef*>(buffer);
            stream.avail_out = sizeof(buffer);
            status = inflate(&stream, Z_NO_FLUSH);
            consumed += chunk - stream.avail_in;
            const std::size_t produced = sizeof(buffer) - stream.avail_out;
            if (out.size() + produced > maxBytes)
                throw Error(name + ": decompressed text exceeds the limit of " +
                            std::to_string(maxBytes) + " bytes");
            out.append(buffer, produced);
            if (status == Z_STREAM_END) {
                // Another gzip member may follow (concatenated .gz files are legal).
                if (consumed + 2 <= bytes.size() && bytes[consumed] == 0x1f &&
                    bytes[consumed + 1] == 0x8b) {
                    inflateReset(&stream);
                    continue;
                }
                break;
            }
            if (status == Z_BUF_ERROR && consumed == bytes.size() && produced == 0)
                throw Error(name + ": truncated gzip data");
            if (status != Z_OK && status != Z_BUF_ERROR)
                throw Error(name + ": corrupt gzip data (" +
                            (stream.msg ? stream.msg : "zlib error " + std::to_string(status)) +
                            ")");
        }
    } catch (...) {
        inflateEnd(&stream);
        throw;
    }
    inflateEnd(&stream);
    return out;
}

}  // namespace

bool isGzip(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b;
}

std::string decodeSceneBytes(std::span<const std::uint8_t> bytes, const std::string& name,
                             std::uint64_t maxBytes) {
    std::string text;
    if (isGzip(bytes)) {
        text = inflateGzip(bytes, name, maxBytes);
    } else {
        if (bytes.size() > maxBytes)
            throw Error(name + ": file exceeds the limit of " + std::to_string(maxBytes) +
                        " bytes");
        text.assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }
    if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xef &&
        static_cast<unsigned char>(text[1]) == 0xbb && static_cast<unsigned char>(text[2]) == 0xbf)
        text.erase(0, 3);
    return text;
}

std::string loadSceneText(const std::filesystem::path& path, std::uint64_t maxBytes) {
    // A gzip file is at most ~1000x smaller than its text, so the compressed file may be read
    // whole; the text limit is enforced while inflating.
    const std::vector<std::uint8_t> bytes = readFile(path, kMaxFileBytes);
    return decodeSceneBytes(bytes, path.string(), maxBytes);
}

}  // namespace lumo::scene
