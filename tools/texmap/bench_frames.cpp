#include "bench_frames.h"

#include "bench_rows.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "core/scene.h"
#include "gpu/render_target.h"
#include "gpu/renderer.h"
#include "gpu/resources.h"
#include "memory_check.h"

namespace texmap::cli {

namespace {

const std::string kBenchScenes = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/bench/";
constexpr int kDefaultFrames = 100;
constexpr int kWarmUpFrames = 10;  // lavapipe compiles each shader at its first draw (JIT)
constexpr double kDefaultGlmark2Seconds = 2.0;
// The same software rasterizer threads for both programs (README, "Performance notes").
constexpr const char* kDefaultLpThreads = "2";

struct Settings {
    int width = 800, height = 600;
    int frames = kDefaultFrames;
    int warmUp = kWarmUpFrames;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    bool glmark2 = true;
    double glmark2Seconds = kDefaultGlmark2Seconds;
    std::string only;  // --row TEXT: the rows whose name contains TEXT (profiling one row)
};

// Median and the 10th and 90th percentiles (nearest rank) of a sample.
struct Spread {
    double median = 0, p10 = 0, p90 = 0;
};

Spread spread(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[size_t(q * double(v.size() - 1) + 0.5)]; };
    return v.empty() ? Spread{} : Spread{at(0.5), at(0.1), at(0.9)};
}

struct RowTimes {
    Spread gpu, submitWait, frame;
};

// N frames of the row's scene into an offscreen target without read-back, after the warm-up
// frames: what a viewer's loop does per frame (uniforms, recording, one submission, the fence),
// without timestamps (the frame column and the ratio: a viewer reads its GPU time on few frames,
// and lavapipe's timestamps cost 0.07-0.1 ms a frame); then N frames with them (the gpu and
// submit->fence columns).
Result<RowTimes> timeRow(Context& ctx, ShaderCompiler& compiler, const Row& row,
                         const Settings& s) {
    TEXMAP_TRY_ASSIGN(Scene scene, loadScene(kBenchScenes + row.file, row.overrides));
    RendererOptions options;
    options.colorFormat = s.format;
    TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> renderer,
                      Renderer::create(ctx, compiler, scene, options));
    TEXMAP_TRY_ASSIGN(std::unique_ptr<OffscreenTarget> target,
                      OffscreenTarget::create(ctx, uint32_t(s.width), uint32_t(s.height), s.format,
                                              options.depthFormat, false));
    const FrameInputs inputs{scene.camera};
    for (int i = 0; i < s.warmUp; ++i) TEXMAP_TRY(renderer->render(inputs, *target));
    std::vector<double> gpu, submitWait, frame;
    for (int i = 0; i < s.frames; ++i) {
        const auto start = Clock::now();
        TEXMAP_TRY(renderer->render(inputs, *target));
        frame.push_back(elapsedMs(start));
    }
    for (int i = 0; i < s.frames; ++i) {
        RenderTimings t;
        TEXMAP_TRY(renderer->render(inputs, *target, &t));
        gpu.push_back(t.gpuMs);
        submitWait.push_back(t.submitWaitMs);
    }
    return RowTimes{spread(gpu), spread(submitWait), spread(frame)};
}

// --- glmark2 beside it -------------------------------------------------------------------------

