// `lumo hdr lights` end to end: the three output formats, the map, the ambient cube and errors
// (exit codes, exact messages, no map left behind).
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "LumoProcess.h"
#include "TestSupport.h"
#include "lumo/image/ImageIO.h"
#include "lumo/image/TestPatterns.h"

namespace lumo {
namespace {

using testing::HasSubstr;
using testing::StartsWith;

using test::CliRun;
using test::lumo;
using test::quoted;

int countOf(const std::string& text, const std::string& word) {
    int n = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
        ++n;
    return n;
}

class HdrLights : public testing::Test {
protected:
    void SetUp() override { image::writeImage(dir / "sky.hdr", image::makeSkyPanorama(64, 32)); }
    std::string sky() const { return quoted(dir / "sky.hdr"); }
    test::ScratchDir dir;
};

TEST_F(HdrLights, MedianCutWritesTextLinesAndTheMap) {
    const CliRun run =
        lumo(dir, "hdr lights " + sky() + " --count 8 --map " + quoted(dir / "map.png"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_THAT(run.out, StartsWith("# direction x y z"));
    EXPECT_EQ(countOf(run.out, "\n"), 9);
    const image::Image map = image::readImage(dir / "map.png");
    EXPECT_EQ(map.width(), 64);
    EXPECT_EQ(map.height(), 32);
}

TEST_F(HdrLights, ClusterWritesVrmlNodes) {
    const CliRun run =
        lumo(dir, "hdr lights " + sky() + " --method cluster --count 5 --format vrml");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_THAT(run.out, StartsWith("#VRML V2.0 utf8\n"));
    EXPECT_EQ(countOf(run.out, "DirectionalLight { direction "), 5);
    EXPECT_EQ(countOf(run.out, " intensity 1 }"), 1);
}

TEST_F(HdrLights, JsonWithAmbientCube) {
    const CliRun run = lumo(dir, "hdr lights " + sky() + " --count 2 --format json --ambient-cube");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_THAT(run.out, StartsWith("{\"lights\":[{\"direction\":["));
    EXPECT_THAT(run.out, HasSubstr(",\"ambientCube\":{\"+X\":["));
    EXPECT_THAT(run.out, HasSubstr("\"-Z\":["));
}

TEST_F(HdrLights, MedianCutCountMustBeAPowerOfTwo) {
    const CliRun run =
        lumo(dir, "hdr lights " + sky() + " --count 12 --map " + quoted(dir / "map.png"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err,
              "lumo: --count: median cut makes a power of two of lights (1, 2, 4, 8, ...), got "
              "12\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "map.png"));
    EXPECT_EQ(lumo(dir, "hdr lights " + sky() + " --count 0").exitCode, 2);
    EXPECT_EQ(lumo(dir, "hdr lights " + sky() + " --method kmeans").exitCode, 2);
}

TEST_F(HdrLights, MapMustBePng) {
    const CliRun run = lumo(dir, "hdr lights " + sky() + " --map " + quoted(dir / "map.jpg"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.err, "lumo: " + (dir / "map.jpg").string() +
                           ": --map writes a PNG image: expected a .png file name\n");
}

}  // namespace
}  // namespace lumo
