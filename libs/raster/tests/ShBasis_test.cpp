// The GLSL SH basis (shaders/shBasis.glsl) and the series form of ibl.glsl's irradiance, run on
// the GPU in a compute shader (llvmpipe under EGL) for a Fibonacci spiral of unit normals:
//  - every basis function of every order 0..8 equals libs/envmap's evalShBasis (ordering,
//    signs and normalisation) to 1e-5 relative, with the basis's RMS over the sphere,
//    1/sqrt(4 pi) for every orthonormal Y_lm, as the floor of the scale near its zeros;
//  - at order 2 the series sum_lm E_lm Y_lm(n) of ImageLighting's coefficients equals the
//    9-coefficient matrices path (n, 1)^T M (n, 1) of the same environment to 1e-5 relative.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "RasterTestSupport.h"
#include "lumo/envmap/SkyMap.h"
#include "lumo/envmap/SphericalHarmonics.h"
#include "lumo/gl/Buffer.h"
#include "lumo/gl/Program.h"
#include "lumo/raster/ImageLighting.h"

namespace lumo::raster {
namespace {

constexpr int kNormals = 2000;

// Reads normals[i].xyz and writes shBasis (`basis`) or both irradiance forms of ibl.glsl
// (`irradiance`: matrices then series, RGB each) into values[].
constexpr const char* kProbeShader = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Normals { vec4 normals[]; };
layout(std430, binding = 1) writeonly buffer Values { float values[]; };
uniform int uCount;
#include "ibl.glsl"
void main() {
    const int i = int(gl_GlobalInvocationID.x);
    if (i >= uCount) return;
    const vec3 n = normals[i].xyz;
#if LUMO_PROBE_IRRADIANCE
    const vec3 matrices = shIrradianceMatrices(n), series = shIrradianceSeries(n);
    for (int c = 0; c < 3; ++c) {
        values[6 * i + c] = matrices[c];
        values[6 * i + 3 + c] = series[c];
    }
#else
    float y[kShCount];
    shBasis(n, y);
    for (int k = 0; k < kShCount; ++k) values[kShCount * i + k] = y[k];
#endif
}
)";

class ShBasisGlsl : public test::RasterTest {
protected:
    void SetUp() override {
        RasterTest::SetUp();
        if (IsSkipped()) return;
        library_ = shaders();
        library_.add("shProbe.comp.glsl", kProbeShader);
        for (int i = 0; i < kNormals; ++i) {
            const glm::dvec3 d = envmap::fibonacciSphereDirection(i, kNormals);
            normals_.push_back(d);
            packed_.emplace_back(glm::vec3(d), 0.0f);
        }
    }

    // The probe compiled for `order`; `setUniforms` runs before the dispatch. Returns
    // valuesPerNormal floats per normal.
    template <typename SetUniforms>
    std::vector<float> probe(int order, bool irradiance, int valuesPerNormal,
                             const SetUniforms& setUniforms) {
        const gl::Program program = gl::Program::build(
            library_, "sh probe", {{gl::ShaderStage::Compute, "shProbe.comp.glsl"}},
            std::vector<gl::ShaderDefine>{{"LUMO_SH_ORDER", std::to_string(order)},
                                          {"LUMO_IBL", "1"},
                                          {"LUMO_PROBE_IRRADIANCE", irradiance ? "1" : "0"}});
        const gl::Buffer normals("sh probe normals", std::span<const glm::vec4>(packed_));
        const std::size_t bytes = sizeof(float) * std::size_t(valuesPerNormal) * kNormals;
        const gl::Buffer values("sh probe values", bytes, nullptr);
        normals.bindRange(GL_SHADER_STORAGE_BUFFER, 0);
        values.bindRange(GL_SHADER_STORAGE_BUFFER, 1);
        program.setUniform("uCount", kNormals);
        setUniforms(program);
        glUseProgram(program.id());
        glDispatchCompute((kNormals + 63) / 64, 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glUseProgram(0);
        const std::vector<std::byte> raw = values.read(0, bytes);
        std::vector<float> out(std::size_t(valuesPerNormal) * kNormals);
        std::memcpy(out.data(), raw.data(), bytes);
        EXPECT_TRUE(log().errors().empty()) << log().errorReport();
        return out;
    }

    gl::ShaderLibrary library_;
    std::vector<glm::dvec3> normals_;
    std::vector<glm::vec4> packed_;
};

TEST_F(ShBasisGlsl, EqualsTheCpuBasisAtEveryOrder) {
    const double rms = 0.5 / std::sqrt(std::numbers::pi);  // 1/sqrt(4 pi)
    for (int order = 0; order < envmap::kShMaxBands; ++order) {
        SCOPED_TRACE("order " + std::to_string(order));
        const int count = envmap::shCoefficientCount(order + 1);
        const std::vector<float> gpu = probe(order, false, count, [](const gl::Program&) {});
        double worst = 0;
        int worstIndex = 0;
        std::vector<double> cpu(static_cast<std::size_t>(count));
        for (int i = 0; i < kNormals; ++i) {
            envmap::evalShBasis(order + 1, normals_[std::size_t(i)], cpu.data());
            for (int k = 0; k < count; ++k) {
                const double c = cpu[std::size_t(k)];
                const double e = std::abs(double(gpu[std::size_t(count * i + k)]) - c) /
                                 std::max(std::abs(c), rms);
                if (e > worst) {
                    worst = e;
                    worstIndex = k;
                }
            }
        }
        std::printf("shBasis.glsl order %d: max relative error %.2e (coefficient %d)\n", order,
                    worst, worstIndex);
        EXPECT_LE(worst, 1e-5) << "coefficient " << worstIndex;
    }
}

TEST_F(ShBasisGlsl, SeriesAtOrderTwoEqualsTheMatrices) {
    const envmap::Environment sky(envmap::defaultSkyLatLong(128));
    const ImageLighting lighting(sky, {.specular = false});
    ASSERT_EQ(lighting.shOrder(), 2);
    ASSERT_EQ(lighting.irradianceShUniform().size(), 9u);
    const std::vector<float> gpu = probe(2, true, 6, [&](const gl::Program& p) {
        for (int c = 0; c < 3; ++c)
            p.setUniform("uIrradianceMatrices[" + std::to_string(c) + "]",
                         lighting.irradianceMatrices()[std::size_t(c)]);
        p.setUniform("uIrradianceSh", std::span<const glm::vec4>(lighting.irradianceShUniform()));
    });
    double worst = 0, cpuWorst = 0;
    for (int i = 0; i < kNormals; ++i) {
        const glm::vec3 n(normals_[std::size_t(i)]);
        const glm::vec3 cpu = envmap::evalIrradianceMatrices(lighting.irradianceMatrices(), n);
        for (int c = 0; c < 3; ++c) {
            const double matrices = gpu[std::size_t(6 * i + c)];
            const double series = gpu[std::size_t(6 * i + 3 + c)];
            worst = std::max(worst, std::abs(series - matrices) / std::abs(matrices));
            cpuWorst = std::max(cpuWorst, std::abs(matrices - cpu[c]) / std::abs(double(cpu[c])));
        }
    }
    std::printf("order 2: series vs matrices max relative %.2e, matrices vs CPU %.2e\n", worst,
                cpuWorst);
    EXPECT_LE(worst, 1e-5);
    EXPECT_LE(cpuWorst, 1e-5);  // the probe reads the same matrices as the CPU
}

}  // namespace
}  // namespace lumo::raster
