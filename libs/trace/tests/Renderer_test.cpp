// The image loop: bit-exact results whatever the thread count and tile size, argument checks.
// The sample numbers are tested in CounterRandom_test.cpp.
#include "lumo/trace/Renderer.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "lumo/core/Error.h"
#include "lumo/envmap/Environment.h"

namespace lumo::trace {
namespace {

// Spheres, a box and a cylinder under a point and a directional light, with a mirror and a
// transparent sphere, so every sample does real work.
scene::RenderScene busyScene() {
    scene::RenderScene rs;
    scene::Material red;
    red.diffuseColor = {0.9f, 0.2f, 0.1f};
    red.specularColor = glm::vec3(0.5f);
    scene::Material mirror;
    mirror.reflectivity = 0.5f;
    scene::Material glass;
    glass.transparency = 0.7f;
    glass.indexOfRefraction = 1.5f;
    rs.materials = {scene::Material{}, red, mirror, glass};
    scene::Solid sphere;
    sphere.kind = scene::SolidKind::Sphere;
    scene::Solid box;
    box.kind = scene::SolidKind::Box;
    box.boxSize = {8, 0.5f, 8};
    scene::Solid cylinder;
    cylinder.kind = scene::SolidKind::Cylinder;
    cylinder.radius = 0.5f;
    rs.solids = {sphere, box, cylinder};
    auto add = [&](int solid, int material, glm::vec3 at) {
        scene::Shape s;
        s.solid = solid;
        s.material = material;
        s.worldFromObject = glm::translate(glm::mat4(1.0f), at);
        s.lights = {0, 1};
        rs.shapes.push_back(s);
    };
    add(0, 1, {-1.2f, 0, 0});
    add(0, 2, {1.2f, 0, 0});
    add(0, 3, {0, 0.3f, 1.5f});
    add(1, 0, {0, -1.25f, 0});
    add(2, 1, {0, 0, -2});
    scene::Light point;
    point.type = scene::LightType::Point;
    point.position = {2, 4, 3};
    scene::Light sun;
    sun.direction = glm::normalize(glm::vec3(-1, -2, -1));
    sun.intensity = 0.5f;
    rs.lights = {point, sun};
    rs.background.skyColor = {{0.1f, 0.2f, 0.4f}, {0.8f, 0.8f, 0.9f}};
    rs.background.skyAngle = {1.6f};
    rs.camera.position = {0, 1, 7};
    return rs;
}

TEST(TraceRenderer, IdenticalImagesForOneAndTwoThreadsAndAnyTileSize) {
    const scene::RenderScene rs = busyScene();
    const EmbreeScene scene(rs);
    RenderOptions options;
    options.width = 48;
    options.height = 32;
    options.samplesPerAxis = 2;
    options.filter = PixelFilter::Tent;
    options.seed = 7;
    options.tileSize = 8;
    options.threads = 1;
    const image::Image one = render(scene, options);
    options.threads = 2;
    const image::Image two = render(scene, options);
    options.tileSize = 5;
    const image::Image otherTiles = render(scene, options);
    ASSERT_EQ(one.valueCount(), two.valueCount());
    // Bit-exact: memcmp, no tolerance. (Another tile size regroups the camera rays' packets,
    // which could only matter for a ray through an exact tie of two surfaces, EmbreeScene.h;
    // the jittered rays of this scene meet none.)
    EXPECT_EQ(std::memcmp(one.data(), two.data(), one.valueCount() * sizeof(float)), 0);
    EXPECT_EQ(std::memcmp(one.data(), otherTiles.data(), one.valueCount() * sizeof(float)), 0);
    // And the picture is not trivial: several distinct values.
    std::set<float> values(one.values().begin(), one.values().end());
    EXPECT_GT(values.size(), 100u);
    // Another seed moves the jittered samples.
    options.seed = 8;
    const image::Image reseeded = render(scene, options);
    EXPECT_NE(std::memcmp(one.data(), reseeded.data(), one.valueCount() * sizeof(float)), 0);
}

// Path, ambient-occlusion and shadow modes and the AOVs are as deterministic as Whitted mode,
// with either sampler, and the samplers draw different numbers.
TEST(TraceRenderer, EveryModeAndAovIsIdenticalForOneAndTwoThreads) {
    scene::RenderScene rs = busyScene();
    image::Image sky(16, 8, 3);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) sky.setRgb(x, y, glm::vec3(0.1f * x, 0.2f, 0.05f * y));
    rs.environment = std::make_shared<const envmap::Environment>(std::move(sky));
    const EmbreeScene scene(rs);
    std::vector<std::vector<float>> pathImages;  // the values of each sampler's path image
    for (const auto& [mode, sampler] :
         {std::pair{RenderMode::Path, Sampler::Sobol},
          std::pair{RenderMode::Path, Sampler::Independent},
          std::pair{RenderMode::AmbientOcclusion, Sampler::Sobol},
          std::pair{RenderMode::AmbientOcclusion, Sampler::Independent},
          std::pair{RenderMode::Shadow, Sampler::Sobol}}) {
        RenderOptions options;
        options.width = 24;
        options.height = 16;
        options.samplesPerPixel = 3;
        options.mode = mode;
        options.sampler = sampler;
        options.aovs = {true, true, true};
        options.tileSize = 8;
        options.threads = 1;
        const RenderResult one = renderImages(scene, options);
        options.threads = 2;
        options.tileSize = 5;
        const RenderResult two = renderImages(scene, options);
        for (const auto& [a, b] :
             {std::pair{&one.image, &two.image}, std::pair{&one.depth, &two.depth},
              std::pair{&one.normal, &two.normal}, std::pair{&one.albedo, &two.albedo}}) {
            ASSERT_EQ(a->valueCount(), b->valueCount());
            EXPECT_EQ(std::memcmp(a->data(), b->data(), a->valueCount() * sizeof(float)), 0)
                << "mode " << static_cast<int>(mode) << " sampler " << static_cast<int>(sampler);
        }
        std::set<float> values(one.image.values().begin(), one.image.values().end());
        // Path: many values; ao and shadow: the fractions k / 3 of 3 binary samples.
        EXPECT_GT(values.size(), mode == RenderMode::Path ? 20u : 2u);
        if (mode == RenderMode::Path)
            pathImages.emplace_back(one.image.values().begin(), one.image.values().end());
    }
    ASSERT_EQ(pathImages.size(), 2u);
    EXPECT_NE(pathImages[0], pathImages[1]);
}

TEST(TraceRenderer, EmptySceneIsTheBackgroundEverywhere) {
    scene::RenderScene rs;
    rs.background.skyColor = {{0.25f, 0.5f, 1.0f}};
    const EmbreeScene scene(rs);
    RenderOptions options;
    options.width = 5;
    options.height = 3;
    const image::Image image = render(scene, options);
    ASSERT_EQ(image.channels(), 3);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 5; ++x) EXPECT_EQ(image.rgb(x, y), glm::vec3(0.25f, 0.5f, 1.0f));
    }
}

