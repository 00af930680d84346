// TIFF through libtiff, read from memory with TIFFClientOpenExt. libtiff's messages go to a
// per-file handler (never stderr); the last error becomes the text of the lumo::Error.
#include "lumo/image/TiffCodec.h"

#include <algorithm>
#include <array>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <tiffio.h>

#include "lumo/core/Error.h"
#include "lumo/image/ColourSpace.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/ToneMap.h"

namespace lumo::image {
namespace {

// ---- libtiff plumbing -------------------------------------------------------------------------

// What libtiff said last; handlers return 1 so that libtiff's global (stderr) handlers stay quiet.
struct TiffMessages {
    std::string lastError;
};

int onTiffError(TIFF*, void* user, const char* module, const char* format, va_list args) {
    char text[1024];
    std::vsnprintf(text, sizeof text, format, args);
    auto* messages = static_cast<TiffMessages*>(user);
    messages->lastError = module && *module ? std::string(module) + ": " + text : text;
    return 1;
}

int onTiffWarning(TIFF*, void*, const char*, const char*, va_list) {
    return 1;
}

struct TiffOptionsFree {
    void operator()(TIFFOpenOptions* options) const { TIFFOpenOptionsFree(options); }
};
struct TiffClose {
    void operator()(TIFF* tif) const { TIFFClose(tif); }
};
using TiffHandle = std::unique_ptr<TIFF, TiffClose>;

std::unique_ptr<TIFFOpenOptions, TiffOptionsFree> makeOpenOptions(TiffMessages& messages) {
    std::unique_ptr<TIFFOpenOptions, TiffOptionsFree> options(TIFFOpenOptionsAlloc());
    TIFFOpenOptionsSetErrorHandlerExtR(options.get(), onTiffError, &messages);
    TIFFOpenOptionsSetWarningHandlerExtR(options.get(), onTiffWarning, nullptr);
    return options;
}

// The client procedures over a span. The bytes are also offered as a read-only "mapping", as
// TIFFOpen's mmap is, so that libtiff bounds every strip by the real size.
struct MemoryFile {
    std::span<const std::uint8_t> bytes;
    std::uint64_t position = 0;
};

tmsize_t memoryRead(thandle_t handle, void* buffer, tmsize_t size) {
    auto* file = static_cast<MemoryFile*>(handle);
    if (size <= 0 || file->position >= file->bytes.size()) return 0;
    const std::uint64_t count =
        std::min<std::uint64_t>(std::uint64_t(size), file->bytes.size() - file->position);
    std::memcpy(buffer, file->bytes.data() + file->position, count);
    file->position += count;
    return tmsize_t(count);
}

tmsize_t memoryWrite(thandle_t, void*, tmsize_t) {
    return 0;
}

toff_t memorySeek(thandle_t handle, toff_t offset, int whence) {
    auto* file = static_cast<MemoryFile*>(handle);
    const std::uint64_t base = whence == SEEK_CUR   ? file->position
                               : whence == SEEK_END ? file->bytes.size()
                                                    : 0;
    file->position = base + offset;  // toff_t is unsigned: SEEK_CUR back wraps, as libtiff wants
    return file->position;
}

int memoryClose(thandle_t) {
    return 0;
}

toff_t memorySize(thandle_t handle) {
    return static_cast<MemoryFile*>(handle)->bytes.size();
}

int memoryMap(thandle_t handle, void** base, toff_t* size) {
    auto* file = static_cast<MemoryFile*>(handle);
    // libtiff only reads a mapping of a file opened for reading.
    *base = const_cast<std::uint8_t*>(file->bytes.data());
    *size = file->bytes.size();
    return 1;
}

void memoryUnmap(thandle_t, void*, toff_t) {}

// ---- header -----------------------------------------------------------------------------------

struct TiffInfo {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint16_t samplesPerPixel = 1;
    std::uint16_t bitsPerSample = 1;
    std::uint16_t sampleFormat = SAMPLEFORMAT_UINT;
    std::uint16_t photometric = 0;
    std::uint16_t planarConfig = PLANARCONFIG_CONTIG;
    std::uint16_t orientation = ORIENTATION_TOPLEFT;
    std::uint16_t compression = COMPRESSION_NONE;
    bool tiled = false;
    std::uint32_t blockWidth = 0;   // tile width, or the image width for strips
    std::uint32_t blockHeight = 0;  // tile height, or rows per strip (at most the height)
};

class TiffReader {
public:
    TiffReader(std::span<const std::uint8_t> bytes, const std::string& name)
        : name_(name), file_{bytes} {
        auto options = makeOpenOptions(messages_);
        tif_.reset(TIFFClientOpenExt(name.c_str(), "r", &file_, memoryRead, memoryWrite, memorySeek,
                                     memoryClose, memorySize, memoryMap, memoryUnmap,
                                     options.get()));
        if (!tif_) failInLibtiff("not a readable TIFF file");
    }

