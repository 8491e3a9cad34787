// texmap: render, reference, compare, explain, devices. See README.md for the commands.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bench_filtering.h"
#include "core/compare.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "core/texture_image.h"
#include "gpu/device.h"
#include "gpu/noise_probe.h"
#include "gpu/renderer.h"
#include "gpu/shaders.h"
#include "reference/noise.h"
#include "reference/reference.h"

namespace {

using namespace texmap;
using Clock = std::chrono::steady_clock;

const Clock::time_point gStart = Clock::now();

constexpr int kExitError = 1, kExitUsage = 2, kExitValidation = 3;

const char* kUsage = R"(usage:
  texmap render SCENE [--size WxH] [--out FILE.png|.exr] [--spp N] [--frames N] [common options]
  texmap reference SCENE [--size WxH] [--out FILE.exr|.png] [--spp N] [--threads N] [--set KEY=VALUE]
  texmap compare ACTUAL EXPECTED [--threshold T] [--diff FILE] [--no-discontinuities]
  texmap explain SCENE [common options]
  texmap devices
  texmap bench noise [--size WxH] [--device D]   (benchmark; validation off unless --validate)
  texmap bench filtering [--size WxH] [--device D]   (WxH lookups, default 2048x2048; likewise)
common options:
  --device NAME|INDEX   Vulkan device (default: the CPU device, lavapipe, else the first)
  --validate            require VK_LAYER_KHRONOS_validation (default: on when installed)
  --no-validate         run without the validation layer (benchmarks)
  --set KEY=VALUE       override a scene value, e.g. --set objects.0.material.blend=hard
  --shaders DIR         GLSL source directory (default: TEXMAP_SHADER_DIR or the source tree)
  --cache DIR           SPIR-V cache directory (default: TEXMAP_CACHE_DIR or ~/.cache/texmap/spirv)
--spp N takes a square (1, 4, 9, 16, ...): the frame is rendered sqrt(N) times larger per axis and
box-filtered. --threshold is in 1/255 units of the sRGB-encoded value (default 2).
)";

struct Args {
    std::vector<std::string> positional;
    int width = 1280, height = 720;
    std::string out;
    int spp = 1;
    int frames = 1;
    int threads = 0;
    std::string device;
    int validate = -1;  // -1 = when installed, 0 = off, 1 = required
    std::vector<std::string> overrides;
    std::string shaders;
    std::string cache;
    std::string diff;
    double threshold = 2.0;
    bool discontinuities = true;
};

double elapsedMs(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

int fail(const std::string& message, int code = kExitError) {
    std::fprintf(stderr, "texmap: %s\n", message.c_str());
    return code;
}

bool parseInt(const std::string& s, int& out) {
    char* end = nullptr;
    long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || v <= 0 || v > 1 << 20) return false;
    out = int(v);
    return true;
}

