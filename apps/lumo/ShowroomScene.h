// The demo scene examples/showroom.wrl, embedded in the binary when CMake configures the build
// (apps/lumo/CMakeLists.txt; an edit to the file re-runs CMake), so `lumo demo` reads no file.
#pragma once

#include <string_view>

namespace lumo::app {

// The file's text, byte for byte.
std::string_view showroomSceneText();

// The name the embedded text goes by in diagnostics (it has no relative urls to resolve).
inline constexpr const char* kShowroomSceneName = "showroom.wrl";

}  // namespace lumo::app
