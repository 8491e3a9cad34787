#include "bench_meshes.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "core/gltf_model.h"
#include "core/mesh_storage.h"
#include "core/scene.h"
#include "gpu/capture.h"

namespace texmap::cli {

namespace {

const std::string kScenes = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/";
const std::string kEngineModel = std::string(TEXMAP_SOURCE_DIR) +
                                 "/assets/models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
constexpr int kLoads = 7;   // median of 7 loads
constexpr int kWarmUp = 2;  // frames before timing (lavapipe compiles shaders at first use)

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Status loadTimes() {
    std::vector<double> model, scene;
    for (int i = 0; i < kLoads; ++i) {
        auto t0 = Clock::now();
        auto m = loadGltfModel(kEngineModel);
        if (!m) return m.error();
        model.push_back(elapsedMs(t0));
        t0 = Clock::now();
        auto s = loadScene(kScenes + "engine.json");
        if (!s) return s.error();
        scene.push_back(elapsedMs(t0));
    }
    std::printf(
        "load (median of %d, wall): 2CylinderEngine.glb %.1f ms (TinyGLTF + checks + meshes); "
        "engine.json %.1f ms (the model twice: objects and camera share one load)\n",
        kLoads, median(model), median(scene));
    return Ok{};
}

void storage(const Scene& scene) {
    std::set<const Mesh*> seen;
    MeshStorage t;
    size_t meshes = 0;
    for (const SceneObject& o : scene.objects) {
        if (!seen.insert(o.mesh.get()).second) continue;
        const MeshStorage m = meshStorage(*o.mesh, sizeof(gpu::Vertex));
        ++meshes;
        t.triangles += m.triangles;
        t.vertices += m.vertices;
        t.indices += m.indices;
        t.indexedBytes += m.indexedBytes;
        t.soupVertices += m.soupVertices;
        t.soupBytes += m.soupBytes;
    }
    std::printf(
        "storage: %zu objects drawing %zu distinct meshes, %zu triangles (%zu-byte vertices, "
        "4-byte indices)\n"
        "  %-8s %10s %10s %12s\n  %-8s %10zu %10zu %12zu\n  %-8s %10zu %10s %12zu\n"
        "  soup/indexed: vertices x %.2f, bytes x %.2f\n",
        scene.objects.size(), meshes, t.triangles, sizeof(gpu::Vertex), "", "vertices", "indices",
        "bytes", "indexed", t.vertices, t.indices, t.indexedBytes, "soup", t.soupVertices, "-",
        t.soupBytes, double(t.soupVertices) / double(t.vertices),
        double(t.soupBytes) / double(t.indexedBytes));
}

struct Variant {
    const char* name;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<FrameCapture> capture;
    std::vector<double> ms;
};

// The variants' frames interleaved (A B A B ...), so that drift of the machine hits both alike.
Status timeSideBySide(const Scene& scene, std::vector<Variant>& variants, const Args& a) {
    const CaptureOptions size{a.width, a.height, 1};
    const int frames = std::max(10, a.framesGiven ? a.frames : 10);
    for (int i = 0; i < kWarmUp + frames; ++i)
        for (Variant& v : variants) {
            RenderTimings t;
            auto frame = v.capture->render(scene.camera, size, &t);
            if (!frame) return frame.error();
            if (i >= kWarmUp) v.ms.push_back(t.gpuMs);
        }
    const double unit = median(variants.front().ms);
    for (const Variant& v : variants)
        std::printf("  %-34s %9.2f ms  (x %.2f; min %.2f, max %.2f)\n", v.name, median(v.ms),
                    unit > 0 ? median(v.ms) / unit : 0.0,
                    *std::min_element(v.ms.begin(), v.ms.end()),
                    *std::max_element(v.ms.begin(), v.ms.end()));
    return Ok{};
}

Result<Variant> variant(Gpu& gpu, const Scene& scene, const char* name, bool soup) {
    Variant v{name, nullptr, nullptr, {}};
    RendererOptions options;
    options.soup = soup;
    TEXMAP_TRY_ASSIGN(v.renderer, Renderer::create(*gpu.context, *gpu.compiler, scene, options));
    v.capture = std::make_unique<FrameCapture>(*v.renderer);
    return v;
}

Status run(Gpu& gpu, const Args& a) {
    TEXMAP_TRY(loadTimes());
    TEXMAP_TRY_ASSIGN(Scene engine, loadScene(kScenes + "engine.json"));
    storage(engine);
    const int frames = std::max(10, a.framesGiven ? a.frames : 10);
    std::printf(
        "\nGPU time of the draws at %dx%d, median of %d warm frames (interleaved, after %d "
        "warm-up frames each):\nengine.json\n",
        a.width, a.height, frames, kWarmUp);
    {
        std::vector<Variant> v;
        TEXMAP_TRY_ASSIGN(Variant indexed,
                          variant(gpu, engine, "indexed (vkCmdDrawIndexed)", false));
        TEXMAP_TRY_ASSIGN(Variant soup, variant(gpu, engine, "triangle soup (vkCmdDraw)", true));
        v.push_back(std::move(indexed));
        v.push_back(std::move(soup));
        TEXMAP_TRY(timeSideBySide(engine, v, a));
    }
    std::printf("globe.json\n");
    TEXMAP_TRY_ASSIGN(Scene mipmapped, loadScene(kScenes + "globe.json"));
    TEXMAP_TRY_ASSIGN(Scene level0,
                      loadScene(kScenes + "globe.json", {"materials.earth.mipmaps=false"}));
    std::vector<Variant> v;
    TEXMAP_TRY_ASSIGN(Variant with, variant(gpu, mipmapped, "mipmaps (trilinear)", false));
    TEXMAP_TRY_ASSIGN(Variant without, variant(gpu, level0, "no mipmaps (mipmaps=false)", false));
    v.push_back(std::move(with));
    v.push_back(std::move(without));
    // Both globes are seen by the same camera.
    return timeSideBySide(mipmapped, v, a);
}

}  // namespace

int commandBenchMeshes(const Args& args) {
    Args a = args;
    auto gpu = openBenchmarkGpu(a);
    if (!gpu) return fail(gpu.error().message);
    if (Status s = run(*gpu, a); !s) return fail("bench meshes: " + s.error().message);
    return checkValidation(*gpu->context);
}

}  // namespace texmap::cli
