#include "bench_shading.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/scene.h"
#include "gpu/capture.h"

namespace texmap {

namespace {

constexpr int kRepeats = 7;  // best of 7 warm frames after a cold one (lavapipe's JIT)

struct Variant {
    const char* name;
    std::vector<std::string> overrides;
};

struct Timing {
    double bestMs = 1e30, medianMs = 0, coldMs = 0;  // GPU time of the draws (timestamps)
};

Result<Timing> timeFrames(Context& ctx, ShaderCompiler& compiler, const std::string& path,
                          const Variant& variant, int width, int height, RenderPath renderPath) {
    TEXMAP_TRY_ASSIGN(Scene scene, loadScene(path, variant.overrides));
    RendererOptions options;
    options.path = renderPath;
    TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> renderer,
                      Renderer::create(ctx, compiler, scene, options));
    // One capture for all frames, so that the target is made once (outside the timestamps).
    FrameCapture capture(*renderer);
    Timing time;
    std::vector<double> warm;
    for (int i = 0; i <= kRepeats; ++i) {
        RenderTimings t;
        TEXMAP_TRY(capture.render(scene.camera, {width, height, 1}, &t));
        if (i == 0)
            time.coldMs = t.gpuMs;
        else
            warm.push_back(t.gpuMs);
    }
    std::sort(warm.begin(), warm.end());
    time.bestMs = warm.front();
    time.medianMs = warm[warm.size() / 2];
    return time;
}

// One table: each variant's best and median warm frame, and its ratio to the first variant.
Status table(Context& ctx, ShaderCompiler& compiler, const char* file,
             const std::vector<Variant>& variants, int width, int height, RenderPath renderPath) {
    const std::string path = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + file;
    std::printf("\n%s at %dx%d: GPU time of the draws, best and median of %d warm frames\n", file,
                width, height, kRepeats);
    double unitMs = 0;
    for (const Variant& v : variants) {
        TEXMAP_TRY_ASSIGN(Timing t, timeFrames(ctx, compiler, path, v, width, height, renderPath));
        if (&v == &variants.front()) unitMs = t.bestMs;
        std::printf("  %-34s %8.2f ms  (median %7.2f)  x %.2f of %s   (cold %.1f ms)\n", v.name,
                    t.bestMs, t.medianMs, unitMs > 0 ? t.bestMs / unitMs : 0.0,
                    variants.front().name, t.coldMs);
    }
    return Ok{};
}

std::string noBump(const char* material) {
    return std::string("materials.") + material + ".bump={\"source\": \"none\"}";
}

std::vector<Variant> bumpVariants() {
    const std::string none[3] = {noBump("vector-map"), noBump("height-map"), noBump("noise")};
    return {
        {"no bump (three spheres)", {none[0], none[1], none[2]}},
        {"bump map only (left sphere)", {none[1], none[2]}},
        {"height map only (middle sphere)", {none[0], none[2]}},
        {"noise bump only (right sphere)", {none[0], none[1]}},
        {"all three sources (bump.json)", {}},
    };
}

std::vector<Variant> shadingVariants() {
    auto both = [](const char* key, const char* value) {
        return std::vector<std::string>{std::string("materials.gouraud.") + key + "=" + value,
                                        std::string("materials.phong.") + key + "=" + value};
    };
    // Lambert takes no specular or shininess: the whole material is replaced.
    auto plain = [](const char* shading) {
        const std::string m = std::string(
                                  "{\"kind\": \"stripes\", \"width\": 1, \"colors\": "
                                  "[\"#3f6fb5\", \"#3f6fb5\"], \"shading\": \"") +
                              shading + "\"}";
        return std::vector<std::string>{"materials.gouraud=" + m, "materials.phong=" + m};
    };
    return {
        {"Phong, Blinn-Phong (both spheres)", both("shading", "phong")},
        {"Gouraud, Blinn-Phong (both spheres)", both("shading", "gouraud")},
        {"Phong, Lambert (both spheres)", plain("phong")},
        {"Gouraud, Lambert (both spheres)", plain("gouraud")},
    };
}

// Displacement (displacement.json): the middle sphere displaced at levels 1 to 64, in the
// tessellation stages and by the compute refinement (level 64 by compute is left out: its 5.9
// million refined triangles take 0.4 GB of buffers), beside the same sphere bumped only.
std::vector<Variant> displacementVariants() {
    const std::string others = "objects.2.material=bump-only";
    std::vector<Variant> out = {
        {"bump only (three spheres)", {"objects.1.material=bump-only", others}}};
    static const char* const names[] = {
        "tessellation, level 1",       "tessellation, level 4",       "tessellation, level 16",
        "tessellation, level 64",      "compute refinement, level 1", "compute refinement, level 4",
        "compute refinement, level 16"};
    const int levels[] = {1, 4, 16, 64, 1, 4, 16};
    for (int i = 0; i < 7; ++i) {
        Variant v{names[i],
                  {others, "materials.displaced.displacement.level=" + std::to_string(levels[i])}};
        if (i >= 4) v.overrides.push_back("materials.displaced.displacement.method=compute");
        out.push_back(v);
    }
    out.push_back({"displacement.json as it is", {}});
    return out;
}

// Environment mapping (envmap.json): as it is (the cube made from the panorama before the first
// frame, the skybox and two reflecting materials), and with nothing reflecting (no cube: the
// background is the latitude-longitude pass).
std::vector<Variant> environmentVariants() {
    return {{"envmap.json as it is", {}},
            {"nothing reflects (reflectance 0)",
             {"materials.mirror.reflectance=0", "materials.bumped-steel.reflectance=0",
              "materials.bumped-steel.roughness=0"}}};
}

}  // namespace

int commandBenchShading(Context& ctx, ShaderCompiler& compiler, int width, int height,
                        RenderPath path) {
    const char* lpThreads = std::getenv("LP_NUM_THREADS");
    std::printf("frames of %dx%d on the %s path; LP_NUM_THREADS=%s\n", width, height,
                path == RenderPath::Compute ? "compute" : "raster",
                lpThreads ? lpThreads : "(unset: all cores)");
    Status status = table(ctx, compiler, "bump.json", bumpVariants(), width, height, path);
    if (status) status = table(ctx, compiler, "phong.json", shadingVariants(), width, height, path);
    if (status)
        status = table(ctx, compiler, "envmap.json", environmentVariants(), width, height, path);
    // Displacement is raster only (the compute path refuses it).
    if (status && path == RenderPath::Raster)
        status =
            table(ctx, compiler, "displacement.json", displacementVariants(), width, height, path);
    if (!status) {
        std::fprintf(stderr, "texmap: bench shading: %s\n", status.error().message.c_str());
        return 1;
    }
    std::printf(
        "\n(GPU time from timestamps around the frame's draws; the first frame of each "
        "variant includes lavapipe's shader JIT and is shown as cold.)\n");
    return 0;
}

}  // namespace texmap
