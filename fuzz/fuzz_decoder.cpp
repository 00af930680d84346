// libFuzzer target for one image decoder, chosen at compile time by LUMO_FUZZ_DECODER
// (decodeRgbe, decodePfm, decodeExr, decodeTiff: fuzz/CMakeLists.txt builds one binary each).
// The decoder must turn any input into an image or a lumo::Error: never a crash, a hang, a
// sanitizer report, or an allocation beyond the pixel limit.
#include <cstddef>
#include <cstdint>

#include "lumo/core/Error.h"
#include "lumo/image/ExrCodec.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/PfmCodec.h"
#include "lumo/image/RgbeCodec.h"
#include "lumo/image/TiffCodec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    lumo::image::ReadOptions options;
    options.maxPixels = 1 << 22;  // keeps each run's memory small; the limit check is exercised
    try {
        const lumo::image::Image image =
            lumo::image::LUMO_FUZZ_DECODER({data, size}, "fuzz-input", options);
        // Touch the last value so a short allocation would be caught by ASan.
        volatile float sink = image.empty() ? 0.0f : image.data()[image.valueCount() - 1];
        (void)sink;
    } catch (const lumo::Error&) {
    }
    return 0;
}
