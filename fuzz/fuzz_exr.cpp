// libFuzzer target: decodeExr must turn any input into an image or a lumo::Error, never a crash,
// hang, sanitizer report or an allocation beyond the pixel limit.
#include <cstddef>
#include <cstdint>

#include "lumo/core/Error.h"
#include "lumo/image/ExrCodec.h"
#include "lumo/image/ImageIO.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    lumo::image::ReadOptions options;
    options.maxPixels = 1 << 22;  // keeps each run's memory small; the limit check is exercised
    try {
        const lumo::image::Image image =
            lumo::image::decodeExr({data, size}, "fuzz-input", options);
        volatile float sink = image.empty() ? 0.0f : image.data()[image.valueCount() - 1];
        (void)sink;
    } catch (const lumo::Error&) {
    }
    return 0;
}
