// Image-based lighting (ImageLighting.h, ibl.glsl) under lumo's default environment, the
// Preetham sky (sun 35 degrees up, turbidity 3; no corpus needed):
//  - the GL SH irradiance of a white sphere equals the CPU evaluation of the same 9
//    coefficients at the same normals (1e-3, RGBA32F target);
//  - against the path tracer's direct light from the same environment (the Must-show of issue 6)
//    and, for the record, the SH truncation against the brute-force cosine integral; with 9
//    coefficients (off by the truncation) and with bands l <= 6 (ImageLightingOptions::shOrder,
//    within 3%);
//  - the split-sum specular of a shiny sphere equals the CPU split sum (envmap::ggxPrefilter at
//    the exact roughness, envmap::dfgSampled) at each pixel's normal and view direction.
// docs/RASTER.md ("Image-based lighting") holds the numbers these tests print.
#include "lumo/raster/ImageLighting.h"

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "ImageLightingMeasure.h"
#include "lumo/core/Error.h"
#include "lumo/envmap/Convolution.h"
#include "lumo/envmap/EnvironmentSh.h"
#include "lumo/envmap/SkyMap.h"

namespace lumo::raster {
namespace {

using test::ImageLightingTest;

std::shared_ptr<const envmap::Environment> preethamSky() {
    static const auto sky =
        std::make_shared<const envmap::Environment>(envmap::defaultSkyLatLong(256));
    return sky;
}

TEST_F(ImageLightingTest, ShIrradianceOfAWhiteSphereEqualsTheCpuEvaluation) {
    const test::SphereIrradianceErrors e =
        measureSphereIrradiance("preetham sky", preethamSky(), 0);
    EXPECT_GT(e.pixels, 1000);
    EXPECT_LE(e.glVsCpuShMax, 1e-3);
}

// GL against the path tracer. The sun is a small, bright source whose clamped-cosine lobe the
// 9-coefficient series cannot follow: the CPU SH itself is 4.8% (mean relative) off the
// brute-force integral at these normals, while the path tracer matches that integral to its
// noise. So the 3% is out of reach of ANY 9-coefficient irradiance here, and the test
// asserts what was measured (docs/RASTER.md: GL vs path 0.0485, truncation 0.0477, path noise
// 0.0059 between two seeds) with a margin, and that the gap is the truncation.
TEST_F(ImageLightingTest, ShIrradianceOfAWhiteSphereMatchesThePathTracer) {
    const test::SphereIrradianceErrors e =
        measureSphereIrradiance("preetham sky", preethamSky(), 256);
    EXPECT_LE(e.pathVsPath, 0.01);
    EXPECT_LE(e.pathVsBruteForce, 0.01);
    EXPECT_NEAR(e.glVsPath, e.shVsBruteForce, 0.01);
    EXPECT_LE(e.glVsPath, 0.055);
}

// Bands l <= 6 (ImageLightingOptions::shOrder 6, 49 coefficients summed by shBasis.glsl) follow
// the sun's lobe where 9 coefficients cannot: GL equals the CPU evaluation of the same
// coefficients, the gap to the path tracer is the truncation at l = 6 plus the reference's
// noise, and it is within the 3%. Bands l <= 4 are printed for the record.
TEST_F(ImageLightingTest, ShIrradianceUpToBand6IsWithin3PercentOfThePathTracer) {
    for (const test::SphereIrradianceErrors& e :
         measureSphereIrradianceOrders("preetham sky", preethamSky(), 256, {4, 6})) {
        SCOPED_TRACE("order " + std::to_string(e.shOrder));
        EXPECT_LE(e.glVsCpuShMax, 1e-3);
        EXPECT_NEAR(e.glVsPath, e.shVsBruteForce, 0.01);
        if (e.shOrder == 6) {
            EXPECT_LE(e.glVsPath, 0.03);
        }
    }
}

// A sphere of specularColor 1, diffuseColor 0, shininess 1 (roughness r = 0.352 by ibl.glsl's
// rule) against the CPU split sum at each pixel's normal and view direction: GGX lobe integrals
// (envmap::ggxPrefilter) times dfgSampled's scale + bias. GL reads the chain's levels at
// roughness 1/3 and 2/3 (128-texel chain, faces 64 and 32), trilinear at lod 3r - 1 = 0.057:
//  - against the CPU maps of those two levels blended by the same weight, GL's upload, face
//    orientation, mip selection and DFG table are what is measured (a wrong face or level would
//    show as tens of percent: sky against ground, sun against sky);
//  - against the lobe at the exact roughness, the chain's interpolation in roughness.
TEST_F(ImageLightingTest, SpecularOfAShinySphereMatchesTheCpuSplitSum) {
    const auto sky = preethamSky();
    const scene::RenderScene scene = test::sphereUnderEnvironment(
        "diffuseColor 0 0 0 specularColor 1 1 1 shininess 1 ambientIntensity 0", sky);
    const ImageLighting lighting(*sky);
    ASSERT_EQ(lighting.prefilteredLevels(), 4);
    const image::Image gl = renderRaster(
        scene, kSize, kSize,
        {.ibl = ImageBasedLighting::IrradianceAndSpecular, .imageLighting = &lighting});
    renderShSphere(scene, lighting);  // the sphere's pixels and normals

    const double roughness = std::pow(2.0 / 130.0, 0.25);
    auto lobe = [&](double r, int size, int samples) {
        envmap::GgxOptions ggx;
        ggx.layout = envmap::MapLayout{envmap::Projection::Cube, envmap::CubeLayout::Faces};
        ggx.size = size;
        ggx.samples = samples;
        ggx.progress = false;
        return envmap::Environment(envmap::ggxPrefilter(*sky, r, ggx), ggx.layout);
    };
    // The chain's own sizes and sample counts (GgxOptions: 128 at level 1, doubled per level).
    const envmap::Environment level1 = lobe(1.0 / 3.0, 64, 128), level2 = lobe(2.0 / 3.0, 32, 256);
    const envmap::Environment exact = lobe(roughness, 64, 256);
    const float t = float(3.0 * roughness - 1.0);
    const ViewSetup view = makeViewSetup(scene.camera, kSize, kSize, sceneBounds(scene));
    std::vector<glm::vec3> sameLevels, exactRoughness;
    for (std::size_t k = 0; k < sphere_.size(); ++k) {
        const float x = float(sphere_[k] % kSize) + 0.5f, y = float(sphere_[k] / kSize) + 0.5f;
        const glm::vec3 ray = glm::normalize(
            view.worldFromCamera * glm::vec3((x - 0.5f * kSize) * view.unitsPerPixel,
                                             -(y - 0.5f * kSize) * view.unitsPerPixel, -1.0f));
        const glm::vec3 n = normals_[k];
        const glm::vec3 r = glm::reflect(ray, n);
        const glm::dvec2 dfg =
            envmap::dfgSampled(std::clamp(double(glm::dot(n, -ray)), 0.0, 1.0), roughness, 512);
        const float reflectance = float(dfg.x + dfg.y);  // specularColor 1
        sameLevels.push_back(((1.0f - t) * level1.radiance(r) + t * level2.radiance(r)) *
                             reflectance);
        exactRoughness.push_back(exact.radiance(r) * reflectance);
    }
    const std::vector<glm::vec3> specular = spherePixels(gl);
    const auto [levelsMean, levelsMax] = test::relativeErrors(specular, sameLevels);
    const auto [exactMean, exactMax] = test::relativeErrors(specular, exactRoughness);
    std::printf(
        "ibl specular, shininess 1, %zu px: GL vs CPU same levels mean %.2e max %.2e | vs exact "
        "roughness mean %.4f max %.4f\n",
        sphere_.size(), levelsMean, levelsMax, exactMean, exactMax);
    // Measured 1.0e-4 and 1.2e-3 (the DFG table's bilinear lookup and float filtering).
    EXPECT_LE(levelsMean, 1e-3);
    EXPECT_LE(levelsMax, 1e-2);
    // Measured 0.044: linear interpolation between lobes 1/3 apart in roughness.
    EXPECT_LE(exactMean, 0.06);
}

// --ibl sh reads the SH irradiance alone: ImageLightingOptions::specular = false builds no GGX
// chain or DFG table, and the irradiance is the same.
TEST_F(ImageLightingTest, IrradianceOnlyBuildsNoSpecularTextures) {
    const ImageLighting diffuse(*preethamSky(), {.specular = false});
    const ImageLighting both(*preethamSky(),
                             {.faceSize = 16, .ggxSamples = 8, .dfgSize = 8, .dfgSamples = 8});
    EXPECT_FALSE(diffuse.hasSpecular());
    EXPECT_TRUE(both.hasSpecular());
    EXPECT_EQ(both.prefilteredLevels(), 1);
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(diffuse.irradianceMatrices()[std::size_t(c)],
                  both.irradianceMatrices()[std::size_t(c)]);
}

TEST(ImageLighting, RejectsAChainFaceSizeThatIsNotAPowerOfTwo) {
    const envmap::Environment environment(image::Image(8, 4, 3));
    try {
        ImageLighting lighting(environment, {.faceSize = 48});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(),
                     "image-based lighting: faceSize must be a power of two >= 16, got 48");
    }
}

TEST(ImageLighting, RejectsAnShOrderOutsideTheStoredBands) {
    const envmap::Environment environment(image::Image(8, 4, 3));
    for (const int order : {-1, 9}) {
        try {
            ImageLighting lighting(environment, {.specular = false, .shOrder = order});
            FAIL() << "no error for " << order;
        } catch (const Error& e) {
            EXPECT_EQ(
                std::string(e.what()),
                "image-based lighting: shOrder must be in [0, 8], got " + std::to_string(order));
        }
    }
}

TEST(ImageLighting, CoefficientsOfAnOrderAreTheConvolvedProjection) {
    const envmap::Environment sky(envmap::defaultSkyLatLong(64));
    const ImageLighting lighting(sky, {.specular = false, .shOrder = 5});
    EXPECT_EQ(lighting.shOrder(), 5);
    const envmap::ShCoefficients expected =
        envmap::convolveClampedCosine(envmap::projectEnvironmentToSh(6, sky));
    ASSERT_EQ(lighting.irradianceSh().bands, 6);
    ASSERT_EQ(lighting.irradianceShUniform().size(), 36u);
    for (std::size_t i = 0; i < 36; ++i) {
        EXPECT_EQ(lighting.irradianceSh().c[i], expected.c[i]) << i;
        EXPECT_EQ(lighting.irradianceShUniform()[i], glm::vec4(expected.c[i], 0.0f)) << i;
    }
}

}  // namespace
}  // namespace lumo::raster