TEST(TraceRenderer, RejectsNonPositiveSizes) {
    scene::RenderScene rs;
    const EmbreeScene scene(rs);
    RenderOptions options;
    options.width = 0;
    try {
        render(scene, options);
        FAIL() << "expected lumo::Error";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "trace: image size must be positive, got 0 x 480");
    }
}

// A UV sphere of radius r with exact vertex normals, every triangle wound counter-clockwise seen
// from outside.
scene::TriangleMesh uvSphere(float r, int slices, int stacks) {
    scene::TriangleMesh m;
    for (int i = 0; i <= stacks; ++i) {
        const double theta = 3.141592653589793 * i / stacks;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2 * 3.141592653589793 * j / slices;
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi));
            m.positions.push_back(r * n);
            m.normals.push_back(n);
            m.texCoords.emplace_back(0, 0);
        }
    }
    const auto index = [&](int i, int j) { return static_cast<unsigned>(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            for (glm::uvec3 t : {glm::uvec3(index(i, j), index(i + 1, j), index(i + 1, j + 1)),
                                 glm::uvec3(index(i, j), index(i + 1, j + 1), index(i, j + 1))}) {
                const glm::vec3 a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
                if (glm::length(glm::cross(b - a, c - a)) == 0) continue;  // at a pole
                if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0) std::swap(t.y, t.z);
                m.triangles.push_back(t);
            }
        }
    }
    return m;
}

TEST(TraceRenderer, AnalyticSphereAgreesWithAFineTessellation) {
    // Two independent answers: the exact quadric and a 512 x 256 UV sphere. Inside the
    // silhouette the mesh is off by its sagitta r (1 - cos(pi / 256)) = 1.5e-4 and interpolated
    // normals by ~1e-4 rad, so colours of order 1 agree to 2e-3.
    scene::RenderScene rs;
    scene::Material shiny;
    shiny.diffuseColor = {0.7f, 0.5f, 0.3f};
    shiny.specularColor = glm::vec3(0.4f);
    rs.materials.push_back(shiny);
    scene::Solid sphere;
    sphere.kind = scene::SolidKind::Sphere;
    sphere.radius = 2;
    rs.solids.push_back(sphere);
    rs.meshes.push_back(uvSphere(2, 512, 256));
    scene::Shape s;
    s.solid = 0;
    s.mesh = 0;
    s.material = 1;
    s.lights = {0, 1};
    rs.shapes.push_back(s);
    scene::Light sun;
    sun.direction = glm::normalize(glm::vec3(-1, -1, -1));
    scene::Light point;
    point.type = scene::LightType::Point;
    point.position = {-3, 2, 6};
    point.intensity = 0.5f;
    rs.lights = {sun, point};
    RenderOptions options;
    options.width = options.height = 64;
    options.jitter = false;
    const EmbreeScene analytic(rs);
    const EmbreeScene tessellated(rs, EmbreeScene::Options{true});
    const image::Image a = render(analytic, options);
    const image::Image b = render(tessellated, options);
    // The sphere's image radius: tan(asin(0.2)) / tan(pi / 8) * 32 = 15.8 pixels; stay 3 inside.
    int compared = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            if ((x + 0.5 - 32) * (x + 0.5 - 32) + (y + 0.5 - 32) * (y + 0.5 - 32) > 12.5 * 12.5)
                continue;
            ++compared;
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(a.at(x, y, c), b.at(x, y, c), 2e-3) << x << "," << y << " " << c;
            }
        }
    }
    EXPECT_GT(compared, 400);
    // And the corners are background in both.
    EXPECT_EQ(a.rgb(0, 0), b.rgb(0, 0));
}

}  // namespace
}  // namespace lumo::trace