Result<Args> parseArgs(int argc, char** argv) {
    Args a;
    for (int i = 2; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&](const char* name) -> Result<std::string> {
            if (i + 1 >= argc) return makeError(std::string(name) + " needs a value");
            return std::string(argv[++i]);
        };
        if (arg == "--size") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--size"));
            size_t x = v.find('x');
            if (x == std::string::npos || !parseInt(v.substr(0, x), a.width) ||
                !parseInt(v.substr(x + 1), a.height))
                return makeError("--size expects WxH with positive integers, got \"" + v + "\"");
        } else if (arg == "--out") {
            TEXMAP_TRY_ASSIGN(a.out, value("--out"));
        } else if (arg == "--spp") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--spp"));
            int k = 0;
            if (!parseInt(v, a.spp) || (k = int(std::lround(std::sqrt(a.spp))), k * k != a.spp))
                return makeError(
                    "--spp expects a square number of samples (1, 4, 9, 16, ...), got \"" + v +
                    "\"");
        } else if (arg == "--frames") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--frames"));
            if (!parseInt(v, a.frames)) return makeError("--frames expects a positive integer");
        } else if (arg == "--threads") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--threads"));
            if (!parseInt(v, a.threads)) return makeError("--threads expects a positive integer");
        } else if (arg == "--device") {
            TEXMAP_TRY_ASSIGN(a.device, value("--device"));
        } else if (arg == "--validate") {
            a.validate = 1;
        } else if (arg == "--no-validate") {
            a.validate = 0;
        } else if (arg == "--set") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--set"));
            a.overrides.push_back(v);
        } else if (arg == "--shaders") {
            TEXMAP_TRY_ASSIGN(a.shaders, value("--shaders"));
        } else if (arg == "--cache") {
            TEXMAP_TRY_ASSIGN(a.cache, value("--cache"));
        } else if (arg == "--diff") {
            TEXMAP_TRY_ASSIGN(a.diff, value("--diff"));
        } else if (arg == "--threshold") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--threshold"));
            char* end = nullptr;
            a.threshold = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end || !(a.threshold >= 0))
                return makeError("--threshold expects a number >= 0");
        } else if (arg == "--no-discontinuities") {
            a.discontinuities = false;
        } else if (arg.rfind("--", 0) == 0) {
            return makeError("unknown option " + arg);
        } else {
            a.positional.push_back(arg);
        }
    }
    return a;
}

int samplesPerAxis(const Args& a) {
    return int(std::lround(std::sqrt(a.spp)));
}

struct Gpu {
    std::unique_ptr<Context> context;
    std::unique_ptr<ShaderCompiler> compiler;
};

Result<Gpu> openGpu(const Args& a) {
    DeviceOptions options;
    options.device = a.device;
    options.validate = a.validate != 0;
    Gpu gpu;
    TEXMAP_TRY_ASSIGN(gpu.context, Context::create(options));
    if (a.validate == 1 && !gpu.context->validationEnabled())
        return makeError("--validate: VK_LAYER_KHRONOS_validation is " +
                         gpu.context->validationState());
    gpu.compiler = std::make_unique<ShaderCompiler>(
        a.shaders.empty() ? ShaderCompiler::defaultShaderDir() : a.shaders,
        a.cache.empty() ? ShaderCompiler::defaultCacheDir() : a.cache);
    return gpu;
}

void printDevice(const Context& ctx) {
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("device: %s (%s), driver %s, validation %s%s%s\n", ctx.info().name.c_str(),
                ctx.info().type.c_str(), ctx.info().driver.c_str(), ctx.validationState().c_str(),
                threads ? ", LP_NUM_THREADS=" : "", threads ? threads : "");
}

int checkValidation(const Context& ctx) {
    if (ctx.validationMessages() == 0) return 0;
    std::fprintf(stderr, "texmap: the validation layer reported %llu message(s)\n",
                 (unsigned long long)ctx.validationMessages());
    return kExitValidation;
}

int commandRender(const Args& a) {
    if (a.positional.size() != 1)
        return fail("render takes one scene file\n" + std::string(kUsage), kExitUsage);
    auto scene = loadScene(a.positional[0], a.overrides);
    if (!scene) return fail(scene.error().message);
    const std::string out = a.out.empty() ? "out/" + scene->name + ".png" : a.out;
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    printDevice(*gpu->context);
    const auto buildStart = Clock::now();
    auto renderer = Renderer::create(*gpu->context, *gpu->compiler, *scene);
    if (!renderer) return fail(renderer.error().message);
    const double buildMs = elapsedMs(buildStart);
    RenderOptions options{a.width, a.height, samplesPerAxis(a)};
    Result<Frame> frame = makeError("no frame rendered");
    for (int i = 0; i < a.frames; ++i) {
        RenderTimings t;
        const auto frameStart = Clock::now();
        frame = (*renderer)->render(options, &t);
        if (!frame) return fail(frame.error().message);
        std::printf(
            "frame %d: gpu %.3f ms (timestamps, draws), readback copy %.3f ms, submit+wait %.3f "
            "ms, host %.3f ms%s\n",
            i + 1, t.gpuMs, t.readbackMs, t.submitWaitMs, elapsedMs(frameStart),
            i == 0 ? " (first use: includes lavapipe's shader JIT)" : "");
    }
    // A frame rendered with validation messages is not trusted: report them and write nothing.
    if (int status = checkValidation(*gpu->context); status != 0) return status;
    if (auto written = writeFrame(out, *frame); !written) return fail(written.error().message);
    std::printf("scene %s: %dx%d, %d spp, built in %.1f ms\n", scene->path.c_str(), a.width,
                a.height, a.spp, buildMs);
    std::printf("wrote %s\n", out.c_str());
    std::printf("wall %.1f ms (main() to file written)\n", elapsedMs(gStart));
    return checkValidation(*gpu->context);
}

