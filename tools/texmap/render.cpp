// texmap render and texmap explain: a scene on the GPU, written to PNG/EXR; what it builds.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "commands.h"
#include "core/defects.h"
#include "core/displacement.h"
#include "core/frame.h"
#include "core/mesh_storage.h"
#include "core/scene.h"
#include "gpu/capture.h"
#include "memory_check.h"
#include "render_check.h"
#include "view.h"

namespace texmap::cli {

namespace {

void printDefects() {
    std::printf("defects (GPU side only; the reference stays correct):\n");
    for (const DefectInfo& d : allDefects()) std::printf("  %-26s %s\n", d.name, d.what);
}

void printBuilt(const std::vector<RegisteredObject>& objects) {
    std::printf("\nbuilt: (read from the device's object registry)\n");
    VkDeviceSize memory = 0;
    for (const RegisteredObject& o : objects) {
        if (!o.alive || o.type == VK_OBJECT_TYPE_DEVICE_MEMORY ||
            o.type == VK_OBJECT_TYPE_IMAGE_VIEW || o.type == VK_OBJECT_TYPE_SHADER_MODULE)
            continue;
        std::printf("  %-22s %-44s %s\n", objectTypeName(o.type), o.label.c_str(),
                    o.detail.c_str());
    }
    size_t transient = 0;
    VkDeviceSize transientBytes = 0;
    for (const RegisteredObject& o : objects) {
        if (o.type != VK_OBJECT_TYPE_DEVICE_MEMORY) continue;
        if (o.alive)
            memory += o.bytes;
        else {
            ++transient;
            transientBytes += o.bytes;
        }
    }
    std::printf("  device memory: %.2f MiB in use; %zu transient allocations (staging), %.2f MiB\n",
                double(memory) / (1 << 20), transient, double(transientBytes) / (1 << 20));
    for (const RegisteredObject& o : objects)
        if (!o.alive && o.type == VK_OBJECT_TYPE_BUFFER)
            std::printf("  transient %-12s %-44s %s\n", objectTypeName(o.type), o.label.c_str(),
                        o.detail.c_str());
}

// Per distinct mesh, what it costs indexed with shared vertices and as a triangle soup (three
// vertices per triangle, no indices), with the vertex size the meshes feature uploads
// (core/mesh_storage.h), and which of the two the renderer built.
void printMeshStorage(const Scene& scene, bool soup) {
    std::printf(
        "\nmeshes: (%zu-byte vertices, 4-byte indices; drawn %s)\n"
        "  %10s  %10s %10s %12s  %10s %12s  %6s  %s\n",
        sizeof(gpu::Vertex), soup ? "as triangle soups (--soup)" : "indexed", "triangles",
        "vertices", "indices", "bytes", "soup verts", "soup bytes", "soup/x", "mesh (objects)");
    std::vector<const Mesh*> order;
    std::map<const Mesh*, size_t> users;
    for (const SceneObject& o : scene.objects)
        if (users[o.mesh.get()]++ == 0) order.push_back(o.mesh.get());
    MeshStorage total;
    for (const Mesh* mesh : order) {
        const MeshStorage m = meshStorage(*mesh, sizeof(gpu::Vertex));
        std::printf("  %10zu  %10zu %10zu %12zu  %10zu %12zu  %6.2f  %s (%zu)\n", m.triangles,
                    m.vertices, m.indices, m.indexedBytes, m.soupVertices, m.soupBytes,
                    m.indexedBytes ? double(m.soupBytes) / double(m.indexedBytes) : 0.0,
                    mesh->name.c_str(), users[mesh]);
        total.triangles += m.triangles;
        total.vertices += m.vertices;
        total.indices += m.indices;
        total.indexedBytes += m.indexedBytes;
        total.soupVertices += m.soupVertices;
        total.soupBytes += m.soupBytes;
    }
    std::printf("  %10zu  %10zu %10zu %12zu  %10zu %12zu  %6.2f  all %zu meshes\n", total.triangles,
                total.vertices, total.indices, total.indexedBytes, total.soupVertices,
                total.soupBytes,
                total.indexedBytes ? double(total.soupBytes) / double(total.indexedBytes) : 0.0,
                order.size());
}

// Per displaced (material, mesh): the refined surface's vertex and triangle counts
// (core/displacement.h) and what they cost: stored once by the compute refinement, or generated
// by the tessellator every frame and never stored (the lecture's storage point: displacement
// multiplies the geometry, bump mapping costs one texture).
void printDisplacement(const Scene& scene) {
    std::set<std::pair<size_t, const Mesh*>> seen;
    bool header = false;
    for (const SceneObject& o : scene.objects) {
        const SurfaceOptions& s = scene.materials[o.material].surface;
        if (!s.displacement.enabled || !seen.insert({o.material, o.mesh.get()}).second) continue;
        if (!header)
            std::printf(
                "\ndisplacement: (refined per base triangle by the spec's tessellation "
                "pattern)\n  %-12s %5s %10s %10s %12s %12s  %s\n",
                "method", "level", "vertices", "triangles", "stored bytes", "base bytes",
                "material on mesh");
        header = true;
        const uint32_t level = displacementLevel(s.displacement.level);
        const RefinedSize r = refinedSize(*o.mesh, level);
        const MeshStorage base = meshStorage(*o.mesh, sizeof(gpu::Vertex));
        const bool compute = s.displacement.method == DisplacementMethod::Compute;
        // The compute refinement keeps the refined vertices and indices, and (with the
        // renderer, for a rebuild) its source records and a copy of the base vertices: all counted.
        const uint64_t stored =
            compute ? r.vertexBytes + r.indexBytes + r.sourceBytes + 48 * o.mesh->positions.size()
                    : 0;
        std::printf("  %-12s %5u %10llu %10llu %12llu %12zu  %s on %s%s\n",
                    compute ? "compute" : "tessellation", level, (unsigned long long)r.vertices,
                    (unsigned long long)r.triangles, (unsigned long long)stored, base.indexedBytes,
                    scene.materials[o.material].name.c_str(), o.mesh->name.c_str(),
                    compute ? "" : " (generated each frame, not stored)");
    }
}

}  // namespace

Status writeCapture(const std::string& path, Frame frame) {
    const std::filesystem::path p(path);
    std::string ext = p.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".png")
        for (glm::vec4& pixel : frame.rgba) pixel.a = 1.0f;
    return writeFrame(path, frame);
}

