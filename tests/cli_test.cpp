// The texmap command line, end to end: good runs write their file; bad input gives one clear
// message naming the file (and line or key), a non-zero exit, and no output file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

using texmap::test::CommandResult;

CommandResult texmap(const std::string& args, const std::string& env = "") {
    return texmap::test::runTexmap(args, env);
}

// The scratch folder, write/path and expectCleanFailure are tests/cli_runner.h's.
class Cli : public texmap::test::CliTest {};

const std::string kGoodScene = R"({
  "camera": {"position": [0, 0, 4]},
  "objects": [{"mesh": "sphere", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0.2,0.2,0.2]]}}],
  "lights": [{"type": "directional", "direction": [0, 0, -1]}]
})";

TEST_F(Cli, RenderWritesThePngAndReportsTimes) {
    const std::string scene = write("good.json", kGoodScene), out = path("good.png");
    CommandResult run = texmap("render '" + scene + "' --size 64x48 --out '" + out + "'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_NE(run.output.find("gpu "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("wall "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("wrote " + out), std::string::npos) << run.output;
}

TEST_F(Cli, ReferenceAndCompareAgreeWithTheRender) {
    const std::string scene = write("good.json", kGoodScene);
    ASSERT_EQ(
        texmap("render '" + scene + "' --size 64x48 --out '" + path("gpu.exr") + "'").exitCode, 0);
    CommandResult ref =
        texmap("reference '" + scene + "' --size 64x48 --out '" + path("ref.exr") + "'");
    ASSERT_EQ(ref.exitCode, 0) << ref.output;
    CommandResult same = texmap("compare '" + path("gpu.exr") + "' '" + path("ref.exr") +
                                "' --diff '" + path("diff.png") + "'");
    EXPECT_EQ(same.exitCode, 0) << same.output;
    EXPECT_NE(same.output.find("RMSE"), std::string::npos);
    EXPECT_NE(same.output.find("PSNR"), std::string::npos);
    EXPECT_TRUE(fs::exists(path("diff.png")));
    // A different scene must fail the comparison (the comparison can fail).
    ASSERT_EQ(
        texmap("render '" + scene + "' --size 64x48 --set objects.0.material.width=0.5 --out '" +
               path("other.exr") + "'")
            .exitCode,
        0);
    CommandResult differs = texmap("compare '" + path("other.exr") + "' '" + path("ref.exr") +
                                   "' --diff '" + path("diff2.png") + "'");
    EXPECT_EQ(differs.exitCode, 1) << differs.output;
}

TEST_F(Cli, MissingSceneFile) {
    const std::string out = path("x.png");
    CommandResult run = texmap("render '" + path("absent.json") + "' --out '" + out + "'");
    expectCleanFailure(run, out, {path("absent.json"), "cannot open scene file: file not found"});
}

TEST_F(Cli, MalformedJsonNamesTheLine) {
    const std::string scene =
        write("bad.json", "{\n  \"camera\": {\"position\": [0, 0, 4]},\n  \"objects\": [,]\n}\n");
    const std::string out = path("x.png");
    CommandResult run = texmap("render '" + scene + "' --out '" + out + "'");
    expectCleanFailure(run, out, {scene + ":3:", "invalid JSON"});
}

// nlohmann reports "1e400" as out_of_range, which used to escape as an exception: abort, 134.
TEST_F(Cli, NumberBeyondDoubleNamesTheKey) {
    const std::string scene = write("huge.json", R"({"camera": {"position": [0, 0, 4]},
      "objects": [{"mesh": "cube", "transform": {"scale": 1e400},
                   "material": {"kind": "stripes", "width": 1, "colors": [[0,0,0],[1,1,1]]}}]})");
    for (const char* command : {"render", "reference", "explain"}) {
        const std::string out = path(std::string(command) + ".png");
        CommandResult run =
            texmap(std::string(command) + " '" + scene + "'" +
                   (std::string(command) == "explain" ? "" : " --out '" + out + "'"));
        EXPECT_EQ(run.exitCode, 1) << command << ":\n" << run.output;
        expectCleanFailure(run, out,
                           {scene + ": objects[0].transform.scale: number out of range (1e400)"});
    }
}

