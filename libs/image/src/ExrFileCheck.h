// Checks an OpenEXR file before the OpenEXR library reads it, for what the library trusts
// blindly: header attribute sizes (it may read a value as a size and allocate it), the image and
// tile sizes (it allocates by them), and that every chunk of part 0 lies inside the file (it
// decodes truncated files without complaint where it can).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include <ImathBox.h>
#include <ImfHeader.h>

namespace lumo::image {
struct ReadOptions;
}

namespace lumo::image::detail {

struct ExrHeaderInfo {
    Imf::Header header;  // part 0
    bool tiled = false;
    bool multipart = false;
    bool deep = false;
    std::uint64_t tableOffset = 0;  // where part 0's chunk offset table starts
};

// Reads part 0's header and runs every check; throws lumo::Error naming `name`.
ExrHeaderInfo checkExrFile(std::span<const std::uint8_t> bytes, const std::string& name,
                           const ReadOptions& options);

// As exrheader prints a box: "(0 0) - (99 49)".
std::string boxText(const Imath::Box2i& box);

}  // namespace lumo::image::detail