    TIFF* get() const { return tif_.get(); }

    const std::string& name() const { return name_; }
    [[noreturn]] void fail(const std::string& what) const { throw Error({name_}, what); }

    // For a failed libtiff call: its last message says why.
    [[noreturn]] void failInLibtiff(const std::string& what) const {
        const std::string& said = messages_.lastError;
        fail(said.empty() ? what : what + ": " + said);
    }

    template <typename T>
    T field(ttag_t tag, const char* tagName) const {
        T value{};
        if (!TIFFGetField(tif_.get(), tag, &value))
            failInLibtiff(std::string("missing tag ") + tagName);
        return value;
    }
    template <typename T>
    T fieldOr(ttag_t tag) const {
        T value{};
        TIFFGetFieldDefaulted(tif_.get(), tag, &value);
        return value;
    }

private:
    std::string name_;
    MemoryFile file_;
    TiffMessages messages_;
    TiffHandle tif_;
};

TiffInfo readInfo(const TiffReader& reader) {
    TiffInfo info;
    info.width = reader.field<std::uint32_t>(TIFFTAG_IMAGEWIDTH, "ImageWidth");
    info.height = reader.field<std::uint32_t>(TIFFTAG_IMAGELENGTH, "ImageLength");
    info.samplesPerPixel = reader.fieldOr<std::uint16_t>(TIFFTAG_SAMPLESPERPIXEL);
    info.bitsPerSample = reader.fieldOr<std::uint16_t>(TIFFTAG_BITSPERSAMPLE);
    info.sampleFormat = reader.fieldOr<std::uint16_t>(TIFFTAG_SAMPLEFORMAT);
    info.photometric =
        reader.field<std::uint16_t>(TIFFTAG_PHOTOMETRIC, "PhotometricInterpretation");
    info.planarConfig = reader.fieldOr<std::uint16_t>(TIFFTAG_PLANARCONFIG);
    info.orientation = reader.fieldOr<std::uint16_t>(TIFFTAG_ORIENTATION);
    info.compression = reader.fieldOr<std::uint16_t>(TIFFTAG_COMPRESSION);
    return info;
}

void readBlockShape(const TiffReader& reader, TiffInfo& info) {
    info.tiled = TIFFIsTiled(reader.get()) != 0;
    if (info.tiled) {
        info.blockWidth = reader.field<std::uint32_t>(TIFFTAG_TILEWIDTH, "TileWidth");
        info.blockHeight = reader.field<std::uint32_t>(TIFFTAG_TILELENGTH, "TileLength");
    } else {
        info.blockWidth = info.width;
        info.blockHeight =
            std::min(info.height, reader.fieldOr<std::uint32_t>(TIFFTAG_ROWSPERSTRIP));
    }
    if (info.blockWidth == 0 || info.blockHeight == 0)
        reader.fail(std::string(info.tiled ? "tile" : "strip") + " size is zero");
}

std::string compressionName(std::uint16_t compression) {
    const TIFFCodec* codec = TIFFFindCODEC(compression);
    return codec ? codec->name : std::to_string(compression);
}

std::string sampleFormatName(std::uint16_t format) {
    switch (format) {
        case SAMPLEFORMAT_UINT:
            return "uint";
        case SAMPLEFORMAT_INT:
            return "int";
        case SAMPLEFORMAT_IEEEFP:
            return "float";
        case SAMPLEFORMAT_VOID:
            return "void";
        default:
            return std::to_string(format);
    }
}

std::string photometricName(std::uint16_t photometric) {
    switch (photometric) {
        case PHOTOMETRIC_MINISWHITE:
            return "MinIsWhite";
        case PHOTOMETRIC_MINISBLACK:
            return "MinIsBlack";
        case PHOTOMETRIC_RGB:
            return "RGB";
        case PHOTOMETRIC_PALETTE:
            return "Palette";
        case PHOTOMETRIC_SEPARATED:
            return "Separated";
        case PHOTOMETRIC_YCBCR:
            return "YCbCr";
        case PHOTOMETRIC_CIELAB:
            return "CIELab";
        case PHOTOMETRIC_LOGL:
            return "LogL";
        case PHOTOMETRIC_LOGLUV:
            return "LogLuv";
        default:
            return std::to_string(photometric);
    }
}

void fillMetadata(ImageMetadata& metadata, const TiffInfo& info) {
    metadata.sourceFormat = "TIFF";
    auto& entries = metadata.header;
    entries.emplace_back("Compression", compressionName(info.compression));
    entries.emplace_back("BitsPerSample", std::to_string(info.bitsPerSample));
    entries.emplace_back("SampleFormat", sampleFormatName(info.sampleFormat));
    entries.emplace_back("Photometric", photometricName(info.photometric));
    entries.emplace_back("PlanarConfig",
                         info.planarConfig == PLANARCONFIG_SEPARATE ? "separate" : "contig");
    if (info.orientation != ORIENTATION_TOPLEFT)
        entries.emplace_back("Orientation", std::to_string(info.orientation));
}

void checkSize(const TiffInfo& info, const TiffReader& reader, const ReadOptions& options) {
    if (info.width == 0 || info.height == 0) reader.fail("image has zero size");
    checkImageSize(reader.name(), info.width, info.height, options);
}

// ---- samples ----------------------------------------------------------------------------------

enum class SampleKind { Unorm8, Unorm16, Float32 };

SampleKind sampleKind(const TiffInfo& info, const TiffReader& reader) {
    const bool isUint = info.sampleFormat == SAMPLEFORMAT_UINT;
    if (isUint && info.bitsPerSample == 8) return SampleKind::Unorm8;
    if (isUint && info.bitsPerSample == 16) return SampleKind::Unorm16;
    if (info.sampleFormat == SAMPLEFORMAT_IEEEFP && info.bitsPerSample == 32)
        return SampleKind::Float32;
    reader.fail("unsupported samples: " + std::to_string(info.bitsPerSample) + "-bit " +
                sampleFormatName(info.sampleFormat) +
                " (lumo reads 8- and 16-bit uint, 32-bit float and LogLuv)");
}

int bytesPerSample(SampleKind kind) {
    return kind == SampleKind::Unorm8 ? 1 : kind == SampleKind::Unorm16 ? 2 : 4;
}

// Output channels (1, 3 or 4) for the photometric interpretation; samples beyond them ignored.
int outputChannels(const TiffInfo& info, const TiffReader& reader) {
    const std::uint16_t samples = info.samplesPerPixel;
    int channels = 0;
    switch (info.photometric) {
        case PHOTOMETRIC_MINISBLACK:
        case PHOTOMETRIC_LOGL:
            channels = 1;
            break;
        case PHOTOMETRIC_RGB:
            channels = samples >= 4 ? 4 : 3;
            break;
        case PHOTOMETRIC_LOGLUV:
            channels = 3;
            break;
        default:
            reader.fail("unsupported photometric interpretation " +
                        photometricName(info.photometric) +
                        " (lumo reads MinIsBlack, RGB, LogL and LogLuv)");
    }
    if (samples < channels)
        reader.fail(photometricName(info.photometric) + " image with " + std::to_string(samples) +
                    " samples per pixel");
    return channels;
}

// Converts `count` samples `inStride` apart to floats `outStride` apart.
void convertSamples(const std::uint8_t* in, SampleKind kind, int inStride, float* out,
                    int outStride, std::uint32_t count, const std::array<float, 256>& srgb) {
    switch (kind) {
        case SampleKind::Unorm8:
            for (std::uint32_t i = 0; i < count; ++i) out[i * outStride] = srgb[in[i * inStride]];
            break;
        case SampleKind::Unorm16:
            for (std::uint32_t i = 0; i < count; ++i) {
                std::uint16_t v;
                std::memcpy(&v, in + std::size_t(i) * inStride * 2, 2);
                out[i * outStride] = float(v) / 65535.0f;
            }
            break;
        case SampleKind::Float32:
            for (std::uint32_t i = 0; i < count; ++i)
                std::memcpy(out + std::size_t(i) * outStride, in + std::size_t(i) * inStride * 4,
                            4);
            break;
    }
}

// Reads every strip or tile (each plane, for separate planes) into an image in stored order.
class BlockDecoder {
public:
    BlockDecoder(const TiffReader& reader, const TiffInfo& info, int channels)
        : reader_(reader), info_(info), channels_(channels), kind_(sampleKind(info, reader)) {
        separate_ = info.planarConfig == PLANARCONFIG_SEPARATE && info.samplesPerPixel > 1;
        planeSamples_ = separate_ ? 1 : info.samplesPerPixel;
        blockRowBytes_ = std::uint64_t(info.blockWidth) * planeSamples_ * bytesPerSample(kind_);
        const std::uint64_t blockBytes = blockRowBytes_ * info.blockHeight;
        // A hostile header can claim huge tiles or thousands of samples: bound the scratch
        // buffer by what the output image itself needs (plus room for small images' tiles).
        const std::uint64_t imageBytes = std::uint64_t(info.width) * info.height * channels * 4;
        if (blockBytes > 8 * imageBytes + (std::uint64_t{16} << 20))
            reader.fail("a " + std::string(info.tiled ? "tile" : "strip") + " would need " +
                        std::to_string(blockBytes) + " bytes, too many for a " +
                        std::to_string(info.width) + "x" + std::to_string(info.height) + " image");
        buffer_.resize(blockBytes);
    }