int commandReference(const Args& a) {
    if (a.positional.size() != 1)
        return fail("reference takes one scene file\n" + std::string(kUsage), kExitUsage);
    auto scene = loadScene(a.positional[0], a.overrides);
    if (!scene) return fail(scene.error().message);
    const std::string out = a.out.empty() ? "out/" + scene->name + ".ref.exr" : a.out;
    Frame environment;
    reference::Options options;
    options.width = a.width;
    options.height = a.height;
    options.samplesPerAxis = samplesPerAxis(a);
    options.threads = a.threads;
    if (!scene->environment.image.empty()) {
        auto image = loadTextureImage(scene->environment.image, ColorRole::Color);
        if (!image) return fail(image.error().message);
        environment = textureToLinearFrame(*image);
        options.environment = &environment;
    }
    const auto start = Clock::now();
    auto frame = reference::render(*scene, options);
    if (!frame) return fail(frame.error().message);
    const double ms = elapsedMs(start);
    if (auto written = writeFrame(out, *frame); !written) return fail(written.error().message);
    std::printf("reference %s: %dx%d, %d spp, %u threads, %.1f ms\nwrote %s\n", scene->path.c_str(),
                a.width, a.height, a.spp,
                a.threads ? unsigned(a.threads) : std::thread::hardware_concurrency(), ms,
                out.c_str());
    return 0;
}

int commandCompare(const Args& a) {
    if (a.positional.size() != 2)
        return fail("compare takes two images\n" + std::string(kUsage), kExitUsage);
    auto actual = readFrame(a.positional[0]);
    if (!actual) return fail(actual.error().message);
    auto expected = readFrame(a.positional[1]);
    if (!expected) return fail(expected.error().message);
    CompareOptions options;
    options.threshold = a.threshold / 255.0;
    options.acceptDiscontinuities = a.discontinuities;
    Frame diff;
    auto stats = compareFrames(*actual, *expected, options, &diff);
    if (!stats) return fail(stats.error().message);
    std::printf("%s\n", formatStats(*stats, options).c_str());
    const std::string diffPath =
        a.diff.empty()
            ? (std::filesystem::path(a.positional[0]).replace_extension("").string() + ".diff.png")
            : a.diff;
    if (auto written = writeFrame(diffPath, diff); !written) return fail(written.error().message);
    std::printf("diff image: %s\n", diffPath.c_str());
    return stats->failing == 0 ? 0 : kExitError;
}

int commandExplain(const Args& a) {
    if (a.positional.size() != 1)
        return fail("explain takes one scene file\n" + std::string(kUsage), kExitUsage);
    auto scene = loadScene(a.positional[0], a.overrides);
    if (!scene) return fail(scene.error().message);
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    auto renderer = Renderer::create(*gpu->context, *gpu->compiler, *scene);
    if (!renderer) return fail(renderer.error().message);
    std::printf("scene %s: %zu objects, %zu materials, %zu lights\n", scene->path.c_str(),
                scene->objects.size(), scene->materials.size(), scene->lights.size());
    printDevice(*gpu->context);
    std::printf("\nbuilt:\n");
    for (const BuiltItem& b : (*renderer)->built())
        std::printf("  %-20s %-44s %s\n", builtKindName(b.kind), b.name.c_str(), b.detail.c_str());
    std::printf("\nleft out:\n");
    for (const LeftOutItem& l : (*renderer)->leftOut())
        std::printf("  %s: %s\n", l.what.c_str(), l.why.c_str());
    return checkValidation(*gpu->context);
}

