// texmap render --watch: renders the scene headless and writes the image, then again on every
// change of a shader its pipelines were built from or of the scene file (the same hot reload as
// the viewer: compiled off the main thread, applied between renders). A change that does not
// compile or parse is reported with its file and line, and the last good image stays. Runs until
// interrupted (Ctrl-C, SIGTERM), then exits 0, or 3 if the validation layer reported anything.
#include <csignal>
#include <cstdio>

#include "commands.h"
#include "core/frame.h"
#include "gpu/capture.h"
#include "hot_reload.h"
#include "memory_check.h"
#include "view.h"

namespace texmap::cli {

namespace {

volatile std::sig_atomic_t gStop = 0;

void onSignal(int) {
    gStop = 1;
}

void note(const std::string& line) {
    std::printf("texmap render --watch: %s\n", line.c_str());
    std::fflush(stdout);
}

struct Watched {
    const Args& args;
    std::string out;
    Context& ctx;
    Renderer& renderer;
    int renders = 0;
};

// Renders with the scene's camera and writes the image (not when the layer reported anything).
void renderAndWrite(Watched& w) {
    const CaptureOptions options{w.args.width, w.args.height, samplesPerAxis(w.args)};
    RenderTimings t;
    auto frame = captureFrame(w.renderer, options, &t);
    if (!frame) return note("render failed: " + frame.error().message);
    if (w.ctx.validationMessages() > 0) return note("validation messages: nothing written");
    if (auto written = writeCapture(w.out, *frame); !written) return note(written.error().message);
    char line[64];
    std::snprintf(line, sizeof line, " (render %d, gpu %.2f ms)", ++w.renders, t.gpuMs);
    note("wrote " + w.out + line);
}

// Applies one hot reload outcome; true when the image should be rendered again.
bool apply(Watched& w, HotReload& reload, ReloadOutcome& o) {
    bool changed = false;
    std::lock_guard<std::mutex> lock(reload.compileMutex());
    if (o.scene) {
        if (!*o.scene) {
            note("scene error, the last good image stays:\n" + o.scene->error().message);
        } else if (auto r = w.renderer.reload(**o.scene); !r) {
            note("scene error, the last good image stays:\n" + r.error().message);
        } else {
            std::string rebuilt;
            for (const std::string& f : r->rebuilt) rebuilt += (rebuilt.empty() ? "" : ", ") + f;
            note("scene reloaded (rebuilt " + (rebuilt.empty() ? "nothing" : rebuilt) + ")");
            changed = true;
        }
    }
    if (o.shaders) {
        if (!*o.shaders) {
            note("shader error, the last good image stays:\n" + o.shaders->error().message);
        } else if (auto s = w.renderer.rebuildPipelines(**o.shaders); !s) {
            note("pipeline error, the last good image stays:\n" + s.error().message);
        } else {
            note("shaders rebuilt");
            changed = true;
        }
    }
    return changed;
}

}  // namespace

int commandRenderWatch(const Args& a) {
    if (a.positional.size() != 1)
        return fail("render --watch takes one scene file\n" + std::string(kUsage), kExitUsage);
    auto scene = loadScene(a.positional[0], a.overrides);
    if (!scene) return fail(scene.error().message);
    if (int refused = refuseOverLimit(a, gpuFrameEstimate(a, *scene),
                                      describeRequest("render --watch", a.positional[0], a)))
        return refused;
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    printDevice(*gpu->context);
    auto renderer = Renderer::create(*gpu->context, *gpu->compiler, *scene, rendererOptions(a));
    if (!renderer) return fail(renderer.error().message);
    Watched w{a, a.out.empty() ? "out/" + scene->name + ".png" : a.out, *gpu->context, **renderer};
    renderAndWrite(w);
    auto reload = HotReload::start(*gpu->compiler, std::chrono::milliseconds(30));
    if (!reload) return fail(reload.error().message);
    auto publish = [&] {
        return (*reload)->setTargets(
            {w.renderer.shaderSources(), w.renderer.shaderFiles(), a.positional[0], a.overrides});
    };
    if (auto watched = publish(); !watched) return fail(watched.error().message);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    note("watching " + std::to_string(w.renderer.shaderFiles().size()) + " shader files and " +
         a.positional[0] + " (Ctrl-C ends)");
    while (!gStop) {
        auto outcome = (*reload)->take(std::chrono::milliseconds(100));
        if (!outcome) continue;
        if (apply(w, **reload, *outcome)) {
            renderAndWrite(w);
            if (auto watched = publish(); !watched) note(watched.error().message);
        }
    }
    reload->reset();
    note("stopped after " + std::to_string(w.renders) + " renders");
    return checkValidation(*gpu->context);
}

}  // namespace texmap::cli