void printSceneNotes(const Scene& scene) {
    for (const std::string& note : scene.notes)
        std::fprintf(stderr, "texmap: note: %s\n", note.c_str());
}

int commandExplain(const Args& a) {
    if (a.positional.size() != 1)
        return fail("explain takes one scene file\n" + std::string(kUsage), kExitUsage);
    auto scene = loadScene(a.positional[0], a.overrides);
    if (!scene) return fail(scene.error().message);
    memory::Estimate estimate = sceneEstimate(*scene, true, false);
    estimate.add(memory::gpuCapture(a.width, a.height, samplesPerAxis(a)));
    if (int refused = refuseOverLimit(a, estimate, describeRequest("explain", a.positional[0], a)))
        return refused;
    printSceneNotes(*scene);
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    const uint64_t mark = gpu->context->objects().mark();
    auto renderer = Renderer::create(*gpu->context, *gpu->compiler, *scene, rendererOptions(a));
    if (!renderer) return fail(renderer.error().message);
    FrameCapture capture(**renderer);
    if (auto prepared = capture.prepare({a.width, a.height, samplesPerAxis(a)}); !prepared)
        return fail(prepared.error().message);
    std::printf("scene %s: %zu objects, %zu materials, %zu lights\n", scene->path.c_str(),
                scene->objects.size(), scene->materials.size(), scene->lights.size());
    printDevice(*gpu->context);
    printBuilt(gpu->context->objects().since(mark));
    printMeshStorage(*scene, a.soup);
    printDisplacement(*scene);
    std::printf("\npath: %s\n", renderPathName(a.path));
    for (const std::string& pass : (*renderer)->passes()) std::printf("  pass: %s\n", pass.c_str());
    std::printf("\nshaders:\n");
    for (const auto& s : (*renderer)->shaders())
        std::printf("  %-56s %s, %zu bytes of SPIR-V (%s)\n", s.label.c_str(),
                    shaderStageName(s.stage), s.bytes, s.fromCache ? "from cache" : "compiled");
    std::printf("\nleft out:\n");
    for (const LeftOutItem& l : (*renderer)->leftOut())
        std::printf("  %s: %s\n", l.what.c_str(), l.why.c_str());
    return checkValidation(*gpu->context);
}

int commandRender(const Args& a) {
    if (a.watch) return commandRenderWatch(a);  // watch.cpp
    if (a.defects.size() == 1 && a.defects[0] == "list") {
        printDefects();
        return 0;
    }
    if (a.positional.size() != 1)
        return fail("render takes one scene file\n" + std::string(kUsage), kExitUsage);
    auto scene = loadScene(a.positional[0], a.overrides);
    if (!scene) return fail(scene.error().message);
    printSceneNotes(*scene);
    const std::string out = a.out.empty() ? "out/" + scene->name + ".png" : a.out;
    if (int refused = refuseOverLimit(a, gpuFrameEstimate(a, *scene),
                                      describeRequest("render", a.positional[0], a)))
        return refused;
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    printDevice(*gpu->context);
    const auto buildStart = Clock::now();
    auto renderer = Renderer::create(*gpu->context, *gpu->compiler, *scene, rendererOptions(a));
    if (!renderer) return fail(renderer.error().message);
    const double buildMs = elapsedMs(buildStart);
    const CaptureOptions options{a.width, a.height, samplesPerAxis(a)};
    FrameCapture capture(**renderer);
    Result<Frame> frame = makeError("no frame rendered");
    for (int i = 0; i < a.frames; ++i) {
        RenderTimings t;
        const auto frameStart = Clock::now();
        frame = capture.render(scene->camera, options, &t);
        if (!frame) return fail(frame.error().message);
        std::printf(
            "frame %d: gpu %.3f ms (timestamps, draws), readback copy %.3f ms, submit+wait %.3f "
            "ms, host %.3f ms%s\n",
            i + 1, t.gpuMs, t.readbackMs, t.submitWaitMs, elapsedMs(frameStart),
            i == 0 ? " (first use: includes lavapipe's shader JIT)" : "");
    }
    if (a.check && printRenderCheck(a, *frame) != 0) return kExitError;
    // A frame rendered with validation messages is not trusted: report them and write nothing.
    if (int status = checkValidation(*gpu->context); status != 0) return status;
    if (auto written = writeCapture(out, *frame); !written) return fail(written.error().message);
    std::printf("scene %s: %dx%d, %d spp, built in %.1f ms\n", scene->path.c_str(), a.width,
                a.height, a.spp, buildMs);
    if (!a.defects.empty()) {
        std::string list;
        for (const std::string& d : a.defects) list += (list.empty() ? "" : ", ") + d;
        std::printf("defects injected: %s\n", list.c_str());
    }
    std::printf("wrote %s\n", out.c_str());
    std::printf("wall %.1f ms (main() to file written)\n", elapsedMs(gStart));
    return checkValidation(*gpu->context);
}

}  // namespace texmap::cli
