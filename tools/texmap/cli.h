// The command line's shared pieces: the parsed options, exit statuses, and opening the device with
// the validation layer as asked. Each command lives in its own file (commands.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gpu/device.h"
#include "gpu/renderer.h"
#include "gpu/shaders.h"

namespace texmap::cli {

using Clock = std::chrono::steady_clock;

// When main() started (the `wall` figure).
extern const Clock::time_point gStart;

constexpr int kExitError = 1, kExitUsage = 2, kExitValidation = 3;

extern const char* const kUsage;

struct Args {
    std::vector<std::string> positional;
    int width = 1280, height = 720;
    std::string out;
    int spp = 1;
    int frames = 1;
    int threads = 0;
    std::string device;
    int validate = -1;  // -1 = the default (required; the benchmarks: off), 0 = off, 1 = required
    std::vector<std::string> overrides;
    std::string shaders;
    std::string cache;
    std::string diff;
    double threshold = 2.0;
    bool discontinuities = true;
    std::vector<std::string> defects;
    bool soup = false;       // --soup: every mesh drawn un-indexed, three vertices per triangle
    bool wireframe = false;  // --wireframe: the surfaces drawn as lines (RendererOptions)
    RenderPath path = RenderPath::Raster;  // --path raster|compute (gpu/render_path.h)
    bool check = false;  // render --check: the error against the CPU reference (render_check.h)
    // The viewer and hot reload (view.h): texmap view, texmap render --watch.
    bool framesGiven = false;               // --frames was given (the viewer then stops after them)
    bool watch = false;                     // --watch
    bool vsync = true;                      // --no-vsync
    bool overlay = true;                    // --no-overlay
    bool syncValidation = false;            // --sync-validation
    bool bench = false;                     // view --bench
    bool help = false;                      // view --help
    std::string screenshot;                 // --screenshot FILE
    int resizeWidth = 0, resizeHeight = 0;  // --resize WxH
    std::string keys;                       // --keys KEYS (upper case)
    int reloadEvery = 0;                    // --reload-every K
    std::string snapshots;                  // --snapshots DIR
    uint64_t memoryLimit = 0;  // --memory-limit SIZE; 0: the available memory (memory_check.h)
};

Result<Args> parseArgs(int argc, char** argv);
// The viewer's options (view_options.cpp): true if argv[i] was one (i then points at its last
// word), false if not, an error for a bad value.
Result<bool> parseViewerOption(const std::string& arg, int& i, int argc, char** argv, Args& a);
double elapsedMs(Clock::time_point since);
// Prints "texmap: message" to stderr and returns `code`.
int fail(const std::string& message, int code = kExitError);
int samplesPerAxis(const Args& a);

struct Gpu {
    std::unique_ptr<Context> context;
    std::unique_ptr<ShaderCompiler> compiler;
};
Result<Gpu> openGpu(const Args& a);
void printDevice(const Context& ctx);
// A benchmark's device: validation off unless --validate (the layer's overhead is not part of the
// figures; `a.validate` is updated), then the device and driver line and LP_NUM_THREADS, printed
// whether it is set or not (the benchmarks' figures depend on it).
Result<Gpu> openBenchmarkGpu(Args& a);
// kExitValidation (after printing the count) when the layer reported anything, else 0.
int checkValidation(const Context& ctx);
RendererOptions rendererOptions(const Args& a);

}  // namespace texmap::cli
