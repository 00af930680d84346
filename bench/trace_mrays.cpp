// Mrays/s of the ray tracer's queries on one thread (= per core): primary rays (closest hit,
// EmbreeScene::intersect) through every pixel of a 512 x 512 view, and shadow rays
// (EmbreeScene::occluded) from each primary hit toward a light, on two scenes: a grid of exact
// analytic primitives (spheres, boxes, cylinders, cones as Embree user geometry) and a corpus
// mesh (by default cubes_mesh_large.wrl, the corpus's largest). Best of 3 runs.
//   trace_mrays [SCENE.wrl] [--packet-width 4|8|16]   (default scene: $LUMO_CORPUS or
//   ../shared/corpus, vrml/...; default width: the widest the CPU runs natively)
// Prints per scene: Mrays/s by the thread's CPU time (CLOCK_THREAD_CPUTIME_ID: what one core does
// while it runs this thread, so other processes on a shared machine change it little) and by
// wall-clock time, for the batch queries (packets, the renderers' primary rays; texture
// coordinates everywhere, as the scalar query) and, on a line of their own, the scalar queries
// one ray at a time. Only the query loops are timed (rays are made first, in scanline order).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <time.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lumo/scene/SceneBuilder.h"
#include "lumo/scene/SceneGraph.h"
#include "lumo/trace/Camera.h"
#include "lumo/trace/EmbreeScene.h"

namespace {

using namespace lumo;

constexpr int kSize = 512;

double threadSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// One timed interval: wall and thread CPU seconds.
struct Clock {
    std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
    double cpu = threadSeconds();
};

struct Rate {
    double cpu = 0, wall = 0;  // Mrays/s
};

Rate rate(std::size_t rays, const Clock& a, const Clock& b) {
    return {double(rays) / (b.cpu - a.cpu) / 1e6,
            double(rays) / std::chrono::duration<double>(b.wall - a.wall).count() / 1e6};
}

Rate best(Rate a, Rate b) {
    return {std::max(a.cpu, b.cpu), std::max(a.wall, b.wall)};
}

scene::RenderScene analyticScene() {
    scene::RenderScene rs;
    const scene::SolidKind kinds[] = {scene::SolidKind::Sphere, scene::SolidKind::Box,
                                      scene::SolidKind::Cylinder, scene::SolidKind::Cone};
    for (scene::SolidKind kind : kinds) {
        scene::Solid s;
        s.kind = kind;
        s.radius = 0.4f;
        s.height = 0.8f;
        s.boxSize = glm::vec3(0.7f);
        rs.solids.push_back(s);
    }
    for (int i = 0; i < 16; ++i) {
        for (int j = 0; j < 16; ++j) {
            scene::Shape shape;
            shape.solid = (i + j) % 4;
            shape.worldFromObject =
                glm::translate(glm::mat4(1.0f), {i - 7.5f, j - 7.5f, -float((i * 7 + j) % 5)});
            rs.shapes.push_back(shape);
        }
    }
    rs.camera.position = {0, 0, 12};
    return rs;
}

struct Timing {
    Rate primary, shadow;
    double hitFraction = 0;
};

struct Timings {
    Timing batch, scalar;
};

// The shadow ray from a primary hit toward the light.
trace::RaySegment shadowRay(const trace::TraceHit& hit, glm::dvec3 light) {
    const glm::dvec3 p = hit.position + 1e-4 * hit.geometricNormal;
    return {{p, glm::normalize(light - p)}, 0.0, glm::length(light - p)};
}

Timings measure(const scene::RenderScene& rs, int packetWidth) {
    trace::EmbreeScene::Options options;
    options.packetWidth = packetWidth;
    const trace::EmbreeScene scene(rs, options);
    const trace::Camera camera(rs.camera, kSize, kSize);
    std::vector<trace::CameraRay> rays;
    rays.reserve(kSize * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) rays.push_back(camera.generateRay({x + 0.5, y + 0.5}));
    const glm::dvec3 light = camera.position() + glm::dvec3(3, 5, 0);
    Timings result;
    for (int run = 0; run < 3; ++run) {
        // Sized (and so touched) before the clock starts: the timed loops do the queries and
        // store their results, not grow vectors or fault in pages.
        std::vector<trace::RaySegment> shadows(rays.size());
        std::vector<std::optional<trace::TraceHit>> hits(rays.size());
        std::vector<std::uint8_t> blockedBatch(rays.size());
        {
            const Clock t0;
            scene.intersect(rays, hits);
            std::size_t count = 0;
            for (const std::optional<trace::TraceHit>& hit : hits)
                if (hit) shadows[count++] = shadowRay(*hit, light);
            const Clock t1;
            const std::span<const trace::RaySegment> cast(shadows.data(), count);
            scene.occluded(cast, std::span(blockedBatch.data(), count));
            const Clock t2;
            result.batch.primary = best(result.batch.primary, rate(rays.size(), t0, t1));
            result.batch.shadow = best(result.batch.shadow, rate(count, t1, t2));
            result.batch.hitFraction = double(count) / double(rays.size());
        }
        const Clock t0;
        std::size_t count = 0;
        for (const trace::CameraRay& r : rays) {
            const std::optional<trace::TraceHit> hit = scene.intersect(r.ray, r.tMin, r.tMax);
            if (hit) shadows[count++] = shadowRay(*hit, light);
        }
        const Clock t1;
        std::size_t blocked = 0;
        for (std::size_t i = 0; i < count; ++i)
            blocked += scene.occluded(shadows[i].ray, shadows[i].tMin, shadows[i].tMax);
        const Clock t2;
        result.scalar.primary = best(result.scalar.primary, rate(rays.size(), t0, t1));
        result.scalar.shadow = best(result.scalar.shadow, rate(count, t1, t2));
        result.scalar.hitFraction = double(count) / double(rays.size());
        if (blocked > count) std::abort();  // keeps the loop from being optimised away
    }
    return result;
}

void reportLine(const char* name, std::size_t triangles, const Timing& t) {
    std::printf(
        "%-24s %6zu tris  hits %5.1f%%  Mrays/s per CPU second (wall): primary %6.2f "
        "(%6.2f)  shadow %6.2f (%6.2f)\n",
        name, triangles, 100 * t.hitFraction, t.primary.cpu, t.primary.wall, t.shadow.cpu,
        t.shadow.wall);
}

void report(const char* name, std::size_t triangles, const Timings& t) {
    reportLine(name, triangles, t.batch);
    reportLine("  scalar (1 ray a query)", triangles, t.scalar);
}

}  // namespace