TEST_F(Cli, NumberBeyondDoubleInAnOverrideNamesTheKey) {
    const std::string scene = write("good.json", kGoodScene), out = path("x.png");
    CommandResult run =
        texmap("render '" + scene + "' --set objects.0.transform.scale=1e400 --out '" + out + "'");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    expectCleanFailure(run, out,
                       {scene + ": --set \"objects.0.transform.scale=1e400\": "
                                "objects[0].transform.scale: number out of range (1e400)"});
    // A path that does not fit the document (it used to be a JSON pointer) is an error too.
    CommandResult pointer =
        texmap("render '" + scene + "' --set 'objects.0~1.name=x' --out '" + out + "'");
    EXPECT_EQ(pointer.exitCode, 1) << pointer.output;
    expectCleanFailure(pointer, out, {"objects: is an array; \"0~1\" is not an index"});
    CommandResult far =
        texmap("reference '" + scene + "' --set objects.99999999999.name=x --out '" + out + "'");
    EXPECT_EQ(far.exitCode, 1) << far.output;
    expectCleanFailure(far, out, {"objects[99999999999]: index out of range"});
}

// The GPU sees float32: finite numbers it cannot hold, or a transform that float32 makes singular,
// are errors naming the key; huge values that do fit still render.
TEST_F(Cli, NumbersBeyondFloat32NameTheKey) {
    const std::string scene = write("good.json", kGoodScene), out = path("x.png");
    const std::pair<std::string, std::string> cases[] = {
        {"--set objects.0.transform.scale=1e300",
         "objects[0].transform.scale: number out of range for float32"},
        {"--set objects.0.transform.translate=[0,0,-1e39]",
         "objects[0].transform.translate[2]: number out of range for float32"},
        {"--set objects.0.material.width=1e-320",
         "objects[0].material.width: number out of range for float32"},
        {"--set objects.0.transform.scale=1.5e-38 --set objects.0.transform.rotate=[0,0,45]",
         "objects[0].transform: the model matrix is not invertible in float32"},
    };
    for (const auto& [set, message] : cases) {
        CommandResult run =
            texmap("render '" + scene + "' --size 16x16 " + set + " --out '" + out + "'");
        EXPECT_EQ(run.exitCode, 1) << set << ":\n" << run.output;
        expectCleanFailure(run, out, {scene + ": " + message});
    }
    CommandResult fits =
        texmap("render '" + scene +
               "' --size 16x16 --set objects.0.transform.scale=1e6 "
               "--set objects.0.transform.rotate=[1e30,0,0] --set camera.position=[0,0,4e6] "
               "--out '" +
               out + "'");
    EXPECT_EQ(fits.exitCode, 0) << fits.output;
    EXPECT_TRUE(fs::exists(out));
}

TEST_F(Cli, UnknownMaterialKindNamesTheKey) {
    const std::string scene = write("kind.json", R"({"camera": {"position": [0, 0, 4]},
      "objects": [{"mesh": "cube", "material": {"kind": "plaid"}}]})");
    const std::string out = path("x.png");
    CommandResult run = texmap("render '" + scene + "' --out '" + out + "'");
    expectCleanFailure(
        run, out,
        {scene, "objects[0].material.kind", "unknown material kind \"plaid\"", "stripes"});
}

TEST_F(Cli, MisspelledKeyIsRejected) {
    const std::string scene = write("typo.json", R"({"camera": {"position": [0, 0, 4]},
      "objects": [{"mesh": "cube", "material": {"kind": "stripes", "widht": 1, "width": 1, "colors": [[0,0,0],[1,1,1]]}}]})");
    const std::string out = path("x.png");
    expectCleanFailure(texmap("render '" + scene + "' --out '" + out + "'"), out,
                       {"objects[0].material.widht", "unknown key"});
}

