// texmap view: the scene in a window, with hot reload; and the script the tests drive it with
// (--frames, --screenshot, --resize, --reload-every, --snapshots: view_options.cpp).
#include "view.h"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>

#include "memory_check.h"
#include "viewer.h"

namespace texmap::cli {

int commandViewBench(const Args& a);  // view_bench.cpp

namespace {

constexpr std::chrono::seconds kReloadTimeout{60};
// The soak's memory check: resident memory from this frame on (after the warm-up of lavapipe's
// JIT, the validation layer's tables and the first reloads).
constexpr uint64_t kRssBaselineFrame = 200;
// Growth is the lowest resident memory of the last kRssWindow frames minus the lowest of the
// kRssWindow frames from the baseline on: a transient allocation (a compile in flight, a
// swapchain image being recreated) cannot raise a minimum, a leak raises every later sample.
constexpr uint64_t kRssWindow = 40;

// malloc_trim first: glibc keeps freed memory of its per-thread arenas (the reload worker's
// compiles allocate and free a few MiB each) mapped until trimmed, which would show as growth
// that no leak causes, and varies by up to ~2.5 MiB between runs. After the trim, resident memory
// is what is still allocated (plus the driver's and the layer's mappings).
double residentMiB() {
    malloc_trim(0);
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// What the script does around frame `presented` (0-based, before it is drawn).
void scriptBeforeFrame(const Args& a, Viewer& viewer, uint64_t presented, uint64_t waits) {
    // The i-th key before frame i + 1: the first frame shows the scene as loaded.
    if (presented >= 1 && presented <= a.keys.size()) viewer.pressKey(a.keys[presented - 1]);
    const bool last = a.framesGiven && presented + 1 == uint64_t(a.frames);
    if (last && !a.screenshot.empty()) viewer.screenshot(a.screenshot);
    const bool beforeWait = a.reloadEvery > 0 && (presented + 1) % uint64_t(a.reloadEvery) == 0;
    if (beforeWait && !a.snapshots.empty())
        viewer.screenshot(a.snapshots + "/wait-" + std::to_string(waits) + ".png");
}

Status runLoop(const Args& a, Viewer& viewer) {
    uint64_t waits = 0, waitedAt = 0, scripted = UINT64_MAX;
    bool resizedOnce = false;
    double rssAtBaseline = -1, rssAtEnd = -1;
    while (!viewer.closeRequested()) {
        const uint64_t presented = viewer.presented();
        // A wait after the last frame too: N frames with --reload-every K make N / K reloads.
        if (a.reloadEvery > 0 && presented > 0 && presented % uint64_t(a.reloadEvery) == 0 &&
            waitedAt != presented) {
            waitedAt = presented;
            ++waits;
            TEXMAP_TRY(viewer.waitForReload(kReloadTimeout));
        }
        if (a.framesGiven && presented >= uint64_t(a.frames)) break;
        if (a.resizeWidth > 0 && !resizedOnce && a.framesGiven &&
            presented >= uint64_t(a.frames) / 2) {
            viewer.window().resize(a.resizeWidth, a.resizeHeight);
            resizedOnce = true;
        }
        if (scripted != presented) scriptBeforeFrame(a, viewer, presented, waits);
        scripted = presented;  // once per frame, even when a recreate delays its drawing
        TEXMAP_TRY_ASSIGN(bool drawn, viewer.frame());
        const uint64_t n = viewer.presented();
        if (drawn && n >= kRssBaselineFrame && n < kRssBaselineFrame + kRssWindow)
            rssAtBaseline = std::min(rssAtBaseline < 0 ? 1e30 : rssAtBaseline, residentMiB());
        if (drawn && a.framesGiven && n >= kRssBaselineFrame + kRssWindow &&
            n + kRssWindow > uint64_t(a.frames))
            rssAtEnd = std::min(rssAtEnd < 0 ? 1e30 : rssAtEnd, residentMiB());
    }
    if (rssAtBaseline >= 0 && rssAtEnd >= 0)
        say("resident memory: %.2f MiB at frames %llu-%llu, %.2f MiB at frames %llu-%llu (the "
            "lowest of each; growth %.2f MiB)",
            rssAtBaseline, (unsigned long long)kRssBaselineFrame,
            (unsigned long long)(kRssBaselineFrame + kRssWindow - 1), rssAtEnd,
            (unsigned long long)(a.frames - int(kRssWindow) + 1), (unsigned long long)a.frames,
            rssAtEnd - rssAtBaseline);
    return Ok{};
}

}  // namespace

int commandView(const Args& a) {
    if (a.help) {
        std::fputs(kViewerHelp, stdout);
        return 0;
    }
    if (a.bench) return commandViewBench(a);
    if (a.positional.size() > 1)
        return fail("view takes at most one scene file\n" + std::string(kViewerHelp), kExitUsage);
    if (a.framesGiven && a.keys.size() >= size_t(a.frames))
        return fail("--keys presses one key before each frame after the first: " +
                        std::to_string(a.keys.size()) + " keys need --frames " +
                        std::to_string(a.keys.size() + 1) + " or more",
                    kExitUsage);
    const std::string scene = a.positional.empty()
                                  ? std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/globe.json"
                                  : a.positional[0];
    if (int refused = refuseViewOverLimit(a, scene)) return refused;
    int status = 0;
    uint64_t presented = 0;
    {
        Viewer viewer(a);
        if (auto opened = viewer.open(scene); !opened) return fail(opened.error().message);
        if (auto ran = runLoop(a, viewer); !ran) status = fail(ran.error().message);
        presented = viewer.presented();
        viewer.shutdown();  // what the window drew with goes first: its messages count too
        if (status == 0) status = checkValidation(viewer.context());
        say("closed after %llu frames presented, %llu reloads", (unsigned long long)presented,
            (unsigned long long)viewer.reloads());
        if (viewer.context().validationMessages() == 0)
            say("validation: %s, 0 messages", viewer.context().validationState().c_str());
    }
    return status;
}

}  // namespace texmap::cli