    Image decode() {
        Image image = Image::uninitialized(int(info_.width), int(info_.height), channels_);
        srgb_ = kind_ == SampleKind::Unorm8 ? srgbDecodeTable8() : std::array<float, 256>{};
        const int planes = separate_ ? channels_ : 1;
        for (int plane = 0; plane < planes; ++plane)
            for (std::uint32_t y = 0; y < info_.height; y += info_.blockHeight)
                for (std::uint32_t x = 0; x < info_.width; x += info_.blockWidth)
                    decodeBlock(image, x, y, plane);
        return image;
    }

private:
    void decodeBlock(Image& image, std::uint32_t x0, std::uint32_t y0, int plane) {
        TIFF* tif = reader_.get();
        const auto sample = static_cast<std::uint16_t>(plane);
        const std::uint32_t rows = std::min(info_.blockHeight, info_.height - y0);
        const std::uint32_t cols = std::min(info_.blockWidth, info_.width - x0);
        const auto size = tmsize_t(buffer_.size());
        const tmsize_t got = info_.tiled
                                 ? TIFFReadEncodedTile(tif, TIFFComputeTile(tif, x0, y0, 0, sample),
                                                       buffer_.data(), size)
                                 : TIFFReadEncodedStrip(tif, TIFFComputeStrip(tif, y0, sample),
                                                        buffer_.data(), size);
        const std::uint64_t needed = info_.tiled ? buffer_.size() : rows * blockRowBytes_;
        if (got < 0 || std::uint64_t(got) < needed)
            reader_.failInLibtiff("cannot decode the " +
                                  std::string(info_.tiled ? "tile" : "strip") + " at row " +
                                  std::to_string(y0) + ", column " + std::to_string(x0));
        const int bytes = bytesPerSample(kind_);
        for (std::uint32_t r = 0; r < rows; ++r) {
            const std::uint8_t* in = buffer_.data() + r * blockRowBytes_;
            float* out = image.row(int(y0 + r)) + std::size_t(x0) * channels_;
            if (separate_) {
                convertSamples(in, kind_, 1, out + plane, channels_, cols, srgb_);
                continue;
            }
            for (int c = 0; c < channels_; ++c)
                convertSamples(in + c * bytes, kind_, planeSamples_, out + c, channels_, cols,
                               srgb_);
        }
    }

