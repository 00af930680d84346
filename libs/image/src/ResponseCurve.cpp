// Response curve text files (ResponseCurve.h).
#include "lumo/image/ResponseCurve.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "lumo/core/Error.h"
#include "lumo/core/FileIO.h"

namespace lumo::image {
namespace {

constexpr const char* kMagic = "lumo-response-curve";

// Whitespace-separated fields of a line with their 1-based columns.
std::vector<std::pair<std::string, int>> fieldsOf(const std::string& line) {
    std::vector<std::pair<std::string, int>> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i >= line.size()) break;
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        fields.emplace_back(line.substr(start, i - start), static_cast<int>(start) + 1);
    }
    return fields;
}

}  // namespace

void saveResponseCurve(const std::filesystem::path& path, const ResponseCurve& curve) {
    if (curve.channels() != 1 && curve.channels() != 3)
        throw Error({path.string()}, "a response curve needs 1 or 3 channels, got " +
                                         std::to_string(curve.channels()));
    std::string text = "# lumo camera response: code z, then g(z) = ln(exposure) per channel\n";
    text += std::string(kMagic) + " 1 " + std::to_string(curve.channels()) + "\n";
    char buffer[48];
    for (int z = 0; z < kCodeCount; ++z) {
        text += std::to_string(z);
        for (const auto& g : curve.logExposure) {
            std::snprintf(buffer, sizeof buffer, " %.9g", static_cast<double>(g[z]));
            text += buffer;
        }
        text += '\n';
    }
    writeFileAtomically(path, text.data(), text.size());
}

ResponseCurve loadResponseCurve(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::ifstream in(path);
    if (!in) throw Error({file}, "cannot open response curve");
    ResponseCurve curve;
    int channels = 0;
    int nextCode = 0;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        const auto fields = fieldsOf(line);
        if (fields.empty() || fields[0].first[0] == '#') continue;
        if (channels == 0) {
            if (fields.size() != 3 || fields[0].first != kMagic || fields[1].first != "1" ||
                (fields[2].first != "1" && fields[2].first != "3"))
                throw Error({file, lineNumber, fields[0].second},
                            std::string("expected the header `") + kMagic +
                                " 1 CHANNELS` with 1 or 3 channels");
            channels = std::atoi(fields[2].first.c_str());
            curve.logExposure.resize(channels);
            continue;
        }
        if (nextCode == kCodeCount)
            throw Error({file, lineNumber, fields[0].second}, "more than 256 codes");
        if (fields[0].first != std::to_string(nextCode))
            throw Error(
                {file, lineNumber, fields[0].second},
                "expected code " + std::to_string(nextCode) + ", got \"" + fields[0].first + "\"");
        if (static_cast<int>(fields.size()) != channels + 1)
            throw Error({file, lineNumber, fields[0].second},
                        "expected " + std::to_string(channels) + " values after the code, got " +
                            std::to_string(fields.size() - 1));
        for (int c = 0; c < channels; ++c) {
            const auto& [text, column] = fields[c + 1];
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(value))
                throw Error({file, lineNumber, column},
                            "expected a finite ln(exposure), got \"" + text + "\"");
            curve.logExposure[c][nextCode] = static_cast<float>(value);
        }
        ++nextCode;
    }
    if (channels == 0) throw Error({file}, std::string("missing the `") + kMagic + "` header");
    if (nextCode != kCodeCount)
        throw Error({file, lineNumber, 0}, "expected 256 codes, found " + std::to_string(nextCode));
    return curve;
}

}  // namespace lumo::image