// An executable on PATH (or the path itself, when it has a slash); empty when there is none.
std::string findExecutable(const std::string& name) {
    if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    for (size_t start = 0; start <= dirs.size();) {
        size_t end = dirs.find(':', start);
        if (end == std::string::npos) end = dirs.size();
        const std::string candidate = dirs.substr(start, end - start) + "/" + name;
        if (access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return "";
}

std::string run(const std::string& command) {
    std::string out;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return out;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
    pclose(pipe);
    return out;
}

// The text after `key` up to the end of its line, trimmed; empty when absent.
std::string lineAfter(const std::string& text, const std::string& key) {
    const size_t at = text.find(key);
    if (at == std::string::npos) return "";
    size_t begin = at + key.size(), end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    while (begin < end && text[begin] == ' ') ++begin;
    return text.substr(begin, end - begin);
}

// The last non-empty line of `text` (what a failing glmark2 said last).
std::string lastLine(const std::string& text) {
    const size_t end = text.find_last_not_of('\n');
    if (end == std::string::npos) return "";
    const size_t newline = text.rfind('\n', end);
    const size_t begin = newline == std::string::npos ? 0 : newline + 1;
    return text.substr(begin, end + 1 - begin);
}

struct Glmark2 {
    std::string binary, xvfbRun;  // empty: not installed
    std::string version, renderer, glVersion;
    std::string missing;  // why no glmark2 row can run (empty: it can)
};

Glmark2 findGlmark2(const Settings& s) {
    Glmark2 g;
    if (!s.glmark2) {
        g.missing = "not run (--no-glmark2)";
        return g;
    }
    const char* named = std::getenv("TEXMAP_GLMARK2");
    g.binary = findExecutable(named && *named ? named : "glmark2");
    g.xvfbRun = findExecutable("xvfb-run");
    if (g.binary.empty())
        g.missing = "glmark2 is not installed (Debian package glmark2-x11)";
    else if (g.xvfbRun.empty())
        g.missing = "xvfb-run is not installed (Debian package xvfb); glmark2 needs an X server";
    return g;
}

// The running processes named Xvfb (from /proc/PID/comm).
std::set<std::string> xvfbProcesses() {
    std::set<std::string> found;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
        const std::string pid = entry.path().filename().string();
        if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
        std::ifstream comm(entry.path() / "comm");
        std::string name;
        if (std::getline(comm, name) && name == "Xvfb") found.insert(pid);
    }
    return found;
}

// xvfb-run returns once glmark2 has exited, having sent its X server the signal to quit without
// waiting for it: seen here, the Xvfb process stayed up to 1-3 s longer, when the next texmap row
// is being timed. The next row waits until the servers this run started are gone (at most
// kXvfbExitWait), so that it never shares the cores with one (in two interleaved runs with and
// without the wait the rows' times did not differ beyond their spread).
constexpr std::chrono::seconds kXvfbExitWait{10};

void waitForNewXvfbToExit(const std::set<std::string>& before) {
    const auto deadline = Clock::now() + kXvfbExitWait;
    for (;;) {
        bool lingering = false;
        for (const std::string& pid : xvfbProcesses()) lingering = lingering || !before.count(pid);
        if (!lingering || Clock::now() > deadline) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

// glmark2's frame time for one benchmark ("FPS: N FrameTime: X ms"), or a negative value when
// its output has none; the first run also records the version and the GL renderer.
double runGlmark2(Glmark2& g, const Settings& s, const std::string& benchmark,
                  std::string& output) {
    char duration[32];
    std::snprintf(duration, sizeof duration, ":duration=%g", s.glmark2Seconds);
    const bool waitForServer = s.frames > 1;  // not the short version (ctest)
    const std::set<std::string> serversBefore =
        waitForServer ? xvfbProcesses() : std::set<std::string>{};
    output =
        run("'" + g.xvfbRun + "' -a '" + g.binary + "' --off-screen -s " + std::to_string(s.width) +
            "x" + std::to_string(s.height) + " -b '" + benchmark + duration + "'");
    if (waitForServer) waitForNewXvfbToExit(serversBefore);
    if (g.renderer.empty()) {
        g.renderer = lineAfter(output, "GL_RENDERER:");
        g.glVersion = lineAfter(output, "GL_VERSION:");
        const std::string banner = lineAfter(output, "glmark2 ");
        g.version = banner.empty() ? "" : "glmark2 " + banner;
    }
    const std::string frameTime = lineAfter(output, "FrameTime:");
    char* end = nullptr;
    const double ms = std::strtod(frameTime.c_str(), &end);
    return end != frameTime.c_str() && ms > 0 ? ms : -1.0;
}

// --- the table ---------------------------------------------------------------------------------

std::string cell(const Spread& s) {
    char text[64];
    std::snprintf(text, sizeof text, "%7.3f (%.3f-%.3f)", s.median, s.p10, s.p90);
    return text;
}

void printHeader(const Settings& s, const Glmark2& g) {
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf(
        "bench frames: %dx%d, %d timed frames per row after %d warm-up frames, target %s "
        "without read-back; LP_NUM_THREADS=%s\n",
        s.width, s.height, s.frames, s.warmUp, formatName(s.format), threads ? threads : "?");
    if (g.missing.empty())
        std::printf("glmark2: xvfb-run -a %s --off-screen -s %dx%d -b BENCHMARK:duration=%g\n",
                    g.binary.c_str(), s.width, s.height, s.glmark2Seconds);
    else
        std::printf("glmark2: %s\n", g.missing.c_str());
    std::printf(
        "times in ms: median (10th-90th percentile); gpu = timestamps around the draws, "
        "submit->fence = host time from vkQueueSubmit to the fence (both from N frames with "
        "timestamps), frame = host time of one loop iteration (uniforms, recording, submit, "
        "wait) from N frames without timestamps; ratio = texmap frame / glmark2 FrameTime\n");
    std::printf("%-24s %-26s %-26s %-26s %10s %7s  %s\n", "row", "gpu", "submit->fence", "frame",
                "glmark2", "ratio", "glmark2 benchmark");
}

// "0.57" or why there is no glmark2 time for the row.
void printRow(const Row& row, const RowTimes& t, double glmark2Ms, const std::string& why) {
    std::printf("%-24s %-26s %-26s %-26s ", row.name, cell(t.gpu).c_str(),
                cell(t.submitWait).c_str(), cell(t.frame).c_str());
    if (glmark2Ms > 0)
        std::printf("%10.3f %7.2f  %s\n", glmark2Ms, t.frame.median / glmark2Ms, row.glmark2);
    else
        std::printf("%10s %7s  %s: %s\n", "-", "-", row.glmark2, why.c_str());
    std::fflush(stdout);
}

void printLegend(const std::vector<Row>& all) {
    std::printf("\nrows (assets/scenes/bench/, with --set overrides):\n");
    for (const Row& row : all) {
        std::printf("  %-24s %s", row.name, row.file);
        for (const std::string& o : row.overrides) std::printf(" --set '%s'", o.c_str());
        std::printf("\n");
    }
}

Status runTable(Context& ctx, ShaderCompiler& compiler, const Settings& s) {
    Glmark2 g = findGlmark2(s);
    printHeader(s, g);
    const std::vector<Row> all = benchRows();
    for (const Row& row : all) {
        if (std::string(row.name).find(s.only) == std::string::npos) continue;
        TEXMAP_TRY_ASSIGN(RowTimes t, timeRow(ctx, compiler, row, s));
        double glmark2Ms = -1.0;
        std::string why = g.missing, output;
        if (g.missing.empty()) {
            glmark2Ms = runGlmark2(g, s, row.glmark2, output);
            if (glmark2Ms < 0)
                why = "missing: glmark2 printed no FrameTime (its last line: \"" +
                      lastLine(output) + "\")";
        }
        printRow(row, t, glmark2Ms, why);
    }
    if (g.missing.empty())
        std::printf("glmark2 version: %s; GL_RENDERER %s; GL_VERSION %s\n", g.version.c_str(),
                    g.renderer.c_str(), g.glVersion.c_str());
    printLegend(all);
    return Ok{};
}

// The options of this benchmark alone, taken out of argv; the rest goes to parseArgs.
Result<Settings> takeOwnOptions(int argc, char** argv, std::vector<char*>& rest) {
    Settings s;
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> Result<std::string> {
            if (i + 1 >= argc) return makeError(arg + " needs a value");
            return std::string(argv[++i]);
        };
        if (arg == "--no-glmark2") {
            s.glmark2 = false;
        } else if (arg == "--glmark2-seconds") {
            TEXMAP_TRY_ASSIGN(std::string v, value());
            s.glmark2Seconds = std::strtod(v.c_str(), nullptr);
            if (!(s.glmark2Seconds > 0)) return makeError("--glmark2-seconds expects seconds > 0");
        } else if (arg == "--row") {
            TEXMAP_TRY_ASSIGN(s.only, value());
        } else if (arg == "--target") {
            TEXMAP_TRY_ASSIGN(std::string v, value());
            if (v == "rgba8")
                s.format = VK_FORMAT_R8G8B8A8_UNORM;
            else if (v == "rgba32f")
                s.format = VK_FORMAT_R32G32B32A32_SFLOAT;
            else
                return makeError("--target expects rgba8 or rgba32f, got \"" + v + "\"");
        } else {
            rest.push_back(argv[i]);
        }
    }
    return s;
}

}  // namespace

bool isFramesCommand(const std::string& subcommand) {
    return subcommand == "frames";
}

int commandBenchFrames(int argc, char** argv) {
    for (int i = 3; i < argc; ++i)
        if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        }
    std::vector<char*> rest;
    auto settings = takeOwnOptions(argc, argv, rest);
    if (!settings) return fail(settings.error().message + "\n" + kUsage, kExitUsage);
    auto args = parseArgs(int(rest.size()), rest.data());
    if (!args) return fail(args.error().message + "\n" + kUsage, kExitUsage);
    Settings s = *settings;
    Args a = *args;
    if (a.positional.size() != 1)
        return fail("bench frames takes no scene\n" + std::string(kUsage), kExitUsage);
    bool sizeGiven = false;
    for (char* word : rest) sizeGiven = sizeGiven || std::string(word) == "--size";
    if (sizeGiven) {
        s.width = a.width;
        s.height = a.height;
    }
    if (a.framesGiven) s.frames = a.frames;
    s.warmUp = s.frames > 1 ? kWarmUpFrames : 0;  // --frames 1: the short version (ctest)
    if (a.validate == -1) a.validate = 0;         // the layer's overhead is not part of the figure
    Args sized = a;  // the rows' frames against the memory limit (memory_check.h)
    sized.width = s.width;
    sized.height = s.height;
    if (int refused = refuseBenchOverLimit(sized, "frames")) return refused;
    setenv("LP_NUM_THREADS", kDefaultLpThreads, 0);  // unless the caller fixed it
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    printDevice(*gpu->context);
    if (Status status = runTable(*gpu->context, *gpu->compiler, s); !status)
        return fail("bench frames: " + status.error().message);
    return checkValidation(*gpu->context);
}

}  // namespace texmap::cli
