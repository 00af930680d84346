// What the image-based lighting tests (ImageLighting_test.cpp, Raster_corpus_test.cpp) share:
// a white Lambertian unit sphere lit by an environment alone (no VRML lights: headlight FALSE),
// drawn by the rasteriser with the SH irradiance (ibl.glsl) and measured three ways over the
// pixels outside the one-pixel silhouette band:
//  - GL against the CPU evaluation of the same SH irradiance at the same normals (the ray
//    tracer's shading-normal AOV of the same tessellated sphere): the three matrices M at SH
//    order 2, envmap::evalSh of the coefficients E_lm at other orders; the implementation;
//  - the CPU SH against the brute-force cosine integral (envmap::IrradianceReference) at those
//    normals: the truncation at band l = order, which no implementation of (order + 1)^2
//    coefficients can remove;
//  - GL against lumo's path tracer (direct light only, maxBounces 0; a convex sphere occludes
//    nothing of its own hemisphere): the Must-show of issue 6. Two path renders with different
//    seeds give the path tracer's own noise on the same metric (pathVsPath, one render against
//    the other); the reference is their mean. The path tracer against the brute-force integral
//    shows that it computes the exact cosine integral.
// Errors are the mean over pixels and RGB of |a - b| / b.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "RasterTestSupport.h"
#include "lumo/envmap/EnvironmentSamples.h"
#include "lumo/envmap/IrradianceReference.h"
#include "lumo/raster/ImageLighting.h"
#include "lumo/trace/EmbreeScene.h"
#include "lumo/trace/Renderer.h"

namespace lumo::raster::test {

// The unit sphere at the origin seen from (0, 0, 3), 0.68 rad across in a 0.785 rad view.
inline scene::RenderScene sphereUnderEnvironment(
    const std::string& material, std::shared_ptr<const envmap::Environment> environment) {
    scene::RenderScene scene = sceneFromText(
        "#VRML V2.0 utf8\nNavigationInfo { headlight FALSE }\nViewpoint { position 0 0 3 }\n"
        "Shape { appearance Appearance { material Material { " +
        material + " } } geometry Sphere { radius 1 } }\n");
    scene.environment = std::move(environment);
    return scene;
}

struct SphereIrradianceErrors {
    int shOrder = 2;               // ImageLightingOptions::shOrder
    int pixels = 0;                // sphere pixels compared
    double glVsCpuSh = 0;          // mean relative
    double glVsCpuShMax = 0;       // max relative
    double shVsBruteForce = 0;     // mean relative
    double glVsPath = -1;          // mean relative; -1 when not traced
    double pathVsPath = -1;        // two seeds, mean relative: the path tracer's noise
    double pathVsBruteForce = -1;  // the mean of both seeds
};

// |a - b| / b over every element and channel: (mean, max).
inline std::pair<double, double> relativeErrors(const std::vector<glm::vec3>& a,
                                                const std::vector<glm::vec3>& b) {
    double sum = 0, largest = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double e = std::abs(double(a[i][c]) - double(b[i][c])) / double(b[i][c]);
            sum += e;
            largest = std::max(largest, e);
        }
    }
    return {a.empty() ? 0.0 : sum / (3.0 * double(a.size())), largest};
}

class ImageLightingTest : public RasterTest {
protected:
    static constexpr int kSize = 64;  // pixels, square image

    // The sphere's pixels (outside the silhouette band) of `image`.
    std::vector<glm::vec3> spherePixels(const image::Image& image) const {
        std::vector<glm::vec3> out;
        for (std::size_t i : sphere_) out.push_back(image.rgb(int(i % kSize), int(i / kSize)));
        return out;
    }

    // Renders the white sphere with the SH irradiance and fills normals_ and sphere_; returns
    // the GL radiance at the sphere pixels.
    std::vector<glm::vec3> renderShSphere(const scene::RenderScene& scene,
                                          const ImageLighting& lighting) {
        const image::Image gl =
            renderRaster(scene, kSize, kSize,
                         {.ibl = ImageBasedLighting::Irradiance, .imageLighting = &lighting});
        const std::vector<unsigned char> band = silhouetteBand(scene, kSize, kSize);
        const trace::EmbreeScene embree(scene, trace::EmbreeScene::Options{true});
        trace::RenderOptions options;
        options.width = options.height = kSize;
        options.jitter = false;
        options.aovs.normal = true;
        const image::Image normal = trace::renderImages(embree, options).normal;
        normals_.clear();
        sphere_.clear();
        for (std::size_t i = 0; i < band.size(); ++i) {
            const glm::vec3 n = normal.rgb(int(i % kSize), int(i / kSize));
            if (band[i] || glm::length(n) < 0.5f) continue;
            sphere_.push_back(i);
            normals_.push_back(glm::normalize(n));
        }
        return spherePixels(gl);
    }

