// The viewer end to end under a virtual X server: each example scene opens, draws 30 frames,
// resizes once, closes cleanly with zero validation messages (synchronization validation on), and
// its screenshot is the headless render of the same scene, camera and size.
//
// Tolerance: the comparison's 2/255 on sRGB-encoded values, per channel, with no either-side rule
// (the same rasterizer draws both, so every edge falls on the same pixels). The headless frame is
// float and the comparison encodes it exactly; the swapchain (B8G8R8A8_SRGB) holds the value
// encoded by the device and rounded to 8 bits, which the spec lets differ from the nearest by up
// to 1/255 ("Fixed-Point Data Conversions": either of the two nearest values). The other 1/255
// is what the threshold already gives shader arithmetic; here it covers the device's own linear
// to sRGB encoding (an approximation of the transfer function). The measured maximum is printed.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/compare.h"
#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu_fixture.h"
#include "viewer_support.h"

namespace texmap {
namespace {

constexpr int kWidth = 160, kHeight = 90;            // the window as opened
constexpr int kResized = 200, kResizedHeight = 120;  // after frame 15

std::vector<std::string> exampleScenes() {
    std::vector<std::string> names;
    for (const auto& e :
         std::filesystem::directory_iterator(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes"))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

Frame headless(const std::string& scenePath, int width, int height) {
    auto scene = loadScene(scenePath);
    EXPECT_TRUE(scene) << scene.error().message;
    if (!scene) return {};
    auto renderer = Renderer::create(test::gpuContext(), test::shaderCompiler(), *scene);
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return {};
    auto frame = captureFrame(**renderer, {width, height, 1});
    EXPECT_TRUE(frame) << frame.error().message;
    return frame ? *frame : Frame();
}

class ViewerSmoke : public test::GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(ViewerSmoke, ThirtyFramesAResizeAndTheScreenshotIsTheHeadlessRender) {
    if (!test::whyNoXServer().empty())
        GTEST_SKIP() << "no X server can be started, so the viewer is not tested: "
                     << test::whyNoXServer();
    test::Workspace ws;
    const std::string scene =
        std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + GetParam() + ".json";
    const std::string shot = ws.path("view.png").string();
    const auto command = test::viewCommand(
        {scene, "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight), "--no-overlay",
         "--frames", "30", "--resize",
         std::to_string(kResized) + "x" + std::to_string(kResizedHeight), "--screenshot", shot});
    auto view = test::Process::spawn(command);
    ASSERT_TRUE(view);
    const int status = view->wait(test::kStepTimeout);
    ASSERT_EQ(status, 0) << test::describe(command) << "\n" << view->output();
    EXPECT_NE(view->output().find("closed after 30 frames presented"), std::string::npos)
        << view->output();
    EXPECT_NE(
        view->output().find("validation: enabled with synchronization validation, 0 messages"),
        std::string::npos)
        << view->output();

    const Frame actual = test::readPng(shot);
    ASSERT_EQ(actual.width, kResized) << "the screenshot is not at the resized size";
    ASSERT_EQ(actual.height, kResizedHeight);
    const Frame expected = test::displayed(headless(scene, kResized, kResizedHeight));
    ASSERT_EQ(expected.width, kResized);
    CompareOptions options;
    options.acceptDiscontinuities = false;
    Frame diff;
    auto stats = compareFrames(actual, expected, options, &diff);
    ASSERT_TRUE(stats) << stats.error().message;
    std::printf("%s: viewer screenshot against headless: max %.2f/255, %zu pixels over 2/255\n",
                GetParam().c_str(), stats->maxAbs * 255.0, stats->overThreshold);
    if (stats->overThreshold > 0) {
        auto dir = writeComparisonImages(test::testOutputDir("viewer/" + GetParam()), actual,
                                         expected, diff);
        ADD_FAILURE() << formatStats(*stats, options) << "\nimages: " << (dir ? *dir : "");
    }
}

INSTANTIATE_TEST_SUITE_P(ViewerScenes, ViewerSmoke, ::testing::ValuesIn(exampleScenes()),
                         [](const auto& instance) { return instance.param; });

// The overlay (ImGui, its own render pass) draws without validation messages and is visible: the
// top-left corner of the screenshot differs from the scene alone.
TEST(ViewerOverlay, DrawsCleanlyOverTheScene) {
    if (!test::whyNoXServer().empty())
        GTEST_SKIP() << "no X server can be started: " << test::whyNoXServer();
    test::Workspace ws;
    const std::string scene = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/globe.json";
    auto run = [&](bool overlay, const std::string& shot) {
        std::vector<std::string> args = {scene, "--size",       "320x180", "--frames",
                                         "8",   "--screenshot", shot};
        if (!overlay) args.push_back("--no-overlay");
        auto view = test::Process::spawn(test::viewCommand(args));
        EXPECT_EQ(view->wait(test::kStepTimeout), 0) << view->output();
        EXPECT_NE(view->output().find("0 messages"), std::string::npos) << view->output();
        return test::readPng(shot);
    };
    const Frame with = run(true, ws.path("with.png").string());
    const Frame without = run(false, ws.path("without.png").string());
    ASSERT_EQ(with.width, 320);
    ASSERT_EQ(without.width, 320);
    size_t differing = 0;
    for (int y = 8; y < 40; ++y)
        for (int x = 8; x < 120; ++x)
            differing += glm::length(glm::vec3(with.at(x, y) - without.at(x, y))) > 0.05f ? 1 : 0;
    EXPECT_GT(differing, 500u) << "the overlay's panel is not in the top-left corner";
}

}  // namespace
}  // namespace texmap
