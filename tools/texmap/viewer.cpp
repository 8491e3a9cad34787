#include "viewer.h"

#include <GLFW/glfw3.h>

#include <cstdarg>
#include <cstdio>
#include <filesystem>

#include "core/frame.h"

namespace texmap::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Short enough to add little to the reload latency, long enough for an editor's save (a vim save
// by rename is several events within a millisecond or two).
constexpr std::chrono::milliseconds kDebounce{30};
constexpr uint64_t kTimedFrameEvery = 16;  // frames between two whose GPU time is read

const char* presentModeName(VkPresentModeKHR mode) {
    switch (mode) {
        case VK_PRESENT_MODE_IMMEDIATE_KHR:
            return "IMMEDIATE (vsync off)";
        case VK_PRESENT_MODE_MAILBOX_KHR:
            return "MAILBOX (vsync off)";
        case VK_PRESENT_MODE_FIFO_KHR:
            return "FIFO (vsync)";
        default:
            return "other";
    }
}

}  // namespace

void say(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    std::fputs("texmap view: ", stdout);
    std::vprintf(format, args);
    va_end(args);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

// Hot reload's worker first (it uses the compiler), then what draws into the swapchain, the
// swapchain, the renderer, the surface (before the instance), the device, the window.
Viewer::~Viewer() {
    shutdown();
    compiler_.reset();
    ctx_.reset();
    window_.reset();
}

void Viewer::shutdown() {
    reload_.reset();
    if (ctx_) vkDeviceWaitIdle(ctx_->device());
    overlay_.reset();
    swapchain_.reset();
    renderer_.reset();
    if (window_) window_->destroySurface();
}

Status Viewer::createDevice() {
    DeviceOptions options;
    options.device = args_.device;
    options.validate = args_.validate != 0;
    options.requireValidation = args_.validate == 1;
    options.synchronizationValidation = args_.syncValidation;
    window_->addVulkanRequirements(options);
    TEXMAP_TRY_ASSIGN(ctx_, Context::create(options));
    compiler_ = std::make_unique<ShaderCompiler>(
        args_.shaders.empty() ? ShaderCompiler::defaultShaderDir() : args_.shaders,
        args_.cache.empty() ? ShaderCompiler::defaultCacheDir() : args_.cache);
    return Ok{};
}

Status Viewer::open(const std::string& scenePath) {
    scenePath_ = scenePath;
    showOverlay_ = args_.overlay;
    TEXMAP_TRY_ASSIGN(Scene scene, texmap::loadScene(scenePath_, sceneOverrides()));
    TEXMAP_TRY_ASSIGN(window_, ViewWindow::create(args_.width, args_.height, "texmap view"));
    TEXMAP_TRY(createDevice());
    TEXMAP_TRY_ASSIGN(VkSurfaceKHR surface, window_->createSurface(ctx_->instance()));
    RendererOptions options = rendererOptions(args_);
    TEXMAP_TRY_ASSIGN(options.colorFormat, SwapchainTarget::chooseFormat(*ctx_, surface));
    TEXMAP_TRY_ASSIGN(renderer_, Renderer::create(*ctx_, *compiler_, scene, options));
    SwapchainOptions chain;
    chain.surface = surface;
    chain.extent = window_->framebufferSize();
    chain.vsync = args_.vsync;
    chain.depthFormat = options.depthFormat;
    TEXMAP_TRY_ASSIGN(swapchain_, SwapchainTarget::create(*ctx_, chain));
    installInput(*this);
    if (args_.overlay) {
        TEXMAP_TRY_ASSIGN(overlay_, Overlay::create(*ctx_, window_->handle(), *swapchain_));
        swapchain_->overlay = [this](VkCommandBuffer cmd, uint32_t image) {
            if (showOverlay_) overlay_->record(cmd, image);
        };
    }
    camera_.emplace(renderer_->scene().camera);
    TEXMAP_TRY_ASSIGN(reload_, HotReload::start(*compiler_, kDebounce));
    TEXMAP_TRY(publishTargets());
    printDevice(*ctx_);
    say("%s: %ux%u, swapchain %s, %s", scenePath_.c_str(), swapchain_->extent().width,
        swapchain_->extent().height, formatName(swapchain_->colorFormat()),
        presentModeName(swapchain_->presentMode()));
    printBuilt();
    return Ok{};
}

// Hot reload watches what the pipelines were built from and the scene file.
Status Viewer::publishTargets() {
    return reload_->setTargets(
        {renderer_->shaderSources(), renderer_->shaderFiles(), scenePath_, sceneOverrides()});
}

std::vector<std::string> Viewer::sceneOverrides() const {
    std::vector<std::string> o = args_.overrides;
    for (const std::string& t : toggles_.overrides()) o.push_back(t);
    return o;
}

Status Viewer::recreateSwapchain() {
    const VkExtent2D extent = window_->framebufferSize();
    if (extent.width == 0 || extent.height == 0) return Ok{};  // minimised: wait
    TEXMAP_TRY(swapchain_->recreate(extent));
    if (overlay_) TEXMAP_TRY(overlay_->attach(*swapchain_));
    resized_ = false;
    return Ok{};
}

Result<bool> Viewer::frame() {
    glfwPollEvents();
    while (!keys_.empty()) {
        handleKey(keys_.front());
        keys_.pop_front();
    }
    while (auto outcome = reload_->take()) applyOutcome(*outcome);
    const VkExtent2D extent = window_->framebufferSize();
    if (extent.width == 0 || extent.height == 0) {
        glfwWaitEventsTimeout(0.05);  // minimised: nothing to draw into
        return false;
    }
    const VkExtent2D current = swapchain_->extent();
    if (resized_ || extent.width != current.width || extent.height != current.height) {
        TEXMAP_TRY(recreateSwapchain());
        return false;
    }
    if (overlay_ && showOverlay_) overlay_->layout(overlayText());
    TEXMAP_TRY_ASSIGN(bool acquired, swapchain_->acquire());
    if (!acquired) {
        TEXMAP_TRY(recreateSwapchain());
        return false;
    }
    // The GPU time (title, overlay) from one frame in kTimedFrameEvery: timestamps cost lavapipe
    // 0.07-0.1 ms a frame. view --bench averages it over every frame.
    const bool timed = args_.bench || presented_ % kTimedFrameEvery == 0;
    TEXMAP_TRY(renderer_->render({camera_->camera()}, *swapchain_, timed ? &timings_ : nullptr));
    TEXMAP_TRY_ASSIGN(bool presentedCleanly, swapchain_->present());
    if (!presentedCleanly) resized_ = true;  // out of date or suboptimal: recreate next time
    const auto now = Clock::now();
    if (presented_ > 0) {
        frameMs_.push_back(std::chrono::duration<double, std::milli>(now - lastPresent_).count());
        if (frameMs_.size() > 60) frameMs_.pop_front();
    }
    lastPresent_ = now;
    ++presented_;
    if (reloadSeen_) {
        reloadPresented_ = now;
        say("reload %llu: first frame with it presented %.1f ms after the change was seen "
            "(worker %.1f ms, swap %.1f ms)",
            (unsigned long long)reloadNumber_,
            std::chrono::duration<double, std::milli>(now - *reloadSeen_).count(), reloadWorkMs_,
            reloadApplyMs_);
        reloadSeen_.reset();
    }
    writeScreenshots();
    updateTitle();
    return true;
}

void Viewer::screenshot(const std::string& path) {
    pendingShots_.push_back(path);
    swapchain_->requestReadBack();
}

void Viewer::writeScreenshots() {
    if (pendingShots_.empty() || !swapchain_->hasReadBack()) return;
    auto frame = swapchain_->takeReadBack();
    for (const std::string& path : pendingShots_) {
        std::error_code ec;
        const auto dir = std::filesystem::path(path).parent_path();
        if (!dir.empty()) std::filesystem::create_directories(dir, ec);
        const Status written = frame ? writeFrame(path, *frame) : Status(frame.error());
        if (written)
            say("wrote %s", path.c_str());
        else
            report("screenshot " + path + ": " + written.error().message, true);
    }
    pendingShots_.clear();
}

void Viewer::updateTitle() {
    const auto now = Clock::now();
    if (now - lastTitle_ < std::chrono::milliseconds(500)) return;
    lastTitle_ = now;
    double sum = 0;
    for (double ms : frameMs_) sum += ms;
    const double ms = frameMs_.empty() ? 0 : sum / double(frameMs_.size());
    char title[256];
    std::snprintf(title, sizeof title, "texmap view - %s - %.1f ms (%.1f FPS), GPU %.1f ms",
                  renderer_->scene().name.c_str(), ms, ms > 0 ? 1000.0 / ms : 0.0, timings_.gpuMs);
    window_->setTitle(title);
}

}  // namespace texmap::cli
