// Exposure lists, --times and EXIF (ExposureList.h).
#include "lumo/image/ExposureList.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include <libexif/exif-data.h>

#include "lumo/core/Error.h"

namespace lumo::image {
namespace {

struct Token {
    std::string text;
    int column = 0;  // 1-based
};

std::vector<Token> splitFields(const std::string& line) {
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        if (i >= line.size()) break;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return tokens;
}

// A whole-token finite number, or false.
bool parseNumber(const std::string& text, double& value) {
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end != text.c_str() && *end == '\0' && std::isfinite(value);
}

double number(const std::string& file, int line, const Token& token, const char* what) {
    double value = 0;
    if (!parseNumber(token.text, value))
        throw Error({file, line, token.column},
                    std::string("expected ") + what + ", got \"" + token.text + "\"");
    return value;
}

double positive(const std::string& file, int line, const Token& token, const char* what) {
    const double value = number(file, line, token, what);
    if (!(value > 0))
        throw Error({file, line, token.column},
                    std::string(what) + " must be > 0, got " + token.text);
    return value;
}

}  // namespace

std::vector<ExposureEntry> readExposureList(const std::filesystem::path& listFile) {
    const std::string file = listFile.string();
    std::ifstream in(listFile);
    if (!in) throw Error({file}, "cannot open exposure list");
    const std::filesystem::path folder = listFile.parent_path();
    std::vector<ExposureEntry> entries;
    long declaredCount = -1;
    int declaredLine = 0;
    std::string line;
    for (int lineNumber = 1; std::getline(in, line); ++lineNumber) {
        const auto fields = splitFields(line);
        if (fields.empty() || fields[0].text[0] == '#') continue;
        ExposureEntry entry;
        entry.path = folder / fields[0].text;
        if (fields.size() == 1 && entries.empty() && declaredCount < 0) {
            double count = 0;
            if (parseNumber(fields[0].text, count) && count >= 0 && count == std::floor(count)) {
                declaredCount = static_cast<long>(count);
                declaredLine = lineNumber;
                continue;
            }
        }
        if (fields.size() == 2) {
            entry.exposure = positive(file, lineNumber, fields[1], "exposure time in seconds");
        } else if (fields.size() == 5) {
            // HDR Shop: name 1/shutter f-stop gain(dB) ND (ExposureList.h).
            const double inverseShutter =
                positive(file, lineNumber, fields[1], "inverse shutter time (1/seconds)");
            const double fStop = positive(file, lineNumber, fields[2], "f-stop");
            const double gainDb = number(file, lineNumber, fields[3], "gain in dB");
            const double nd = number(file, lineNumber, fields[4], "ND filter density");
            entry.exposure = (1.0 / inverseShutter) * std::pow(10.0, gainDb / 20.0) *
                             std::pow(10.0, -nd) / (fStop * fStop);
            if (!(entry.exposure > 0) || !std::isfinite(entry.exposure))
                throw Error({file, lineNumber, fields[0].column},
                            "relative exposure is not a positive finite number");
        } else {
            throw Error({file, lineNumber, fields[0].column},
                        "expected `name seconds` or `name 1/shutter f-stop gain ND`, got " +
                            std::to_string(fields.size()) + " fields");
        }
        entries.push_back(std::move(entry));
    }
    if (declaredCount >= 0 && static_cast<std::size_t>(declaredCount) != entries.size())
        throw Error({file, declaredLine, 1}, "list declares " + std::to_string(declaredCount) +
                                                 " images, found " +
                                                 std::to_string(entries.size()));
    if (entries.empty()) throw Error({file}, "exposure list names no images");
    return entries;
}

std::vector<double> parseExposureTimes(const std::string& text, const std::string& what) {
    std::vector<double> times;
    std::stringstream s(text);
    std::string item;
    int index = 0;
    while (std::getline(s, item, ',')) {
        ++index;
        double value = 0;
        if (!parseNumber(item, value) || !(value > 0))
            throw Error(what + ": value " + std::to_string(index) + " is \"" + item +
                        "\", expected an exposure time in seconds > 0");
        times.push_back(value);
    }
    if (times.empty()) throw Error(what + ": expected comma-separated exposure times in seconds");
    return times;
}

namespace {

struct ExifDataDeleter {
    void operator()(ExifData* d) const { exif_data_unref(d); }
};

// A rational or short tag as a double; NaN when absent or unusable.
double exifValue(ExifData* data, ExifTag tag) {
    ExifEntry* entry = exif_data_get_entry(data, tag);
    if (!entry || entry->components < 1 || !entry->data) return NAN;
    const ExifByteOrder order = exif_data_get_byte_order(data);
    switch (entry->format) {
        case EXIF_FORMAT_RATIONAL: {
            const ExifRational r = exif_get_rational(entry->data, order);
            return r.denominator == 0 ? NAN : static_cast<double>(r.numerator) / r.denominator;
        }
        case EXIF_FORMAT_SRATIONAL: {
            const ExifSRational r = exif_get_srational(entry->data, order);
            return r.denominator == 0 ? NAN : static_cast<double>(r.numerator) / r.denominator;
        }
        case EXIF_FORMAT_SHORT:
            return exif_get_short(entry->data, order);
        case EXIF_FORMAT_LONG:
            return exif_get_long(entry->data, order);
        default:
            return NAN;
    }
}

}  // namespace

double readExifExposure(const std::filesystem::path& path) {
    const std::string file = path.string();
    if (!std::filesystem::is_regular_file(path)) throw Error({file}, "cannot open image");
    std::unique_ptr<ExifData, ExifDataDeleter> data(exif_data_new_from_file(file.c_str()));
    if (!data)
        throw Error({file}, "no EXIF data to take the exposure time from; give --times or --list");
    const double time = exifValue(data.get(), EXIF_TAG_EXPOSURE_TIME);
    if (!(time > 0) || !std::isfinite(time))
        throw Error({file}, "EXIF has no usable ExposureTime; give --times or --list");
    double fNumber = exifValue(data.get(), EXIF_TAG_FNUMBER);
    if (!(fNumber > 0) || !std::isfinite(fNumber)) fNumber = 1;
    double iso = exifValue(data.get(), EXIF_TAG_ISO_SPEED_RATINGS);
    if (!(iso > 0) || !std::isfinite(iso)) iso = 100;
    return time * (iso / 100.0) / (fNumber * fNumber);
}

}  // namespace lumo::image