    const TiffReader& reader_;
    const TiffInfo& info_;
    int channels_;
    SampleKind kind_;
    bool separate_ = false;
    int planeSamples_ = 1;
    std::uint64_t blockRowBytes_ = 0;
    std::vector<std::uint8_t> buffer_;
    std::array<float, 256> srgb_{};
};

// ---- colour and orientation -------------------------------------------------------------------

// The image as displayed, from the stored one: the Orientation tag says where the stored row 0
// and column 0 are (TIFF 6.0, section 8). Orientations 5-8 swap width and height. libtiff
// already replaces values outside 1-8 by the default, top-left.
Image applyOrientation(Image stored, std::uint16_t orientation) {
    if (orientation <= ORIENTATION_TOPLEFT || orientation > ORIENTATION_LEFTBOT) return stored;
    const int w = stored.width(), h = stored.height(), channels = stored.channels();
    const bool transposed = orientation >= ORIENTATION_LEFTTOP;
    Image out = Image::uninitialized(transposed ? h : w, transposed ? w : h, channels);
    out.metadata() = std::move(stored.metadata());
    for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
            int x = c, y = r;
            switch (orientation) {
                case ORIENTATION_TOPRIGHT:
                    x = w - 1 - c;
                    break;
                case ORIENTATION_BOTRIGHT:
                    x = w - 1 - c, y = h - 1 - r;
                    break;
                case ORIENTATION_BOTLEFT:
                    y = h - 1 - r;
                    break;
                case ORIENTATION_LEFTTOP:
                    x = r, y = c;
                    break;
                case ORIENTATION_RIGHTTOP:
                    x = h - 1 - r, y = c;
                    break;
                case ORIENTATION_RIGHTBOT:
                    x = h - 1 - r, y = w - 1 - c;
                    break;
                case ORIENTATION_LEFTBOT:
                    x = r, y = w - 1 - c;
                    break;
                default:
                    break;
            }
            std::memcpy(&out.at(x, y, 0), &stored.at(c, r, 0), sizeof(float) * channels);
        }
    }
    return out;
}

