#include "cli.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/memory_estimate.h"

namespace texmap::cli {

const Clock::time_point gStart = Clock::now();

const char* const kUsage = R"(usage:
  texmap render SCENE [--size WxH] [--out FILE.png|.exr] [--spp N] [--frames N] [--defect NAME]
                [--wireframe] [common options]
  texmap reference SCENE [--size WxH] [--out FILE.exr|.png] [--spp N] [--threads N] [--set KEY=VALUE]
  texmap compare ACTUAL EXPECTED [--threshold T] [--diff FILE] [--no-discontinuities]
  texmap explain SCENE [common options]
  texmap devices
  texmap view [SCENE] [--size WxH] [--no-vsync] [--no-overlay] [viewer script options] [common]
  texmap view --bench [SCENE...] [--size WxH]   (viewer FPS beside headless GPU time; reload latency)
  texmap render --watch SCENE [--out FILE] [render options]   (re-renders on every change)
  texmap view --help    the viewer's keys and options
  texmap bench noise [--size WxH] [--device D]   (benchmark; validation off unless --validate)
  texmap bench filtering [--size WxH] [--device D]   (WxH lookups, default 2048x2048; likewise)
  texmap bench report [SCENE...] [--short] [--shard I/N] [--out DIR]   (error against run time)
  texmap bench merge SHARD.csv... [--out DIR]   (texmap bench report --help has the options)
  texmap bench shading [--size WxH] [--path P]   (bump.json and phong.json frames, 1280x720)
  texmap bench envmap [--device D]   (the environment cube's build by face size, GPU time)
  texmap bench meshes [--size WxH] [--frames N]   (glTF load, indexed vs soup, globe mipmaps)
  texmap bench paths [SCENE...] [--size WxH] [--frames N] [--out FILE.csv]   (raster vs compute)
  texmap bench sensitivity [SCENE...] [--size WxH]   (smallest defect caught; its --help)
  texmap bench frames [--frames N] [--size WxH] [--target rgba8|rgba32f] [--no-glmark2]
                [--glmark2-seconds S] [--row TEXT]   (assets/scenes/bench/ beside glmark2)
common options:
  --device NAME|INDEX   Vulkan device (default: the CPU device, lavapipe, else the first)
  --validate            require VK_LAYER_KHRONOS_validation (the default, but for benchmarks)
  --no-validate         run without the validation layer (the benchmarks' default)
  --set KEY=VALUE       override a scene value, e.g. --set objects.0.material.blend=hard
  --shaders DIR         GLSL source directory (default: TEXMAP_SHADER_DIR or the source tree)
  --cache DIR           SPIR-V cache directory (default: TEXMAP_CACHE_DIR or ~/.cache/texmap/spirv)
  --memory-limit SIZE   refuse a request whose estimated peak memory is above SIZE (4G, 512M;
                        default: the machine's available memory; docs/memory.md)
  --path raster|compute rasterize (default) or cast rays in compute shaders (render, explain,
                        view, bench shading, reference: the compute path's exact shapes and
                        footprint rule; bench paths measures both)
--spp N takes a square (1, 4, 9, 16, ...): the frame is rendered sqrt(N) times larger per axis and
box-filtered. --threshold is in 1/255 units of the sRGB-encoded value (default 2).
--check (render) prints the frame's RMSE and maximum error against the CPU reference (k = 8,
cached; texmap bench report --help has the cache).
--soup draws every mesh un-indexed (three vertices per triangle, vkCmdDraw) instead of indexed
with shared vertices: the same picture (render, explain, view).
--wireframe draws the surfaces as lines, their triangles' edges (polygon mode LINE: the device's
fillModeNonSolid; raster path only) (render, explain, view; the viewer's W key).
--defect NAME injects a deliberate GPU-side defect (the tests' sabotage list; --defect list prints
it) to see the comparison with the reference fail.
--sync-validation turns on the validation layer's synchronization validation too (the tests).
)";

double elapsedMs(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

int fail(const std::string& message, int code) {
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
            a.framesGiven = true;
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
            if (end == v.c_str() || *end || !(a.threshold >= 0) || std::isinf(a.threshold))
                return makeError("--threshold expects a finite number >= 0");
        } else if (arg == "--defect") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--defect"));
            a.defects.push_back(v);
        } else if (arg == "--no-discontinuities") {
            a.discontinuities = false;
        } else if (arg == "--check") {
            a.check = true;
        } else if (arg == "--soup") {
            a.soup = true;
        } else if (arg == "--wireframe") {
            a.wireframe = true;
        } else if (arg == "--memory-limit") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--memory-limit"));
            auto bytes = memory::parseByteSize(v);
            if (!bytes) return makeError("--memory-limit " + bytes.error().message);
            a.memoryLimit = *bytes;
        } else if (arg == "--path") {
            TEXMAP_TRY_ASSIGN(std::string v, value("--path"));
            TEXMAP_TRY_ASSIGN(a.path, parseRenderPath(v));
        } else if (auto viewer = parseViewerOption(arg, i, argc, argv, a); !viewer) {
            return viewer.error();
        } else if (*viewer) {
            continue;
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

}  // namespace texmap::cli