std::string formatNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2g", v);
    return buf;
}

// texmap bench noise: samples/s of the lecture's noise on the CPU reference (one thread, all
// threads) and in compute shaders (per-sample evaluation in several shapes, and the baked
// strategy's trilinear lookup), side by side in one run on the same grid.
int commandBenchNoise(Args a) {
    if (a.validate == -1) a.validate = 0;  // the layer's overhead is not part of the figure
    if (a.width == 1280 && a.height == 720) a.width = a.height = 2048;
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    printDevice(*gpu->context);
    const char* lpThreads = std::getenv("LP_NUM_THREADS");
    const unsigned cpuThreads = std::max(1u, std::thread::hardware_concurrency());
    std::printf(
        "grid %dx%d at spacing 1/64 (q up to %.0f), z = 0.37; LP_NUM_THREADS=%s; CPU threads "
        "%u\n\n",
        a.width, a.height, a.width / 64.0, lpThreads ? lpThreads : "(unset: all cores)",
        cpuThreads);
    const double spacing = 1.0 / 64.0, z = 0.37;
    const NoiseTables tables = makeNoiseTables(0);
    std::vector<float> cpuValues(size_t(a.width) * a.height);
    auto timeCpu = [&](int threads) {
        double best = 1e30;
        for (int r = 0; r < 3; ++r) {
            const auto start = Clock::now();
            reference::perlinNoiseGrid(tables, reference::NoiseWeight::Hermite, a.width, a.height,
                                       z, spacing, cpuValues.data(), threads);
            best = std::min(best, elapsedMs(start));
        }
        return best;
    };
    const double cpu1 = timeCpu(1), cpuAll = timeCpu(int(cpuThreads));
    const double samples = double(a.width) * a.height;
    const double base = samples / (cpu1 * 1e-3);
    std::printf("%-52s %10s %12s %8s %10s\n", "variant", "time ms", "Msamples/s", "x 1-thr",
                "cold ms");
    std::printf("%-52s %10.2f %12.1f %8.2f %10s\n", "CPU reference (double), 1 thread", cpu1,
                base / 1e6, 1.0, "-");
    std::printf("%-52s %10.2f %12.1f %8.2f %10s\n",
                ("CPU reference (double), " + std::to_string(cpuThreads) + " threads").c_str(),
                cpuAll, samples / (cpuAll * 1e-3) / 1e6, cpu1 / cpuAll, "-");
    struct Variant {
        const char* name;
        NoiseProbeOptions options;
        bool baked;
    };
    struct Shape {
        bool quintic = false, ssbo = false, shared = false, unfolded = false, pInW = false,
             pWide = false, textures = false;
        uint32_t gx = 64, gy = 1;
    };
    auto options = [](Shape shape) {
        NoiseProbeOptions o;
        o.quintic = shape.quintic;
        o.tablesInStorageBuffer = shape.ssbo;
        o.tablesInSharedMemory = shape.shared;
        o.unfolded = shape.unfolded;
        o.pInTableW = shape.pInW;
        o.pWide = shape.pWide;
        o.tablesInTextures = shape.textures;
        o.groupX = shape.gx;
        o.groupY = shape.gy;
        return o;
    };
    const Variant variants[] = {
        {"GPU, Hermite, as taught: G[P[.]] 2 lookups, UBO, 64x1", options({.unfolded = true}),
         false},
        {"GPU, Hermite, folded G[P[.]] table, UBO, 64x1 (default)", options({}), false},
        {"GPU, Hermite, folded, P in the table's w", options({.pInW = true}), false},
        {"GPU, Hermite, folded, P one per 16 bytes", options({.pWide = true}), false},
        {"GPU, Hermite, default, group 8x8", options({.gx = 8, .gy = 8}), false},
        {"GPU, Hermite, default, group 256x1", options({.gx = 256}), false},
        {"GPU, Hermite, default, tables as textures (texelFetch)", options({.textures = true}),
         false},
        {"GPU, Hermite, default, tables in SSBO", options({.ssbo = true}), false},
        {"GPU, Hermite, default, shared memory, 64x1", options({.shared = true}), false},
        {"GPU, Hermite, default, shared memory, 256x1", options({.shared = true, .gx = 256}),
         false},
        {"GPU, quintic, default", options({.quintic = true}), false},
        {"GPU baked: trilinear lookup of a 64^3 R32F texture", options({}), true},
        {"GPU floor: store q.x + q.y only (no noise)", options({}), true},
    };
    for (const Variant& v : variants) {
        auto probe = NoiseProbe::create(*gpu->context, *gpu->compiler, v.options);
        if (!probe) return fail(probe.error().message);
        GridTiming cold;
        std::vector<float> values;
        const bool floor = std::string(v.name).find("floor") != std::string::npos;
        const auto work = floor     ? NoiseProbe::GridWork::StoreOnly
                          : v.baked ? NoiseProbe::GridWork::BakedLookup
                                    : NoiseProbe::GridWork::Noise;
        auto t = (*probe)->timeGrid(a.width, a.height, spacing, z, work, 5, &cold, &values);
        if (!t) return fail(t.error().message);
        double rms = 0;
        if (!v.baked && !v.options.quintic) {
            for (size_t i = 0; i < values.size(); ++i)
                rms += double(values[i] - cpuValues[i]) * (values[i] - cpuValues[i]);
            rms = std::sqrt(rms / double(values.size()));
        }
        std::printf(
            "%-52s %10.2f %12.1f %8.2f %10.2f%s\n", v.name, t->ms, t->samplesPerSecond / 1e6,
            t->samplesPerSecond / base, cold.ms,
            (!v.baked && !v.options.quintic) ? ("   rms vs CPU " + formatNumber(rms)).c_str() : "");
    }
    std::printf(
        "\n(GPU time: timestamps around one dispatch, best of 5 after a cold run; CPU: best of 3 "
        "wall times; 'cold' includes lavapipe's JIT)\n");
    return checkValidation(*gpu->context);
}

