// RGBE (.hdr) decode throughput: lumo against stb_image and OpenImageIO on the same file, in one
// run. Each reads the file from the page cache and decodes to 32-bit float RGB.
//   bench_rgbe_decode FILE.hdr [google-benchmark flags]
// Counters: MB/s of file bytes decoded.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <stb/stb_image.h>

#include "lumo/image/ImageIO.h"

#ifdef LUMO_HAVE_OIIO
#include <OpenImageIO/imageio.h>
#endif

namespace {

std::string gFile;

void setThroughput(benchmark::State& state) {
    const double bytes = static_cast<double>(std::filesystem::file_size(gFile));
    state.counters["MB/s"] =
        benchmark::Counter(bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void lumoDecode(benchmark::State& state) {
    for (auto _ : state) {
        lumo::image::Image image = lumo::image::readImage(gFile);
        benchmark::DoNotOptimize(image.data());
    }
    setThroughput(state);
}

void stbDecode(benchmark::State& state) {
    for (auto _ : state) {
        int w = 0, h = 0, n = 0;
        float* pixels = stbi_loadf(gFile.c_str(), &w, &h, &n, 3);
        if (!pixels) {
            state.SkipWithError("stb_image failed");
            return;
        }
        benchmark::DoNotOptimize(pixels);
        stbi_image_free(pixels);
    }
    setThroughput(state);
}

#ifdef LUMO_HAVE_OIIO
void oiioDecode(benchmark::State& state) {
    OIIO::attribute("threads", 1);
    for (auto _ : state) {
        auto input = OIIO::ImageInput::open(gFile);
        if (!input) {
            state.SkipWithError("OpenImageIO failed");
            return;
        }
        const OIIO::ImageSpec& spec = input->spec();
        std::unique_ptr<float[]> pixels(
            new float[static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels]);
        input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.get());
        benchmark::DoNotOptimize(pixels.get());
        input->close();
    }
    setThroughput(state);
}
#endif

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_rgbe_decode FILE.hdr [benchmark flags]\n");
        return 2;
    }
    gFile = argv[1];
    benchmark::RegisterBenchmark("rgbe_decode/lumo", lumoDecode)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("rgbe_decode/stb_image", stbDecode)->Unit(benchmark::kMillisecond);
#ifdef LUMO_HAVE_OIIO
    benchmark::RegisterBenchmark("rgbe_decode/openimageio", oiioDecode)
        ->Unit(benchmark::kMillisecond);
#endif
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
