#include "bench_envmap.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/environment_faces.h"
#include "core/texture_image.h"
#include "gpu/capture.h"
#include "gpu/panorama_cube.h"

namespace texmap::cli {

namespace {

constexpr int kRepeats = 5;

struct Timing {
    double coldMs = 0, bestMs = 0, medianMs = 0;
};

Result<Timing> timeBuilds(Gpu& gpu, const PanoramaSource& panorama, const CubeBuildShaders& shaders,
                          uint32_t size) {
    TEXMAP_TRY_ASSIGN(std::unique_ptr<PanoramaCube> cube,
                      PanoramaCube::create(*gpu.context, size, "bench cube"));
    TEXMAP_TRY(cube->buildPipelines(*gpu.context, panorama.setDesc, shaders));
    Timing t;
    std::vector<double> warm;
    for (int i = 0; i <= kRepeats; ++i) {
        double ms = 0;
        TEXMAP_TRY(buildCube(*gpu.context, *cube, panorama, &ms));
        if (i == 0)
            t.coldMs = ms;
        else
            warm.push_back(ms);
    }
    std::sort(warm.begin(), warm.end());
    t.bestMs = warm.front();
    t.medianMs = warm[warm.size() / 2];
    return t;
}

// (a): the six face renders of envmap.json's surroundings (the mirror sphere's centre, the
// reflecting objects left out), by the same renderer the environment cube feature uses; the sum
// of the faces' GPU times (timestamps around each frame's draws), best and median of kRepeats
// rounds after a cold one. The read-back, upload and mip blits are not in it.
Result<Timing> timeSurroundings(Gpu& gpu, uint32_t size) {
    const std::string file = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/envmap.json";
    TEXMAP_TRY_ASSIGN(Scene scene, loadScene(file, {"environment.cube.source=surroundings"}));
    TEXMAP_TRY_ASSIGN(Scene faces, surroundingsScene(scene, 0));
    TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> renderer,
                      Renderer::create(*gpu.context, *gpu.compiler, faces));
    FrameCapture capture(*renderer);
    Timing t;
    std::vector<double> warm;
    for (int i = 0; i <= kRepeats; ++i) {
        double ms = 0;
        for (int face = 0; face < 6; ++face) {
            TEXMAP_TRY_ASSIGN(Scene view, surroundingsScene(scene, face));
            RenderTimings timings;
            TEXMAP_TRY(capture.render(view.camera, {int(size), int(size), 1}, &timings));
            ms += timings.gpuMs;
        }
        if (i == 0)
            t.coldMs = ms;
        else
            warm.push_back(ms);
    }
    std::sort(warm.begin(), warm.end());
    t.bestMs = warm.front();
    t.medianMs = warm[warm.size() / 2];
    return t;
}

Status run(Gpu& gpu) {
    const std::string file = std::string(TEXMAP_SOURCE_DIR) + "/assets/hdri/courtyard.exr";
    TEXMAP_TRY_ASSIGN(TextureImage image, loadTextureImage(file, ColorRole::Color));
    TEXMAP_TRY_ASSIGN(std::unique_ptr<PanoramaSource> panorama,
                      uploadPanorama(*gpu.context, image));
    CubeBuildShaders shaders;
    TEXMAP_TRY_ASSIGN(CompiledShader convert, gpu.compiler->compile(cubeFromPanoramaSource()));
    TEXMAP_TRY_ASSIGN(CompiledShader mip, gpu.compiler->compile(cubeMipSource()));
    shaders.convert = std::move(convert.spirv);
    shaders.mip = std::move(mip.spirv);
    std::printf("\nenvironment cube build, RGBA32F with the full mip chain, panorama %dx%d\n",
                image.width, image.height);
    std::printf("GPU time (timestamps around the build), best and median of %d after a cold one\n",
                kRepeats);
    std::printf("  %6s  %-44s  %s\n", "face", "(b) from the panorama (convert + mips)",
                "(a) envmap.json's surroundings (six faces)");
    for (uint32_t size : {64u, 128u, 256u, 512u, 1024u}) {
        TEXMAP_TRY_ASSIGN(Timing t, timeBuilds(gpu, *panorama, shaders, size));
        TEXMAP_TRY_ASSIGN(Timing f, timeSurroundings(gpu, size));
        char b[96], a[96];
        std::snprintf(b, sizeof b, "%8.2f ms (median %8.2f, cold %8.2f)", t.bestMs, t.medianMs,
                      t.coldMs);
        std::snprintf(a, sizeof a, "%8.2f ms (median %8.2f, cold %8.2f)", f.bestMs, f.medianMs,
                      f.coldMs);
        std::printf("  %6u  %-44s  %s\n", size, b, a);
    }
    return Ok{};
}

}  // namespace

int commandBenchEnvmap(const Args& args) {
    Args a = args;
    auto gpu = openBenchmarkGpu(a);
    if (!gpu) return fail(gpu.error().message);
    if (Status s = run(*gpu); !s) return fail("bench envmap: " + s.error().message);
    return checkValidation(*gpu->context);
}

}  // namespace texmap::cli
