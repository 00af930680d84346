// Field values of VRML97 (ISO/IEC 14772-1 5.x) and X3D (ISO/IEC 19775-1 5), and the reader
// that turns tokens into them.
//
// Node values: SFNode and MFNode hold NodeHandle, an index into a node table that the parser
// owns. readFieldValue reads only the node values that need no parser (NULL, and "[ ]" / NULL
// for MFNode); a node body is the parser's job and is reported as an error here.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lumo/scene/Lexer.h"

namespace lumo::scene {

enum class FieldType : std::uint8_t {
    SFBool,
    MFBool,
    SFInt32,
    MFInt32,
    SFFloat,
    MFFloat,
    SFDouble,
    MFDouble,
    SFTime,
    MFTime,
    SFVec2f,
    MFVec2f,
    SFVec3f,
    MFVec3f,
    SFVec3d,
    MFVec3d,
    SFRotation,
    MFRotation,
    SFColor,
    MFColor,
    SFColorRGBA,
    MFColorRGBA,
    SFString,
    MFString,
    SFImage,
    MFImage,
    SFNode,
    MFNode,
};

// "SFFloat", "MFString", ...
const char* fieldTypeName(FieldType type);
// The FieldType called `name`; false when there is none.
bool fieldTypeFromName(std::string_view name, FieldType& type);
inline bool isMultiple(FieldType type) {
    return static_cast<int>(type) % 2 == 1;
}
// The single-valued type of an MF type (SF types map to themselves).
inline FieldType singleType(FieldType type) {
    return static_cast<FieldType>(static_cast<int>(type) & ~1);
}

// SFImage (ISO/IEC 14772-1 5.5): width, height, components (0..4), then width*height pixels,
// each one integer whose bytes hold the components (for 4: 0xRRGGBBAA), rows bottom to top.
struct PixelImage {
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t components = 0;
    std::vector<std::uint32_t> pixels;
    bool operator==(const PixelImage&) const = default;
};

// An index into the parser's node table; kNull is NULL.
struct NodeHandle {
    static constexpr std::uint32_t kNull = 0xffffffffu;
    std::uint32_t index = kNull;
    bool isNull() const { return index == kNull; }
    bool operator==(const NodeHandle&) const = default;
};

// Storage by C++ type; several field types share one (SFVec3f and SFColor are glm::vec3,
// SFRotation (axis x y z, angle in radians) and SFColorRGBA are glm::vec4, SFDouble and SFTime
// (seconds) are double). FieldValue::type says which field type it is.
using FieldStorage =
    std::variant<bool, std::int32_t, float, double, glm::vec2, glm::vec3, glm::dvec3, glm::vec4,
                 std::string, PixelImage, NodeHandle, std::vector<bool>, std::vector<std::int32_t>,
                 std::vector<float>, std::vector<double>, std::vector<glm::vec2>,
                 std::vector<glm::vec3>, std::vector<glm::dvec3>, std::vector<glm::vec4>,
                 std::vector<std::string>, std::vector<PixelImage>, std::vector<NodeHandle>>;

struct FieldValue {
    FieldType type = FieldType::SFBool;
    FieldStorage value;

    template <typename T>
    const T& as() const {
        return std::get<T>(value);
    }
    // Number of values: 1 for SF types, the element count for MF types.
    std::size_t size() const;
};

// The default value of a type: FALSE, 0, "", NULL, an empty MF list, rotation (0 0 1 0).
FieldValue defaultFieldValue(FieldType type);

struct FieldLimits {
    // Most values in one MF field (elements, not floats: an MFVec3f of n vectors counts n).
    std::uint64_t maxElements = std::uint64_t{1} << 28;
    // Most pixels (width * height) in one SFImage, checked before anything is allocated.
    std::uint64_t maxImagePixels = std::uint64_t{1} << 28;
};

// Reads one value of `type` from the lexer. MF values may be "[ v, v, ... ]" or a single value
// without brackets. SFBool accepts TRUE/FALSE, and true/false in X3D files. Integers may be
// hex (0x..); an integer token is a valid float. `fieldName` ("Sphere.radius") starts every
// error message, e.g. `room.wrl:3:14: Sphere.radius: expected a number, got "abc"`. Throws
// lumo::Error; storage grows only with values actually present (declared sizes are never
// trusted for allocation).
FieldValue readFieldValue(Lexer& lexer, FieldType type, std::string_view fieldName,
                          const FieldLimits& limits = {});

}  // namespace lumo::scene
