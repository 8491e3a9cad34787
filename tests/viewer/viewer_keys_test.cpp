// The viewer's keys for bump, Gouraud/Phong and wireframe, pressed in the window by the --keys
// script: the H list shows them with their state, the presses are applied (the wireframe by a new
// renderer), and the last frame is the headless render of the scene with the same overrides and
// renderer options, within the viewer smoke test's tolerance (2/255 per channel on sRGB-encoded
// values, no either-side rule; viewer_smoke_test.cpp says where it comes from).
#include <gtest/gtest.h>

#include "core/compare.h"
#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu_fixture.h"
#include "viewer_support.h"

namespace texmap {
namespace {

constexpr int kWidth = 160, kHeight = 90;

std::string scenePath(const std::string& name) {
    return std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + name + ".json";
}

Frame headless(const std::string& path, const std::vector<std::string>& overrides, bool wireframe) {
    auto scene = loadScene(path, overrides);
    EXPECT_TRUE(scene) << scene.error().message;
    if (!scene) return {};
    RendererOptions options;
    options.wireframe = wireframe;
    auto renderer = Renderer::create(test::gpuContext(), test::shaderCompiler(), *scene, options);
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return {};
    auto frame = captureFrame(**renderer, {kWidth, kHeight, 1});
    EXPECT_TRUE(frame) << frame.error().message;
    return frame ? *frame : Frame();
}

// Runs the viewer on `scene` pressing `keys`; its output, and the last frame in `shot`.
std::string view(const std::string& scene, const std::string& keys, const std::string& shot) {
    const auto command = test::viewCommand(
        {scene, "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight), "--no-overlay",
         "--frames", std::to_string(keys.size() + 2), "--keys", keys, "--screenshot", shot});
    auto process = test::Process::spawn(command);
    EXPECT_TRUE(process);
    if (!process) return "";
    const int status = process->wait(test::kStepTimeout);
    EXPECT_EQ(status, 0) << test::describe(command) << "\n" << process->output();
    EXPECT_NE(
        process->output().find("validation: enabled with synchronization validation, 0 messages"),
        std::string::npos)
        << process->output();
    return process->output();
}

void expectSameFrame(const Frame& actual, const Frame& expected, const std::string& name) {
    ASSERT_EQ(actual.width, kWidth);
    ASSERT_EQ(expected.width, kWidth);
    CompareOptions options;
    options.acceptDiscontinuities = false;
    Frame diff;
    const Frame shown = test::displayed(expected);
    auto stats = compareFrames(actual, shown, options, &diff);
    ASSERT_TRUE(stats) << stats.error().message;
    std::printf("%s: viewer screenshot against headless: max %.2f/255, %zu pixels over 2/255\n",
                name.c_str(), stats->maxAbs * 255.0, stats->overThreshold);
    if (stats->overThreshold > 0) {
        auto dir =
            writeComparisonImages(test::testOutputDir("viewer-keys/" + name), actual, shown, diff);
        ADD_FAILURE() << formatStats(*stats, options) << "\nimages: " << (dir ? *dir : "");
    }
}

class ViewerKeys : public test::GpuTest {
  protected:
    void SetUp() override {
        test::GpuTest::SetUp();
        if (!test::whyNoXServer().empty())
            GTEST_SKIP() << "no X server can be started: " << test::whyNoXServer();
    }
};

TEST(ViewerHelp, ListsTheBumpShadingAndWireframeKeys) {
    auto help = test::Process::spawn(test::texmapCommand({"view", "--help"}));
    ASSERT_TRUE(help);
    ASSERT_EQ(help->wait(test::kStepTimeout), 0) << help->output();
    for (const char* line :
         {"  U                    bump mapping off / on",
          "  G                    Gouraud / Phong, each material flipped",
          "  W                    wireframe on / off", "  --wireframe ", "  --keys KEYS "})
        EXPECT_NE(help->output().find(line), std::string::npos) << line << "\n" << help->output();
}

// H prints the toggles phong.json has with their state; G swaps the two spheres' shading; W
// draws the surfaces as lines.
TEST_F(ViewerKeys, GouraudPhongAndWireframeOnPhongJson) {
    test::Workspace ws;
    const std::string shot = ws.path("keys.png").string();
    const std::string output = view(scenePath("phong"), "HGW", shot);
    for (const char* line : {"  G                    Gouraud / Phong (now gouraud, phong)",
                             "  W                    wireframe (now off)",
                             "applied: wireframe on (polygon mode LINE)"})
        EXPECT_NE(output.find(line), std::string::npos) << line << "\n" << output;
    EXPECT_EQ(output.find("  U  "), std::string::npos) << "phong.json has no bump\n" << output;
    expectSameFrame(
        test::readPng(shot),
        headless(scenePath("phong"),
                 {"materials.gouraud.shading=phong", "materials.phong.shading=gouraud"}, true),
        "phong-GW");
}

// U turns bump.json's three bumps off, G then makes them Gouraud, and W twice is wireframe on and
// off again: the filled, unbumped, Gouraud-shaded scene.
TEST_F(ViewerKeys, BumpOffGouraudAndWireframeOnAndOffOnBumpJson) {
    test::Workspace ws;
    const std::string shot = ws.path("keys.png").string();
    const std::string output = view(scenePath("bump"), "UGWW", shot);
    for (const char* line : {"applied: wireframe on (polygon mode LINE)",
                             "applied: wireframe off (polygon mode FILL)"})
        EXPECT_NE(output.find(line), std::string::npos) << line << "\n" << output;
    EXPECT_EQ(output.find("rejected"), std::string::npos) << output;
    std::vector<std::string> overrides;
    for (const char* m : {"height-map", "noise", "vector-map"}) {
        overrides.push_back("materials." + std::string(m) + R"(.bump={"source": "none"})");
        overrides.push_back("materials." + std::string(m) + ".shading=gouraud");
    }
    expectSameFrame(test::readPng(shot), headless(scenePath("bump"), overrides, false),
                    "bump-UGWW");
}

}  // namespace
}  // namespace texmap
