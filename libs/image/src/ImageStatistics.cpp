#include "lumo/image/ImageStatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lumo/core/Parallel.h"
#include "lumo/image/Image.h"

namespace lumo::image {
namespace {

struct Accumulator {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    double sum = 0;
    std::size_t finite = 0, nan = 0, inf = 0;

    void merge(const Accumulator& o) {
        min = std::min(min, o.min);
        max = std::max(max, o.max);
        sum += o.sum;
        finite += o.finite;
        nan += o.nan;
        inf += o.inf;
    }
};

constexpr int kRowsPerChunk = 16;  // fixed chunks, merged in order: thread-count independent

}  // namespace

std::vector<ChannelStatistics> computeStatistics(const Image& image) {
    const int channels = image.channels();
    const int chunks = (image.height() + kRowsPerChunk - 1) / kRowsPerChunk;
    std::vector<std::vector<Accumulator>> partial(chunks, std::vector<Accumulator>(channels));
    parallelForRange(0, chunks, 1, [&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t chunk = begin; chunk < end; ++chunk) {
            auto& acc = partial[chunk];
            const int y1 = std::min(image.height(), static_cast<int>(chunk + 1) * kRowsPerChunk);
            for (int y = static_cast<int>(chunk) * kRowsPerChunk; y < y1; ++y) {
                const float* p = image.row(y);
                for (int x = 0; x < image.width(); ++x) {
                    for (int c = 0; c < channels; ++c, ++p) {
                        const float v = *p;
                        Accumulator& a = acc[c];
                        if (std::isnan(v)) {
                            ++a.nan;
                        } else if (std::isinf(v)) {
                            ++a.inf;
                        } else {
                            a.min = std::min<double>(a.min, v);
                            a.max = std::max<double>(a.max, v);
                            a.sum += v;
                            ++a.finite;
                        }
                    }
                }
            }
        }
    });
    std::vector<Accumulator> total(channels);
    for (const auto& chunk : partial)
        for (int c = 0; c < channels; ++c) total[c].merge(chunk[c]);
    std::vector<ChannelStatistics> out(channels);
    for (int c = 0; c < channels; ++c) {
        const Accumulator& a = total[c];
        if (a.finite > 0) {
            out[c].min = a.min;
            out[c].max = a.max;
            out[c].mean = a.sum / static_cast<double>(a.finite);
        }
        out[c].nanCount = a.nan;
        out[c].infCount = a.inf;
    }
    return out;
}

}  // namespace lumo::image
