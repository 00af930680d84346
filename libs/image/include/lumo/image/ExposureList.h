// Exposure values for HDR assembly: how much light each frame of a bracketed stack gathered,
// relative to the others. Only ratios matter to the merge (HdrAssembly.h); the unit is
// "seconds at f/1, unity gain, no filter", so a plain exposure time in seconds is also one.
//
// Sources, in the order `lumo hdr assemble` tries them:
//  - an exposure list file (readExposureList), either
//      `name seconds`                                  (one frame per line), or
//      `name inverse_shutter f_stop gain_db nd`       (HDR Shop's .hdr_image_list format, as in
//                                                       Debevec's Memorial sequence), where the
//    relative exposure is (1 / inverse_shutter) * 10^(gain_db / 20) * 10^(-nd) / f_stop^2
//    (time, sensor gain as an amplitude ratio, ND optical density, aperture area);
//  - EXIF ExposureTime, FNumber and ISO of JPEG files (readExifExposure).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lumo::image {

struct ExposureEntry {
    std::filesystem::path path;  // resolved against the list file's folder
    double exposure = 0;         // relative exposure, > 0
};

// Reads a list file. '#' starts a comment line; blank lines are skipped. A line holding a
// single integer before the first frame is HDR Shop's image count and must match the frames
// found. Throws lumo::Error with file:line:column for a malformed line, a time <= 0, an
// unreadable file or a count mismatch; frames themselves are not opened here.
std::vector<ExposureEntry> readExposureList(const std::filesystem::path& listFile);

// Parses "T1,T2,..." (seconds, each > 0), as given to --times. `what` names the option in
// errors ("--times: value 2 is \"0\", expected an exposure time in seconds > 0").
std::vector<double> parseExposureTimes(const std::string& text, const std::string& what);

// The relative exposure from a JPEG's EXIF: ExposureTime * (ISO / 100) / FNumber^2, with ISO 100
// and f/1 when those tags are absent. Throws lumo::Error naming the file when it cannot be read,
// has no EXIF block or no usable ExposureTime.
double readExifExposure(const std::filesystem::path& path);

}  // namespace lumo::image