    image::Image tracePath(const scene::RenderScene& scene, int samplesPerPixel,
                           std::uint64_t seed) const {
        const trace::EmbreeScene embree(scene, trace::EmbreeScene::Options{true});
        trace::RenderOptions options;
        options.width = options.height = kSize;
        options.mode = trace::RenderMode::Path;
        options.samplesPerPixel = samplesPerPixel;
        options.seed = seed;
        options.path.maxBounces = 0;
        return trace::render(embree, options);
    }

    // The three measurements for `environment` at each SH order of `orders`, against one
    // brute-force and one path reference; pathSamples = 0 skips the path tracer.
    std::vector<SphereIrradianceErrors> measureSphereIrradianceOrders(
        const std::string& name, std::shared_ptr<const envmap::Environment> environment,
        int pathSamples, const std::vector<int>& orders) {
        const scene::RenderScene scene =
            sphereUnderEnvironment("diffuseColor 1 1 1 ambientIntensity 0", environment);
        std::vector<glm::vec3> exact, path;
        double pathVsPath = -1, pathVsBruteForce = -1;
        std::vector<SphereIrradianceErrors> out;
        for (const int order : orders) {
            // The specular chain is not read here (--ibl sh): none is built.
            const ImageLighting lighting(*environment, {.specular = false, .shOrder = order});
            const std::vector<glm::vec3> gl = renderShSphere(scene, lighting);
            if (exact.empty()) {  // the sphere's pixels are the same at every order
                const envmap::IrradianceReference reference(
                    environment->texelCount(), envmap::environmentSamples(*environment));
                for (const glm::vec3& e : reference.irradiance(normals_))
                    exact.push_back(e / float(std::numbers::pi));
                if (pathSamples > 0) {
                    const std::vector<glm::vec3> first =
                        spherePixels(tracePath(scene, pathSamples, 1));
                    const std::vector<glm::vec3> second =
                        spherePixels(tracePath(scene, pathSamples, 2));
                    for (std::size_t i = 0; i < first.size(); ++i)  // both renders: 2 x spp
                        path.push_back(0.5f * (first[i] + second[i]));
                    pathVsPath = relativeErrors(second, first).first;
                    pathVsBruteForce = relativeErrors(path, exact).first;
                }
            }
            std::vector<glm::vec3> cpuSh;
            for (const glm::vec3& n : normals_) {
                const glm::vec3 e =
                    order == 2 ? envmap::evalIrradianceMatrices(lighting.irradianceMatrices(), n)
                               : envmap::evalSh(lighting.irradianceSh(), n);
                cpuSh.push_back(glm::max(e, glm::vec3(0.0f)) / float(std::numbers::pi));
            }

            SphereIrradianceErrors e;
            e.shOrder = order;
            e.pixels = int(sphere_.size());
            std::tie(e.glVsCpuSh, e.glVsCpuShMax) = relativeErrors(gl, cpuSh);
            e.shVsBruteForce = relativeErrors(cpuSh, exact).first;
            if (pathSamples > 0) {
                e.glVsPath = relativeErrors(gl, path).first;
                e.pathVsPath = pathVsPath;
                e.pathVsBruteForce = pathVsBruteForce;
            }
            std::printf(
                "ibl %-26s l <= %d, %d px: GL vs CPU SH mean %.2e max %.2e | CPU SH vs brute "
                "force %.4f | GL vs path %.4f (path vs path %.4f, path vs brute force %.4f, 2 x "
                "%d spp)\n",
                name.c_str(), order, e.pixels, e.glVsCpuSh, e.glVsCpuShMax, e.shVsBruteForce,
                e.glVsPath, e.pathVsPath, e.pathVsBruteForce, pathSamples);
            out.push_back(e);
        }
        return out;
    }

    SphereIrradianceErrors measureSphereIrradiance(
        const std::string& name, std::shared_ptr<const envmap::Environment> environment,
        int pathSamples, int shOrder = 2) {
        return measureSphereIrradianceOrders(name, std::move(environment), pathSamples, {shOrder})
            .front();
    }

    std::vector<glm::vec3> normals_;   // unit shading normals of the sphere pixels
    std::vector<std::size_t> sphere_;  // pixel indices (row-major, top row first)
};

}  // namespace lumo::raster::test
