#include "bench_paths.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu/features/ray_cast.h"
#include "gpu/ray_geometry.h"
#include "report_error.h"
#include "report_reference.h"

namespace texmap::cli {

namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/";
constexpr int kWarmUp = 2;  // frames before timing (lavapipe compiles shaders at first use)
// The error is measured at a quarter of 1280x720 against a truth of 4 x 4 samples per pixel:
// the truth of every scene at 1280x720 and 8 x 8 would take the CPU reference hours on 2 cores.
// Its samples, at (2i + 1)/8, are none of the 1-sample frames' (1/2); its own error is that of
// every other of them per axis (2 x 2 at 1/8 and 7/8: report_reference.h) against all, and a
// point's error is
// resolved by the report's rule (report_error.h, resolvedAgainst).
constexpr int kErrorWidth = 320, kErrorHeight = 180, kTruthSamplesPerAxis = 4;
constexpr double kTruthSamplePhase = 0.5;
constexpr int kBvhBuilds = 5;  // median of 5 builds

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One measured point: a scene (and variant) on one path.
struct Point {
    std::string scene, variant, path;
    double gpuMs = 0, minMs = 0, maxMs = 0;
    report::ErrorStats error;
    double truthRmse = 0;  // the truth's own error
    bool resolved = false;
};

// The truth of a scene and its own error (RMSE of its twin against it).
struct Truth {
    Frame frame;
    double ownRmse = 0;
};

struct PathRun {
    RenderPath path;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<FrameCapture> capture;
    std::vector<double> ms;
};

RendererOptions onPath(RenderPath path) {
    RendererOptions o;
    o.path = path;
    return o;
}

const char* pathName(RenderPath p) {
    return p == RenderPath::Compute ? "compute" : "raster";
}

// The runs' frames interleaved (A B A B ...), so that drift of the machine hits all alike; then
// each one's frame at the error size against `truth`.
Status measure(Gpu& gpu, const Scene& scene, std::vector<PathRun>& runs, const Truth& truth,
               const Args& a, const std::string& sceneName, const std::string& variantName,
               std::vector<Point>& out) {
    for (PathRun& r : runs) {
        TEXMAP_TRY_ASSIGN(r.renderer,
                          Renderer::create(*gpu.context, *gpu.compiler, scene, onPath(r.path)));
        r.capture = std::make_unique<FrameCapture>(*r.renderer);
    }
    const int frames = std::max(10, a.framesGiven ? a.frames : 10);
    for (int i = 0; i < kWarmUp + frames; ++i)
        for (PathRun& r : runs) {
            RenderTimings t;
            TEXMAP_TRY(r.capture->render(scene.camera, {a.width, a.height, 1}, &t));
            if (i >= kWarmUp) r.ms.push_back(t.gpuMs);
        }
    for (PathRun& r : runs) {
        TEXMAP_TRY_ASSIGN(Frame frame,
                          r.capture->render(scene.camera, {kErrorWidth, kErrorHeight, 1}));
        Point p{sceneName, variantName, pathName(r.path)};
        p.gpuMs = median(r.ms);
        p.minMs = *std::min_element(r.ms.begin(), r.ms.end());
        p.maxMs = *std::max_element(r.ms.begin(), r.ms.end());
        TEXMAP_TRY_ASSIGN(p.error, report::frameError(frame, truth.frame));
        p.truthRmse = truth.ownRmse;
        p.resolved = report::resolvedAgainst(p.error.rmse, truth.ownRmse);
        out.push_back(p);
        r.capture.reset();
        r.renderer.reset();
    }
    return Ok{};
}

Result<Truth> truthOf(report::ReferenceCache& cache, const std::string& path) {
    report::ReferenceRequest request;
    request.scenePath = path;
    request.width = kErrorWidth;
    request.height = kErrorHeight;
    request.samplesPerAxis = kTruthSamplesPerAxis;
    request.samplePhase = kTruthSamplePhase;
    request.exactShapes = true;
    report::ReferenceRequest twin = request;
    twin.samplesPerAxis = kTruthSamplesPerAxis / 2;
    twin.samplePhase = kTruthSamplePhase / 2;
    twin.mirroredPhase = true;
    if (!cache.contains(request) || !cache.contains(twin)) {
        std::printf("  (rendering the truth of %s; cached for the next run)\n",
                    fs::path(path).filename().c_str());
        std::fflush(stdout);
    }
    TEXMAP_TRY_ASSIGN(report::ReferenceResult r, cache.get(request));
    TEXMAP_TRY_ASSIGN(report::ReferenceResult half, cache.get(twin));
    TEXMAP_TRY_ASSIGN(const report::ErrorStats own, report::frameError(half.frame, r.frame));
    return Truth{std::move(r.frame), own.rmse};
}

// An unresolved error (under kResolvedFactor x the truth's own) is printed in parentheses.
std::string errorCell(const Point& p) {
    char text[64];
    std::snprintf(text, sizeof text, p.resolved ? " %8.3f " : "(%8.3f)", p.error.rmse);
    return text;
}

void printRow(const Point& raster, const Point& compute) {
    std::printf("  %-22s %9.2f %9.2f   x %5.2f  %s%8.2f  %s%8.2f   %8.3f\n",
                (raster.scene + (raster.variant.empty() ? "" : " " + raster.variant)).c_str(),
                raster.gpuMs, compute.gpuMs, raster.gpuMs > 0 ? compute.gpuMs / raster.gpuMs : 0.0,
                errorCell(raster).c_str(), raster.error.max, errorCell(compute).c_str(),
                compute.error.max, raster.truthRmse);
}

void printHeader(const char* first) {
    std::printf("  %-22s %9s %9s   %7s   %17s   %17s   %8s\n", first, "raster", "compute", "c/r",
                "raster RMSE  max", "compute RMSE  max", "truth's");
}

std::vector<std::string> exampleScenes(const Args& a) {
    std::vector<std::string> files;
    for (size_t i = 1; i < a.positional.size(); ++i) files.push_back(a.positional[i]);
    if (!files.empty()) return files;
    for (const auto& entry : fs::directory_iterator(kScenes))
        if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

Status sceneTable(Gpu& gpu, report::ReferenceCache& cache, const Args& a,
                  std::vector<Point>& points) {
    const int frames = std::max(10, a.framesGiven ? a.frames : 10);
    std::printf(
        "\nGPU time (ms, timestamps) at %dx%d, median of %d warm frames, paths interleaved; "
        "error in 1/255 of sRGB at %dx%d against the CPU truth (exact spheres and planes, %d x %d "
        "samples per pixel; the last column its own error, 2 x 2 of them against all; an RMSE "
        "under %gx that is unresolved, in parentheses)\n",
        a.width, a.height, frames, kErrorWidth, kErrorHeight, kTruthSamplesPerAxis,
        kTruthSamplesPerAxis, report::kResolvedFactor);
    printHeader("scene");
    for (const std::string& path : exampleScenes(a)) {
        TEXMAP_TRY_ASSIGN(Scene scene, loadScene(path));
        // A scene the compute path cannot render yet gets a row that says so, not a number.
        if (std::string why = computePathRefusal(scene, onPath(RenderPath::Compute));
            !why.empty()) {
            std::printf("  %-22s compute path refuses it: %s\n", fs::path(path).stem().c_str(),
                        why.c_str());
            continue;
        }
        TEXMAP_TRY_ASSIGN(const Truth truth, truthOf(cache, path));
        std::vector<PathRun> runs;
        runs.push_back({RenderPath::Raster, nullptr, nullptr, {}});
        runs.push_back({RenderPath::Compute, nullptr, nullptr, {}});
        const size_t first = points.size();
        TEXMAP_TRY(measure(gpu, scene, runs, truth, a, fs::path(path).stem().string(), "", points));
        printRow(points[first], points[first + 1]);
        std::fflush(stdout);
    }
    return Ok{};
}

// The host-side BVH of the largest glTF model (assets/scenes/engine.json), built as the compute
// path builds it (binned SAH, core/bvh_build.h).
Status bvhOfTheLargestModel(Gpu& gpu) {
    TEXMAP_TRY_ASSIGN(Scene engine, loadScene(kScenes + "engine.json"));
    std::vector<double> ms;
    RayGeometryStats stats;
    for (int i = 0; i < kBvhBuilds; ++i) {
        TEXMAP_TRY_ASSIGN(std::unique_ptr<RayGeometry> g,
                          RayGeometry::create(*gpu.context, engine, {}));
        stats = g->stats();
        ms.push_back(stats.buildMs);
    }
    std::printf(
        "\nBVH of engine.json (2CylinderEngine): %zu meshes, %zu triangles, %zu nodes, depth %d; "
        "build %.1f ms (host, median of %d); %.2f MiB on the GPU (nodes %zu B, triangle + "
        "shading %zu B each)\n",
        stats.meshes, stats.triangles, stats.nodes, stats.maxDepth, median(ms), kBvhBuilds,
        double(stats.bytes) / (1024.0 * 1024.0), sizeof(gpu::RayBvhNode),
        sizeof(gpu::RayTriangle) + sizeof(gpu::RayTriangleShading));
    return Ok{};
}

// The globe tessellated ever finer on the raster path, against the exact sphere of the compute
// path; one truth serves all (the exact sphere does not depend on rings and segments).
Status sphereSeries(Gpu& gpu, report::ReferenceCache& cache, const Args& a,
                    std::vector<Point>& points) {
    const std::string path = kScenes + "globe.json";
    TEXMAP_TRY_ASSIGN(const Truth truth, truthOf(cache, path));
    std::printf(
        "\nsphere series, globe.json: raster tessellated (rings x segments) against the "
        "compute path's exact sphere (the truth's own error %.3f/255: an RMSE under %.3f is "
        "unresolved, in parentheses)\n",
        truth.ownRmse, report::kResolvedFactor * truth.ownRmse);
    printHeader("rings x segments");
    for (int rings : {8, 16, 32, 64, 128, 256, 512}) {
        const std::string size = std::to_string(rings) + "x" + std::to_string(2 * rings);
        TEXMAP_TRY_ASSIGN(Scene scene,
                          loadScene(path, {"objects.0.mesh={\"type\": \"sphere\", \"rings\": " +
                                           std::to_string(rings) +
                                           ", \"segments\": " + std::to_string(2 * rings) + "}"}));
        // The exact sphere is the same at every step: measured once, beside the coarsest.
        std::vector<PathRun> runs;
        runs.push_back({RenderPath::Raster, nullptr, nullptr, {}});
        if (rings == 8) runs.push_back({RenderPath::Compute, nullptr, nullptr, {}});
        const size_t first = points.size();
        TEXMAP_TRY(measure(gpu, scene, runs, truth, a, "globe", size, points));
        if (rings == 8)
            printRow(points[first], points[first + 1]);
        else
            std::printf("  %-22s %9.2f %9s   %7s  %s%8.2f\n", ("globe " + size).c_str(),
                        points[first].gpuMs, "", "", errorCell(points[first]).c_str(),
                        points[first].error.max);
        std::fflush(stdout);
    }
    return Ok{};
}

Status writeCsv(const std::string& file, const std::vector<Point>& points) {
    std::ofstream out(file);
    if (!out) return makeError("cannot write " + file);
    out << "scene,variant,path,gpu_ms,min_ms,max_ms,rmse,p999,max_error,nan_pixels,truth_rmse,"
           "resolved\n";
    for (const Point& p : points)
        out << p.scene << "," << p.variant << "," << p.path << "," << p.gpuMs << "," << p.minMs
            << "," << p.maxMs << "," << p.error.rmse << "," << p.error.p999 << "," << p.error.max
            << "," << p.error.nanPixels << "," << p.truthRmse << "," << (p.resolved ? 1 : 0)
            << "\n";
    return out ? Status(Ok{}) : makeError("cannot write " + file);
}

}  // namespace

int commandBenchPaths(const Args& args) {
    Args a = args;
    auto gpu = openBenchmarkGpu(a);
    if (!gpu) return fail(gpu.error().message);
    report::ReferenceCache cache(report::defaultReferenceCacheDir());
    std::vector<Point> points;
    Status s = sceneTable(*gpu, cache, a, points);
    if (s && a.positional.size() == 1) s = bvhOfTheLargestModel(*gpu);
    if (s && a.positional.size() == 1) s = sphereSeries(*gpu, cache, a, points);
    if (s && !a.out.empty()) s = writeCsv(a.out, points);
    if (!s) return fail("bench paths: " + s.error().message);
    if (!a.out.empty()) std::printf("\nwrote %s (%zu points)\n", a.out.c_str(), points.size());
    return checkValidation(*gpu->context);
}

}  // namespace texmap::cli
