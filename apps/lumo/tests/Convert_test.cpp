// `lumo convert` end to end: output encoding and gzip by OUT's name, the extension library beside
// the output, diagnostics as file:line:col, exit codes (1 for bad input, 2 for usage) and no
// partial output.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "LumoProcess.h"
#include "TestSupport.h"

namespace lumo {
namespace {

using testing::HasSubstr;
using testing::StartsWith;

using test::CliRun;
using test::lumo;
using test::quoted;
using test::slurp;

class Convert : public testing::Test {
protected:
    std::string file(const std::string& name, const std::string& text) {
        std::ofstream(dir / name, std::ios::binary) << text;
        return quoted(dir / name);
    }
    test::ScratchDir dir;
};

const char* const kConvertScene =
    "#VRML V2.0 utf8\n"
    "DEF T Transform { translation 0.1 0 -0 children [ Shape { geometry Box { } } ] }\n"
    "DEF S TimeSensor { }\n"
    "DEF P PositionInterpolator { key [ 0 1 ] keyValue [ 0 0 0, 1e-30 2 3 ] }\n"
    "ROUTE S.fraction_changed TO P.set_fraction\n"
    "ROUTE P.value_changed TO T.set_translation\n";

TEST_F(Convert, WritesVrml97AndX3dByExtensionAndReadsItBack) {
    const std::string in = file("a.wrl", kConvertScene);
    const CliRun wrl = lumo(dir, "convert " + in + " " + quoted(dir / "b.wrl"));
    ASSERT_EQ(wrl.exitCode, 0) << wrl.err;
    EXPECT_EQ(wrl.err, "");
    const std::string written = slurp(dir / "b.wrl");
    // Fields in the node type's order (children before translation), as the input gave them.
    EXPECT_THAT(written, StartsWith("#VRML V2.0 utf8\n\nDEF T Transform {\n  children [\n"));
    EXPECT_THAT(written, HasSubstr("  translation 0.1 0 -0\n}\n"));
    EXPECT_THAT(written, HasSubstr("  keyValue [ 0 0 0, 1e-30 2 3 ]\n"));
    EXPECT_THAT(written, HasSubstr("ROUTE S.fraction_changed TO P.set_fraction\n"
                                   "ROUTE P.value_changed TO T.translation\n"));
    // Converting the output again gives the same bytes.
    const CliRun again =
        lumo(dir, "convert " + quoted(dir / "b.wrl") + " " + quoted(dir / "c.wrl"));
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(slurp(dir / "c.wrl"), written);

    const CliRun x3d = lumo(dir, "convert " + in + " " + quoted(dir / "b.x3dv"));
    ASSERT_EQ(x3d.exitCode, 0) << x3d.err;
    EXPECT_THAT(slurp(dir / "b.x3dv"), StartsWith("#X3D V3.2 utf8\nPROFILE Immersive\n\n"));
    const CliRun parse = lumo(dir, "parse " + quoted(dir / "b.x3dv"));
    EXPECT_EQ(parse.exitCode, 0) << parse.err;
    EXPECT_EQ(parse.err, "");
    // No library: the scene has no extension nodes.
    EXPECT_EQ(dir.files(), (std::vector<std::string>{"a.wrl", "b.wrl", "b.x3dv", "c.wrl"}));
}

TEST_F(Convert, GzipWhenTheNameEndsInGz) {
    const std::string in = file("a.wrl", kConvertScene);
    const CliRun run = lumo(dir, "convert " + in + " " + quoted(dir / "b.wrl.gz"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const std::string bytes = slurp(dir / "b.wrl.gz");
    ASSERT_GE(bytes.size(), 2u);
    EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1fu);  // gzip magic (RFC 1952)
    EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x8bu);
    const CliRun back =
        lumo(dir, "convert " + quoted(dir / "b.wrl.gz") + " " + quoted(dir / "c.wrl"));
    ASSERT_EQ(back.exitCode, 0) << back.err;
    const CliRun direct = lumo(dir, "convert " + in + " " + quoted(dir / "d.wrl"));
    ASSERT_EQ(direct.exitCode, 0) << direct.err;
    EXPECT_EQ(slurp(dir / "c.wrl"), slurp(dir / "d.wrl"));
}

TEST_F(Convert, HdrNodesGetTheLibraryBesideTheOutput) {
    const std::string in =
        file("h.wrl",
             "#VRML V2.0 utf8\nShape { appearance Appearance { texture HDRImageTexture "
             "{ url \"p.hdr\" } } geometry Teapot { } }\n");
    const CliRun run = lumo(dir, "convert " + in + " " + quoted(dir / "out.wrl"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(dir.files(), (std::vector<std::string>{"h.wrl", "lumo-extensions.wrl", "out.wrl"}));
    EXPECT_THAT(
        slurp(dir / "out.wrl"),
        HasSubstr("[ \"lumo-extensions.wrl#HDRImageTexture\", \"urn:lumo:HDRImageTexture\" ]"));
    EXPECT_THAT(slurp(dir / "lumo-extensions.wrl"), HasSubstr("PROTO HDRImageTexture [\n"));
    // lumo still renders it with its own nodes: parse --stats expands and builds it, and the only
    // warning is its own HDRImageTexture (line 19, after the EXTERNPROTOs) looking for p.hdr (not
    // written here), not the library's ImageTexture fallback nor an EXTERNPROTO.
    const CliRun stats = lumo(dir, "parse --stats " + quoted(dir / "out.wrl"));
    EXPECT_EQ(stats.exitCode, 0) << stats.err;
    EXPECT_THAT(stats.err, HasSubstr("out.wrl:19:13: warning: HDRImageTexture: no url could be "
                                     "loaded (\"p.hdr\": file not found)\n"));
    EXPECT_EQ(std::count(stats.err.begin(), stats.err.end(), '\n'), 1) << stats.err;
    EXPECT_THAT(stats.out, HasSubstr("shapes      1\n"));
}

TEST_F(Convert, ParseErrorsExitOneWithLocationAndWriteNothing) {
    const std::string in = file("e.wrl", "#VRML V2.0 utf8\nSphere { radius \"big\" }\n");
    const CliRun run = lumo(dir, "convert " + in + " " + quoted(dir / "out.wrl"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_THAT(
        run.err,
        HasSubstr("e.wrl:2:17: Sphere.radius: expected a number, got the string \"big\"\n"));
    EXPECT_THAT(run.err, HasSubstr("1 error(s), nothing written"));
    EXPECT_EQ(dir.files(), std::vector<std::string>{"e.wrl"});
}

TEST_F(Convert, UnknownOutputExtensionIsAUsageError) {
    const std::string in = file("a.wrl", kConvertScene);
    const CliRun run = lumo(dir, "convert " + in + " " + quoted(dir / "out.obj"));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_THAT(run.err, HasSubstr("must end in .wrl, .wrl.gz, .x3dv or .x3dv.gz"));
    EXPECT_EQ(dir.files(), std::vector<std::string>{"a.wrl"});
    const CliRun missing =
        lumo(dir, "convert " + quoted(dir / "none.wrl") + " " + quoted(dir / "o.wrl"));
    EXPECT_EQ(missing.exitCode, 2);
}

TEST_F(Convert, UnwritableOutputExitsOneAndLeavesNoFile) {
    const std::string in = file("a.wrl", kConvertScene);
    const CliRun run = lumo(dir, "convert " + in + " " + quoted(dir / "no" / "such" / "o.wrl"));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_THAT(run.err, HasSubstr("lumo: "));
    EXPECT_EQ(dir.files(), std::vector<std::string>{"a.wrl"});
}

}  // namespace
}  // namespace lumo
