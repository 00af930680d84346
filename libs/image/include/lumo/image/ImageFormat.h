// The image file formats lumo reads and writes, and how a file's format is recognised:
// by its content (magic bytes) first, by its extension second.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace lumo::image {

enum class ImageFormat { Unknown, Rgbe, Pfm, OpenExr, Tiff, Png, Jpeg, Gif, Bmp, Pnm, Tga };

// "Radiance RGBE", "PFM", "OpenEXR", "TIFF", "PNG", ...
std::string formatName(ImageFormat format);

// Format from the first bytes of a file; Unknown when no signature matches (TGA has none).
ImageFormat formatFromContent(std::span<const std::uint8_t> head);

// Format from the file name: .hdr .pic .rgbe, .pfm, .exr, .tif .tiff, .png, .jpg .jpeg, .gif,
// .bmp, .ppm .pgm .pnm, .tga (case-insensitive).
ImageFormat formatFromExtension(const std::filesystem::path& path);

// The format an output file's extension names, for the writers (.hdr .pfm .exr .tif .png .jpg
// and the other 8-bit ones); lumo::Error naming the file when it names none.
ImageFormat requireOutputFormat(const std::filesystem::path& path);

// True for formats that store linear HDR values (written without tone mapping).
bool isHdrFormat(ImageFormat format);

}  // namespace lumo::image