// LogLuv files are decoded by libtiff's SGILog codec; asking for float data makes it deliver
// CIE XYZ (LogLuv) or Y (LogL) as 32-bit floats.
void requestLogLuvFloats(const TiffReader& reader, TiffInfo& info) {
    if (info.compression != COMPRESSION_SGILOG && info.compression != COMPRESSION_SGILOG24)
        reader.fail(photometricName(info.photometric) + " image with compression " +
                    compressionName(info.compression) + " (expected SGILog or SGILog24)");
    if (!TIFFSetField(reader.get(), TIFFTAG_SGILOGDATAFMT, SGILOGDATAFMT_FLOAT))
        reader.failInLibtiff("cannot decode LogLuv data");
    info.bitsPerSample = reader.fieldOr<std::uint16_t>(TIFFTAG_BITSPERSAMPLE);
    info.sampleFormat = reader.fieldOr<std::uint16_t>(TIFFTAG_SAMPLEFORMAT);
    info.samplesPerPixel = reader.fieldOr<std::uint16_t>(TIFFTAG_SAMPLESPERPIXEL);
}

Image decodeTiffUnchecked(std::span<const std::uint8_t> bytes, const std::string& name,
                          const ReadOptions& options) {
    const TiffReader reader(bytes, name);
    TiffInfo info = readInfo(reader);
    checkSize(info, reader, options);
    ImageMetadata metadata;
    fillMetadata(metadata, info);
    const bool logLuv =
        info.photometric == PHOTOMETRIC_LOGLUV || info.photometric == PHOTOMETRIC_LOGL;
    if (logLuv) requestLogLuvFloats(reader, info);
    readBlockShape(reader, info);
    const int channels = outputChannels(info, reader);
    Image image = BlockDecoder(reader, info, channels).decode();
    if (info.photometric == PHOTOMETRIC_LOGLUV) convertXyzToRec709(image);
    image.metadata() = std::move(metadata);
    return applyOrientation(std::move(image), info.orientation);
}

