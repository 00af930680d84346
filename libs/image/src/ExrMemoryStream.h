// An Imf::IStream over bytes in memory, for reading EXR files without touching the disk again.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>

#include <Iex.h>
#include <ImfIO.h>

namespace lumo::image::detail {

// Reading past the end throws, which is how OpenEXR learns
// that a file is truncated.
class MemoryIStream : public Imf::IStream {
public:
    MemoryIStream(std::span<const std::uint8_t> bytes, const std::string& name)
        : Imf::IStream(name.c_str()), bytes_(bytes) {}

    bool read(char c[], int n) override {
        if (n < 0 || position_ > bytes_.size() || bytes_.size() - position_ < std::size_t(n))
            throw Iex::InputExc("unexpected end of file (reading " + std::to_string(n) +
                                " bytes at offset " + std::to_string(position_) + " of " +
                                std::to_string(bytes_.size()) + ")");
        std::memcpy(c, bytes_.data() + position_, std::size_t(n));
        position_ += std::size_t(n);
        return position_ < bytes_.size();
    }
    std::uint64_t tellg() override { return position_; }
    void seekg(std::uint64_t position) override { position_ = position; }

private:
    std::span<const std::uint8_t> bytes_;
    std::uint64_t position_ = 0;
};

}  // namespace lumo::image::detail