int main(int argc, char** argv) {
    const char* corpusEnv = std::getenv("LUMO_CORPUS");
    const std::filesystem::path corpus = corpusEnv ? corpusEnv : "../shared/corpus";
    std::filesystem::path meshFile =
        corpus / "vrml/castle-engine-demo-models/lights_materials/cubes_mesh_large.wrl";
    int packetWidth = 0;  // EmbreeScene's choice: the widest native
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--packet-width" && i + 1 < argc) {
            packetWidth = std::atoi(argv[++i]);
            if (packetWidth != 4 && packetWidth != 8 && packetWidth != 16) {
                std::fprintf(stderr, "trace_mrays: --packet-width takes 4, 8 or 16\n");
                return 2;
            }
        } else {
            meshFile = arg;
        }
    }
    trace::EmbreeScene::Options probe;
    probe.packetWidth = packetWidth;
    std::printf(
        "trace_mrays: one thread, %dx%d primary rays, one shadow ray per hit, best of 3; batch "
        "queries in packets of %d, then scalar ones\n",
        kSize, kSize, trace::EmbreeScene(scene::RenderScene{}, probe).packetWidth());
    report("analytic (256 quadrics)", 0, measure(analyticScene(), packetWidth));
    if (!std::filesystem::exists(meshFile)) {
        std::fprintf(stderr, "trace_mrays: %s not found; mesh scene skipped\n",
                     meshFile.string().c_str());
        return 0;
    }
    const scene::LoadedSceneGraph loaded = scene::loadSceneGraph(meshFile);
    std::vector<scene::Diagnostic> diagnostics;
    const scene::RenderScene rs =
        scene::buildRenderScene(loaded.graph, scene::SceneBuildOptions{}, diagnostics);
    report(meshFile.filename().string().c_str(), rs.statistics().triangles,
           measure(rs, packetWidth));
    return 0;
}