// ---- writing ----------------------------------------------------------------------------------

// About 256 KiB per strip: large enough for deflate to find matches, small enough to stream.
std::uint32_t rowsPerStrip(const Image& image) {
    const std::size_t rowBytes = std::size_t(image.width()) * image.channels() * sizeof(float);
    return std::uint32_t(std::clamp<std::size_t>((std::size_t{256} << 10) / rowBytes, 1,
                                                 std::size_t(image.height())));
}

void setWriteTags(TIFF* tif, const Image& image, std::uint32_t stripRows) {
    const auto channels = static_cast<std::uint16_t>(image.channels());
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, std::uint32_t(image.width()));
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, std::uint32_t(image.height()));
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, channels);
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 32);
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_IEEEFP);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC,
                 channels == 1 ? PHOTOMETRIC_MINISBLACK : PHOTOMETRIC_RGB);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
    TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
    TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_FLOATINGPOINT);
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, stripRows);
    if (channels == 4) {
        // Alpha as OpenEXR and renderers store it: colour premultiplied.
        const std::uint16_t extra[] = {EXTRASAMPLE_ASSOCALPHA};
        TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, extra);
    }
}

void writeTiffUnchecked(const std::filesystem::path& path, const Image& image) {
    const std::string name = path.string();
    if (image.empty()) throw Error({name}, "cannot write an empty image");
    TiffMessages messages;
    auto fail = [&](const std::string& what) {
        throw Error({name}, messages.lastError.empty() ? what : what + ": " + messages.lastError);
    };
    auto options = makeOpenOptions(messages);
    // BigTIFF once the raw pixels approach the 4 GiB offsets of classic TIFF.
    const bool big = image.valueCount() * sizeof(float) >= (std::size_t{1} << 31);
    TiffHandle tif(TIFFOpenExt(name.c_str(), big ? "w8" : "w", options.get()));
    if (!tif) fail("cannot create TIFF file");
    const std::uint32_t stripRows = rowsPerStrip(image);
    setWriteTags(tif.get(), image, stripRows);

    const std::size_t rowValues = std::size_t(image.width()) * image.channels();
    // The predictor rewrites the buffer it is given, so each strip is copied first.
    std::vector<float> strip(rowValues * stripRows);
    for (std::uint32_t y = 0, s = 0; y < std::uint32_t(image.height()); y += stripRows, ++s) {
        const std::uint32_t rows = std::min(stripRows, std::uint32_t(image.height()) - y);
        std::memcpy(strip.data(), image.row(int(y)), rowValues * rows * sizeof(float));
        if (TIFFWriteEncodedStrip(tif.get(), s, strip.data(),
                                  tmsize_t(rowValues * rows * sizeof(float))) < 0)
            fail("cannot write strip " + std::to_string(s));
    }
    if (!TIFFFlush(tif.get())) fail("cannot finish TIFF file");
}

}  // namespace

Image decodeTiff(std::span<const std::uint8_t> bytes, const std::string& name,
                 const ReadOptions& options) {
    try {
        return decodeTiffUnchecked(bytes, name, options);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error({name}, e.what());
    }
}

void writeTiff(const std::filesystem::path& path, const Image& image, const WriteOptions&) {
    try {
        writeTiffUnchecked(path, image);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error({path.string()}, e.what());
    }
}

}  // namespace lumo::image
