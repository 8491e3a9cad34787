// The viewer's state and one frame of it: the window, the device with presentation, the renderer
// drawing into the swapchain, the orbit camera, the overlay, the toggles and hot reload. Used by
// texmap view (view.cpp: the loop and its script) and texmap view --bench (view_bench.cpp).
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "gpu/swapchain.h"
#include "hot_reload.h"
#include "overlay.h"
#include "view_camera.h"
#include "view_toggles.h"
#include "view_window.h"

namespace texmap::cli {

// Prints a line to stdout and flushes it (the tests read the viewer's output as it runs).
void say(const char* format, ...) __attribute__((format(printf, 1, 2)));

class Viewer;
// The window's GLFW callbacks (viewer_input.cpp), which call the viewer's on* functions.
void installInput(Viewer& viewer);

class Viewer {
  public:
    explicit Viewer(const Args& args) : args_(args) {}
    ~Viewer();  // tears down in the order the Vulkan objects need
    // Everything but the device, the compiler and the window (idempotent).
    void shutdown();

    // Window, device, compiler, renderer, swapchain, overlay (unless --no-overlay), hot reload.
    Status open(const std::string& scenePath);
    // Polls the window, applies what hot reload finished, draws and presents one frame. false: no
    // frame was presented (minimised, or the swapchain had to be recreated first).
    Result<bool> frame();
    // Blocks until hot reload delivers an outcome and applies it (the --reload-every script).
    Status waitForReload(std::chrono::seconds timeout);
    // The next presented frame is also written to `path` (PNG).
    void screenshot(const std::string& path);
    // Replaces the scene (scene switch, toggles, benchmarks); on an error the old one stays.
    Status loadScene(const std::string& path, bool resetCamera);
    // Draws the surfaces as lines, or filled again (the W key): a renderer option, so a new
    // renderer with it flipped, built for the scene it draws (viewer_reload.cpp). On an error
    // (no fillModeNonSolid, the compute path) the old renderer stays and the error is reported.
    Status toggleWireframe();
    // As if `key` (a letter, upper case) was pressed in the window (the --keys script).
    void pressKey(char key) { onKey(int(key), 0); }

    ViewWindow& window() { return *window_; }
    Context& context() { return *ctx_; }
    ShaderCompiler& compiler() { return *compiler_; }
    Renderer& renderer() { return *renderer_; }
    SwapchainTarget& swapchain() { return *swapchain_; }
    HotReload& hotReload() { return *reload_; }
    uint64_t presented() const { return presented_; }
    uint64_t reloads() const { return reloads_; }
    const RenderTimings& lastTimings() const { return timings_; }
    const std::string& scenePath() const { return scenePath_; }
    // When the last applied reload's first frame was presented (for the latency benchmark).
    std::optional<std::chrono::steady_clock::time_point> lastReloadPresented() const {
        return reloadPresented_;
    }
    bool closeRequested() const { return closeRequested_ || window_->shouldClose(); }

    // Input (the GLFW callbacks in viewer_input.cpp).
    void onKey(int key, int mods);
    void onMouseButton(int button, int action, int mods);
    void onCursor(double x, double y);
    void onScroll(double dy);
    void onResize() { resized_ = true; }

  private:
    Status createDevice();
    Status recreateSwapchain();
    void applyOutcome(ReloadOutcome& outcome);
    bool applyScene(const Result<Scene>& scene, const std::string& what);
    Status publishTargets();  // hot reload watches what the renderer was built from
    void handleKey(int key);
    void printKeys() const;
    void printBuilt() const;
    void writeScreenshots();
    OverlayText overlayText() const;
    void updateTitle();
    void report(const std::string& message, bool error);
    std::vector<std::string> sceneOverrides() const;
    Status switchScene(int step);

    Args args_;
    std::unique_ptr<ViewWindow> window_;
    std::unique_ptr<Context> ctx_;
    std::unique_ptr<ShaderCompiler> compiler_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<SwapchainTarget> swapchain_;
    std::unique_ptr<Overlay> overlay_;
    std::unique_ptr<HotReload> reload_;
    std::optional<OrbitCamera> camera_;
    SceneToggles toggles_;
    std::string scenePath_;

    std::deque<int> keys_;
    bool dragging_ = false, panning_ = false, resized_ = false, closeRequested_ = false;
    bool showOverlay_ = true;
    double cursorX_ = 0, cursorY_ = 0;

    uint64_t presented_ = 0, reloads_ = 0, screenshotCount_ = 0;
    RenderTimings timings_;
    std::deque<double> frameMs_;  // host time between presents, the last 60
    std::chrono::steady_clock::time_point lastPresent_{}, lastTitle_{};
    std::vector<std::string> pendingShots_;
    std::string message_;
    bool messageIsError_ = false;
    // A reload applied, waiting for its first presented frame: when its change was seen, and
    // what to say then.
    std::optional<std::chrono::steady_clock::time_point> reloadSeen_;
    std::optional<std::chrono::steady_clock::time_point> reloadPresented_;
    double reloadWorkMs_ = 0, reloadApplyMs_ = 0;
    uint64_t reloadNumber_ = 0;
};

}  // namespace texmap::cli
