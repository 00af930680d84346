// Per-channel statistics, as `lumo hdr info` prints them and OpenImageIO's --stats computes them.
#pragma once

#include <cstddef>
#include <vector>

namespace lumo::image {

class Image;

struct ChannelStatistics {
    double min = 0;  // over finite values; 0 when there are none
    double max = 0;
    double mean = 0;  // arithmetic mean of finite values
    std::size_t nanCount = 0;
    std::size_t infCount = 0;
};

// One entry per channel, in storage order (R, G, B[, A] or Y).
std::vector<ChannelStatistics> computeStatistics(const Image& image);

}  // namespace lumo::image
