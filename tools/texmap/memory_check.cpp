#include "memory_check.h"

#include "gpu/features/meshes.h"

namespace texmap::cli {

uint64_t memoryLimit(const Args& a) {
    return a.memoryLimit ? a.memoryLimit : memory::availableBytes();
}

int refuseOverLimit(const Args& a, const memory::Estimate& estimate, const std::string& request) {
    uint64_t limit = a.memoryLimit;
    std::string source = "--memory-limit";
    if (limit == 0) {
        limit = memory::availableBytes();
        source = "the machine's available memory, MemAvailable; --memory-limit sets another";
        if (limit == 0) return 0;  // unknown: nothing to check against (docs/memory.md)
    }
    const Status fits = memory::checkLimit(estimate, limit, request, source);
    return fits ? 0 : fail(fits.error().message);
}

std::string describeRequest(const std::string& command, const std::string& scene, const Args& a) {
    return command + " of " + scene + " at " + std::to_string(a.width) + "x" +
           std::to_string(a.height) + ", " + std::to_string(a.spp) + " spp";
}

memory::Estimate processEstimate(bool gpu) {
    memory::Estimate e;
    e.addBase("texmap's code and libraries", memory::kProcessBytes);
    if (gpu) e.addBase("the Vulkan device and layers", memory::kVulkanDeviceBytes);
    return e;
}

memory::Estimate sceneEstimate(const Scene& scene, bool gpu, bool reference) {
    memory::SceneSides sides;
    sides.gpu = gpu;
    sides.reference = reference;
    sides.gpuVertexBytes = sizeof(gpu::Vertex);
    memory::Estimate e = processEstimate(gpu);
    e.add(memory::sceneParts(scene, sides));
    return e;
}

memory::Estimate gpuFrameEstimate(const Args& a, const Scene& scene) {
    memory::Estimate e = sceneEstimate(scene, true, a.check);
    e.add(memory::gpuCapture(a.width, a.height, samplesPerAxis(a)));
    if (a.check)  // held whole for the comparison (from the cache or rendered)
        e.add("reference frame with bounds",
              uint64_t(a.width) * uint64_t(a.height) * memory::kReferencePixelBytes);
    return e;
}

int refuseBenchOverLimit(const Args& a, const std::string& name) {
    memory::Estimate e = processEstimate(true);
    const uint64_t pixels = uint64_t(a.width) * uint64_t(a.height);
    if (name == "noise" || name == "filtering") {
        // Per lookup: its input (three vec4, 48 bytes) on the host and in a GPU buffer, and up to
        // 12 result arrays of a vec4 each held at once (the GPU rows, the CPU references, OIIO's).
        e.add("bench " + name + " lookups (" + std::to_string(pixels) + ")", pixels * (2 * 48));
        e.add("bench " + name + " results", pixels * 12 * 16);
    } else if (name == "envmap") {
        // Its largest cube (bench_envmap.cpp: faces up to 1024): the RGBA32F chain of six faces,
        // and a surroundings face rendered at that size.
        e.add("bench envmap cube 1024^2 x 6", 6 * memory::mipChainTexels(1024, 1024) * 16);
        e.add(memory::gpuCapture(1024, 1024, 1));
        return refuseOverLimit(a, e, "bench envmap at its largest cube, 1024^2 x 6");
    } else if (name == "sensitivity") {
        // One scene at a time: its GPU frame and the reference with its bounds, held for every
        // graded defect's comparison.
        e.add(memory::gpuCapture(a.width, a.height, samplesPerAxis(a)));
        e.add("reference frame with bounds", pixels * memory::kReferencePixelBytes);
    } else {
        e.add(memory::gpuCapture(a.width, a.height, samplesPerAxis(a)));
    }
    return refuseOverLimit(
        a, e, "bench " + name + " at " + std::to_string(a.width) + "x" + std::to_string(a.height));
}

int refuseViewOverLimit(const Args& a, const std::string& scenePath) {
    auto scene = loadScene(scenePath, a.overrides);
    if (!scene) return 0;
    memory::Estimate e = sceneEstimate(*scene, true, false);
    e.add("swapchain images (3)", 3 * uint64_t(a.width) * uint64_t(a.height) * 4);
    e.add(memory::gpuCapture(a.width, a.height, samplesPerAxis(a)));
    return refuseOverLimit(a, e, describeRequest("view", scenePath, a));
}

int refuseReportOverLimit(const Args& a, const std::vector<report::PlannedPoint>& points,
                          const std::vector<report::ReferenceRequest>& references) {
    memory::Estimate e = processEstimate(true);
    uint64_t referenceBytes = 0;
    for (const report::ReferenceRequest& r : references)
        referenceBytes += uint64_t(r.width) * uint64_t(r.height) * memory::kReferencePixelBytes;
    e.add(std::to_string(references.size()) + " reference frames", referenceBytes);
    memory::Estimate largest;
    for (const report::PlannedPoint& p : points) {
        memory::Estimate point = memory::gpuCapture(p.width, p.height, p.point.samplesPerAxis);
        if (point.total() > largest.total()) largest = point;
    }
    e.add(largest);
    const std::string size = points.empty() ? ""
                                            : " at " + std::to_string(points[0].width) + "x" +
                                                  std::to_string(points[0].height);
    return refuseOverLimit(a, e,
                           "bench report of " + std::to_string(points.size()) + " points" + size);
}

}  // namespace texmap::cli