int commandDevices() {
    auto devices = listPhysicalDevices();
    if (!devices) return fail(devices.error().message);
    for (const auto& d : *devices)
        std::printf("%u: %s (%s), %s, Vulkan %u.%u%s\n", d.index, d.name.c_str(), d.type.c_str(),
                    d.driver.c_str(), VK_API_VERSION_MAJOR(d.apiVersion),
                    VK_API_VERSION_MINOR(d.apiVersion), d.type == "cpu" ? "  [default]" : "");
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? kExitUsage : 0;
    }
    const std::string command = argv[1];
    auto args = parseArgs(argc, argv);
    if (!args) return fail(args.error().message + "\n" + kUsage, kExitUsage);
    if (command == "render") return commandRender(*args);
    if (command == "reference") return commandReference(*args);
    if (command == "compare") return commandCompare(*args);
    if (command == "explain") return commandExplain(*args);
    if (command == "devices") return commandDevices();
    if (command == "bench") {
        if (args->positional.size() != 1 ||
            (args->positional[0] != "noise" && args->positional[0] != "filtering"))
            return fail(
                "bench takes one benchmark name: noise or filtering\n" + std::string(kUsage),
                kExitUsage);
        if (args->positional[0] == "noise") return commandBenchNoise(*args);
        Args a = *args;
        if (a.validate == -1) a.validate = 0;  // the layer's overhead is not part of the figure
        if (a.width == 1280 && a.height == 720) a.width = a.height = 2048;
        auto gpu = openGpu(a);
        if (!gpu) return fail(gpu.error().message);
        printDevice(*gpu->context);
        if (int status = commandBenchFiltering(*gpu->context, *gpu->compiler, a.width, a.height))
            return status;
        return checkValidation(*gpu->context);
    }
    return fail("unknown command \"" + command + "\"\n" + kUsage, kExitUsage);
}