TEST_F(Cli, MissingImageNamesTheFileAndKey) {
    const std::string scene =
        write("env.json", R"({"camera": {"position": [0, 0, 4]}, "objects": [],
      "environment": {"image": "no-such-panorama.exr"}})");
    const std::string out = path("x.png");
    expectCleanFailure(texmap("render '" + scene + "' --out '" + out + "'"), out,
                       {"environment.image", "no-such-panorama.exr", "not found"});
}

TEST_F(Cli, ImageOverTheDeviceLimitNamesTheLimit) {
    // lavapipe's maxImageDimension2D is 16384; 32768 x 1 is over it on every device we know of.
    const std::string image = path("wide.png");
    {
        auto out = OIIO::ImageOutput::create(image);
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(32768, 1, 3, OIIO::TypeDesc::UINT8);
        ASSERT_TRUE(out->open(image, spec));
        std::vector<unsigned char> row(32768 * 3, 128);
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, row.data()));
        out->close();
    }
    const std::string scene =
        write("wide.json", R"({"camera": {"position": [0, 0, 4]}, "objects": [],
      "environment": {"image": "wide.png"}})");
    const std::string out = path("x.png");
    expectCleanFailure(texmap("render '" + scene + "' --out '" + out + "'"), out,
                       {"wide.png", "maxImageDimension2D"});
}

TEST_F(Cli, ShaderThatDoesNotCompileNamesFileAndLine) {
    const fs::path shaders = dir_ / "shaders";
    fs::copy(TEXMAP_SOURCE_DIR "/shaders", shaders, fs::copy_options::recursive);
    // Line 3 of the copied stripes shader becomes an error.
    std::ifstream in(shaders / "materials/stripes.glsl");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    size_t secondNewline = text.find('\n', text.find('\n') + 1);
    text.insert(secondNewline + 1, "this is not glsl;\n");
    std::ofstream(shaders / "materials/stripes.glsl") << text;
    const std::string scene = write("good.json", kGoodScene), out = path("x.png");
    CommandResult run = texmap("render '" + scene + "' --shaders '" + shaders.string() +
                               "' --cache '" + path("cache") + "' --out '" + out + "'");
    expectCleanFailure(run, out,
                       {(shaders / "materials/stripes.glsl").string() + ":3:", "does not compile"});
}

TEST_F(Cli, NoVulkanDriverNamesThePackage) {
    const std::string scene = write("good.json", kGoodScene), out = path("x.png");
    CommandResult run =
        texmap("render '" + scene + "' --out '" + out + "'",
               "VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json");
    expectCleanFailure(run, out, {"no Vulkan device", "mesa-vulkan-drivers"});
}

TEST_F(Cli, ExplainSaysWhatWasBuiltAndLeftOut) {
    const std::string scene = write("good.json", kGoodScene);
    CommandResult run = texmap("explain '" + scene + "'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("built:"), std::string::npos);
    EXPECT_NE(run.output.find("surface/stripes"), std::string::npos);
    // What exists is read from the object registry: the capture target and read-back too.
    EXPECT_NE(run.output.find("colour target"), std::string::npos);
    EXPECT_NE(run.output.find("read-back buffer"), std::string::npos);
    // Left out: only features that exist, each with its reason.
    EXPECT_NE(run.output.find("left out:"), std::string::npos);
    EXPECT_NE(run.output.find("noise tables (gradients, permutation): no material evaluates"),
              std::string::npos);
    EXPECT_NE(run.output.find("environment image, its sampler and the background pipeline"),
              std::string::npos);
    // The scene reflects nothing: the environment cube is left out, with its reason.
    EXPECT_NE(run.output.find("the environment cube map, its conversion and mip passes"),
              std::string::npos)
        << run.output;
}

TEST_F(Cli, BadArgumentsAreUsageErrors) {
    EXPECT_EQ(texmap("render").exitCode, 2);
    EXPECT_EQ(texmap("render x.json --spp 3").exitCode, 2);
    EXPECT_EQ(texmap("render x.json --size 10").exitCode, 2);
    EXPECT_EQ(texmap("frobnicate").exitCode, 2);
}

}  // namespace
