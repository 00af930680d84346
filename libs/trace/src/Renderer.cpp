#include "lumo/trace/Renderer.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "lumo/core/Error.h"
#include "lumo/core/Progress.h"
#include "lumo/trace/SurfaceShading.h"

namespace lumo::trace {
namespace {

// Camera rays per batch query (EmbreeScene::intersect over a span): a few packets.
constexpr int kBatch = 256;

struct AovSample {
    glm::dvec3 depth{0.0}, normal{0.0}, albedo{0.0};
};

AovSample aovSample(const EmbreeScene& scene, const Camera& camera, const CameraRay& ray,
                    const std::optional<TraceHit>& hit) {
    AovSample s;
    if (!hit) return s;
    const scene::RenderScene& rs = scene.renderScene();
    s.depth = glm::dvec3(hit->t * glm::length(ray.ray.direction));
    const SurfaceFrame frame = surfaceFrame(ray.ray.direction, *hit);
    s.normal = frame.normal;
    const scene::Material material = hitMaterial(rs, *hit);
    const SurfaceColour colour = surfaceColour(rs, *hit, material, frame, eyeSpace(camera));
    s.albedo = material.lit ? diffuseAlbedo(material, colour) : colour.colour;
    return s;
}

int samplesPerPixel(const RenderOptions& options) {
    return options.samplesPerPixel > 0 ? options.samplesPerPixel
                                       : options.samplesPerAxis * options.samplesPerAxis;
}

// The n of the n x n strata grid.
int strataPerAxis(const RenderOptions& options) {
    if (options.samplesPerPixel <= 0) return options.samplesPerAxis;
    const int n = static_cast<int>(std::lround(std::sqrt(double(options.samplesPerPixel))));
    return n * n == options.samplesPerPixel ? n : 1;
}

void checkOptions(const EmbreeScene& scene, const RenderOptions& options) {
    if (options.width <= 0 || options.height <= 0) {
        throw Error("trace: image size must be positive, got " + std::to_string(options.width) +
                    " x " + std::to_string(options.height));
    }
    if (options.samplesPerAxis <= 0) {
        throw Error("trace: samples per axis must be positive, got " +
                    std::to_string(options.samplesPerAxis));
    }
    if (options.samplesPerPixel < 0) {
        throw Error("trace: samples per pixel must be positive, got " +
                    std::to_string(options.samplesPerPixel));
    }
    if (options.tileSize <= 0) {
        throw Error("trace: tile size must be positive, got " + std::to_string(options.tileSize));
    }
    if (options.path.maxBounces < 0) {
        throw Error("trace: max bounces must be >= 0, got " +
                    std::to_string(options.path.maxBounces));
    }
    checkVisibilityOptions(scene.renderScene(), options.visibility);
}

}  // namespace

RenderResult renderImages(const EmbreeScene& scene, const RenderOptions& options) {
    checkOptions(scene, options);
    const Camera camera(scene.renderScene().camera, options.width, options.height, options.camera);
    std::optional<WhittedIntegrator> whitted;
    std::optional<PathIntegrator> path;
    if (options.mode == RenderMode::Whitted) whitted.emplace(scene, camera, options.whitted);
    if (options.mode == RenderMode::Path) path.emplace(scene, camera, options.path);

    RenderResult result;
    result.image = image::Image(options.width, options.height, 3);
    auto aovImage = [&](bool wanted) {
        return wanted ? image::Image(options.width, options.height, 3) : image::Image();
    };
    result.depth = aovImage(options.aovs.depth);
    result.normal = aovImage(options.aovs.normal);
    result.albedo = aovImage(options.aovs.albedo);
    const int tilesX = (options.width + options.tileSize - 1) / options.tileSize;
    const int tilesY = (options.height + options.tileSize - 1) / options.tileSize;
    result.tilesTotal = tilesX * tilesY;
    const int samples = samplesPerPixel(options);
    const int strata = strataPerAxis(options);
    std::atomic<int> tilesDone{0};
    std::optional<Progress> progress;
    if (options.progress) progress.emplace("trace", static_cast<std::uint64_t>(result.tilesTotal));

    auto sampleRadiance = [&](const CameraRay& ray, const std::optional<TraceHit>& hit,
                              const SampleRandom& random) -> glm::dvec3 {
        switch (options.mode) {
            case RenderMode::Whitted:
                return glm::dvec3(whitted->radiance(ray, hit));
            case RenderMode::Path:
                return path->radiance(ray, hit, random);
            case RenderMode::AmbientOcclusion:
                return glm::dvec3(ambientOcclusion(scene, ray, hit, options.visibility, random));
            case RenderMode::Shadow:
                return glm::dvec3(shadowVisibility(scene, ray, hit, options.visibility));
        }
        return glm::dvec3(0.0);
    };

    auto renderTile = [&](int tile) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) return;
        const int x0 = (tile % tilesX) * options.tileSize, y0 = (tile / tilesX) * options.tileSize;
        const int x1 = std::min(x0 + options.tileSize, options.width);
        const int y1 = std::min(y0 + options.tileSize, options.height);
        // A row's samples in pixel then sample order, k = (x - x0) * samples + s, their camera
        // rays' first hits found by batch queries of up to kBatch rays (coherent neighbours share
        // Embree packets); each pixel still sums its samples in order on this thread.
        const int rowSamples = (x1 - x0) * samples;
        const int batch = std::min(rowSamples, kBatch);
        std::vector<CameraRay> rays(static_cast<std::size_t>(batch));
        std::vector<std::optional<TraceHit>> hits(static_cast<std::size_t>(batch));
        auto sampleRandom = [&](int x, int y, int s) {
            const auto pixel = static_cast<std::uint64_t>(y) * options.width + x;
            return SampleRandom{options.seed, pixel, static_cast<std::uint32_t>(s),
                                options.sampler};
        };
        for (int y = y0; y < y1; ++y) {
            glm::dvec3 sum(0.0);
            AovSample aovSum;
            for (int begin = 0; begin < rowSamples; begin += batch) {
                const int count = std::min(batch, rowSamples - begin);
                for (int k = begin; k < begin + count; ++k) {
                    const int x = x0 + k / samples, s = k % samples;
                    const SampleRandom random = sampleRandom(x, y, s);
                    const glm::dvec2 u = options.jitter ? random.pair(0) : glm::dvec2(0.5);
                    const int stratum = strata > 1 ? s : 0;
                    rays[static_cast<std::size_t>(k - begin)] =
                        camera.generateRay(pixelSample(x, y, stratum, strata, u, options.filter));
                }
                const auto n = static_cast<std::size_t>(count);
                scene.intersect(std::span(rays.data(), n), std::span(hits.data(), n),
                                TexCoords::WhereTextured);
                for (int k = begin; k < begin + count; ++k) {
                    const int x = x0 + k / samples, s = k % samples;
                    const CameraRay& ray = rays[static_cast<std::size_t>(k - begin)];
                    const std::optional<TraceHit>& hit = hits[static_cast<std::size_t>(k - begin)];
                    sum += sampleRadiance(ray, hit, sampleRandom(x, y, s));
                    if (options.aovs.any()) {
                        const AovSample a = aovSample(scene, camera, ray, hit);
                        aovSum.depth += a.depth;
                        aovSum.normal += a.normal;
                        aovSum.albedo += a.albedo;
                    }
                    if (s + 1 < samples) continue;
                    const double scale = 1.0 / samples;
                    result.image.setRgb(x, y, glm::vec3(sum * scale));
                    if (options.aovs.depth)
                        result.depth.setRgb(x, y, glm::vec3(aovSum.depth * scale));
                    if (options.aovs.normal)
                        result.normal.setRgb(x, y, glm::vec3(aovSum.normal * scale));
                    if (options.aovs.albedo)
                        result.albedo.setRgb(x, y, glm::vec3(aovSum.albedo * scale));
                    sum = glm::dvec3(0.0);
                    aovSum = AovSample{};
                }
            }
        }
        tilesDone.fetch_add(1);
        if (progress) progress->advance();
    };
    const int threads = options.threads > 0 ? options.threads : tbb::task_arena::automatic;
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, result.tilesTotal, 1),
                          [&](const tbb::blocked_range<int>& r) {
                              for (int t = r.begin(); t != r.end(); ++t) renderTile(t);
                          });
    });
    if (progress) progress->finish();
    result.tilesDone = tilesDone.load();
    return result;
}

image::Image render(const EmbreeScene& scene, const RenderOptions& options) {
    return renderImages(scene, options).image;
}

}  // namespace lumo::trace
