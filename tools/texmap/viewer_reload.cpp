// The viewer's reloads: hot reload's outcomes (shaders compiled on the worker, a scene read
// again), scene switches and toggles; each is applied between frames on the render thread, and
// an error leaves the last good pipelines or scene drawing.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "gpu/vk_check.h"
#include "viewer.h"

namespace texmap::cli {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& i : items) out += (out.empty() ? "" : ", ") + i;
    return out.empty() ? "nothing" : out;
}

// The .json files in the folder of `path`, by name.
std::vector<std::string> scenesBeside(const std::string& path) {
    std::vector<std::string> out;
    std::error_code ec;
    const auto dir = std::filesystem::path(path).parent_path();
    for (const auto& e : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec))
        if (e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

void Viewer::report(const std::string& message, bool error) {
    message_ = message;
    messageIsError_ = error;
    say("%s", message.c_str());
}

// A scene reload keeps the features whose inputs did not change (Renderer::reload).
bool Viewer::applyScene(const Result<Scene>& scene, const std::string& what) {
    const std::string number = "reload " + std::to_string(reloadNumber_);
    if (!scene) {
        report(number + " rejected: " + what + " error, still drawing the last good scene:\n" +
                   scene.error().message,
               true);
        return false;
    }
    std::lock_guard<std::mutex> lock(reload_->compileMutex());
    auto reloaded = renderer_->reload(scene.value());
    if (!reloaded) {
        report(number + " rejected: " + what + " error, still drawing the last good scene:\n" +
                   reloaded.error().message,
               true);
        return false;
    }
    report(number + " applied: " + what + " reloaded; rebuilt " + join(reloaded->rebuilt) +
               "; kept " + join(reloaded->kept),
           false);
    return true;
}

void Viewer::applyOutcome(ReloadOutcome& outcome) {
    ++reloads_;
    reloadNumber_ = reloads_;
    const auto start = Clock::now();
    bool applied = false;
    if (outcome.scene) applied = applyScene(*outcome.scene, "scene") || applied;
    if (outcome.shaders) {
        const std::string number = "reload " + std::to_string(reloadNumber_);
        if (!*outcome.shaders) {
            report(number +
                       " rejected: shader error, still drawing with the last good "
                       "pipelines:\n" +
                       outcome.shaders->error().message,
                   true);
        } else {
            std::lock_guard<std::mutex> lock(reload_->compileMutex());
            const Status rebuilt = renderer_->rebuildPipelines(**outcome.shaders);
            if (rebuilt) {
                report(number + " applied: shaders rebuilt (" + join(outcome.files) + ")", false);
                applied = true;
            } else {
                report(number + " rejected: " + rebuilt.error().message, true);
            }
        }
    }
    if (!applied) return;
    reloadWorkMs_ = outcome.workMs;
    reloadApplyMs_ = msSince(start);
    reloadSeen_ = outcome.firstEvent;
    if (auto watched = publishTargets(); !watched)
        report("hot reload: " + watched.error().message, true);
}

Status Viewer::waitForReload(std::chrono::seconds timeout) {
    say("frame %llu: waiting for a change", (unsigned long long)presented_);
    auto outcome = reload_->take(std::chrono::duration_cast<std::chrono::milliseconds>(timeout));
    if (!outcome)
        return makeError("no watched file changed within " + std::to_string(timeout.count()) +
                         " s (--reload-every)");
    applyOutcome(*outcome);
    return Ok{};
}

Status Viewer::loadScene(const std::string& path, bool resetCamera) {
    ++reloads_;
    reloadNumber_ = reloads_;
    const std::string previous = scenePath_;
    scenePath_ = path;
    const bool ok = applyScene(texmap::loadScene(path, sceneOverrides()), "scene " + path);
    if (!ok) {
        scenePath_ = previous;
        return makeError(message_);
    }
    if (resetCamera) camera_.emplace(renderer_->scene().camera);
    TEXMAP_TRY(publishTargets());
    printBuilt();
    return Ok{};
}

Status Viewer::switchScene(int step) {
    const std::vector<std::string> scenes = scenesBeside(scenePath_);
    if (scenes.empty()) return Ok{};
    const auto at = std::find(scenes.begin(), scenes.end(), scenePath_);
    const long index = at == scenes.end() ? 0 : long(at - scenes.begin());
    const long n = long(scenes.size());
    const SceneToggles before = toggles_;
    toggles_.clear();
    const Status loaded = loadScene(scenes[size_t(((index + step) % n + n) % n)], true);
    if (!loaded) toggles_ = before;
    return loaded;
}

Status Viewer::toggleWireframe() {
    ++reloads_;
    reloadNumber_ = reloads_;
    const std::string number = "reload " + std::to_string(reloadNumber_);
    RendererOptions options = renderer_->options();
    options.wireframe = !options.wireframe;
    const char* state = options.wireframe ? "on" : "off";
    const auto start = Clock::now();
    {
        std::lock_guard<std::mutex> lock(reload_->compileMutex());  // the worker's compiler
        TEXMAP_VK(vkDeviceWaitIdle(ctx_->device()));  // the old renderer goes at the swap
        // Renderer::reload keeps features by the scene alone, so the option needs a new
        // renderer.
        auto next = Renderer::create(*ctx_, *compiler_, renderer_->scene(), options);
        if (!next) {
            report(number + " rejected: wireframe " + state + ": " + next.error().message, true);
            return next.error();
        }
        renderer_ = std::move(next).value();
    }
    char took[64];
    std::snprintf(took, sizeof took, " in %.1f ms", msSince(start));
    report(number + " applied: wireframe " + state + " (polygon mode " +
               (options.wireframe ? "LINE" : "FILL") + "); renderer rebuilt" + took,
           false);
    return publishTargets();
}

void Viewer::printBuilt() const {
    say("built: %s", join(renderer_->featureNames()).c_str());
    for (const LeftOutItem& l : renderer_->leftOut())
        say("left out: %s: %s", l.what.c_str(), l.why.c_str());
}

OverlayText Viewer::overlayText() const {
    OverlayText t;
    const VkExtent2D e = swapchain_->extent();
    t.heading = renderer_->scene().name + "  " + std::to_string(e.width) + "x" +
                std::to_string(e.height) + "  " + ctx_->info().name;
    double sum = 0;
    for (double ms : frameMs_) sum += ms;
    const double ms = frameMs_.empty() ? 0 : sum / double(frameMs_.size());
    char line[160];
    std::snprintf(line, sizeof line, "frame %.1f ms (%.1f FPS), GPU %.2f ms (timestamps)", ms,
                  ms > 0 ? 1000.0 / ms : 0.0, timings_.gpuMs);
    t.stats.push_back(line);
    t.stats.push_back(
        std::string("present ") +
        (swapchain_->presentMode() == VK_PRESENT_MODE_FIFO_KHR ? "FIFO (vsync)" : "without vsync") +
        ", validation " + ctx_->validationState());
    t.built = renderer_->featureNames();
    for (const LeftOutItem& l : renderer_->leftOut()) t.leftOut.push_back(l.what);
    for (const ToggleInfo& toggle : toggles_.available(renderer_->scene()))
        t.toggles.push_back(std::string(1, toggle.key) + "  " + toggle.name + ": " + toggle.state);
    t.toggles.push_back(std::string("W  wireframe: ") +
                        (renderer_->options().wireframe ? "on" : "off"));
    t.message = message_;
    t.messageIsError = messageIsError_;
    return t;
}

}  // namespace texmap::cli
