// ToneCurves.glsl is compiled as C++ by ToneMap.cpp; these tests prove it is also valid GLSL 4.50,
// as the GPU tone-mapping pass will use it.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "TestSupport.h"

namespace lumo::image {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool haveGlslangValidator() {
    return std::system("command -v glslangValidator > /dev/null 2>&1") == 0;
}

// The uniforms carry ToneMapParameters, as the GPU pass will.
constexpr const char* kShaderMain = R"(
layout(location = 0) in vec3 vRadiance;
layout(location = 0) out vec4 fragColour;
uniform int uOp;
uniform float uScale;
uniform float uLogAverage;
uniform float uKey;
uniform float uWhiteLuminance;
uniform float uMaxLuminance;
uniform float uDragoBias;
uniform int uTransfer;
uniform float uGamma;

void main() {
    fragColour = vec4(lumoToneMap(vRadiance, uOp, uScale, uLogAverage, uKey, uWhiteLuminance,
                                  uMaxLuminance, uDragoBias, uTransfer, uGamma), 1.0f);
}
)";

TEST(ToneCurvesGlsl, FileHasNoPreprocessorLines) {
    // It is #included inside a C++ namespace and after #version in a shader.
    const std::string source = readFile(LUMO_TONE_CURVES_GLSL);
    ASSERT_FALSE(source.empty()) << LUMO_TONE_CURVES_GLSL;
    std::istringstream lines(source);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string::npos) {
            EXPECT_NE(line[first], '#') << "line " << number << ": " << line;
        }
    }
}

TEST(ToneCurvesGlsl, CompilesAsGlsl450FragmentShader) {
    if (!haveGlslangValidator())
        GTEST_SKIP() << "glslangValidator not found (Debian package glslang-tools); skipping";
    const std::string source = readFile(LUMO_TONE_CURVES_GLSL);
    ASSERT_FALSE(source.empty()) << LUMO_TONE_CURVES_GLSL;

    test::ScratchDir dir;
    const std::string shader = (dir / "tone.frag").string();
    const std::string log = (dir / "glslang.log").string();
    {
        std::ofstream out(shader, std::ios::binary);
        out << "#version 450\n" << source << kShaderMain;
    }
    const std::string command = "glslangValidator -S frag '" + shader + "' > '" + log + "' 2>&1";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 0) << command << "\n" << readFile(log);
}

}  // namespace
}  // namespace lumo::image
