// The memory limit every command checks its request against before it starts (docs/memory.md):
// --memory-limit SIZE, else the machine's available memory; the estimates come from
// engine/core/memory_estimate.h.
#pragma once

#include <string>

#include "cli.h"
#include "core/memory_estimate.h"
#include "core/scene.h"
#include "report_plan.h"

namespace texmap::cli {

// 0 when `estimate` fits the limit; else prints the refusal (the request, the estimate, its
// largest parts, the limit and where it came from) and returns kExitError. The estimates below
// start with the process itself (memory::kProcessBytes), and kVulkanDeviceBytes where a device is
// opened.
int refuseOverLimit(const Args& a, const memory::Estimate& estimate, const std::string& request);
// The limit in bytes: --memory-limit, else the machine's available memory (0: unknown).
uint64_t memoryLimit(const Args& a);

// "render of SCENE at WxH, N spp": how a refusal names the request.
std::string describeRequest(const std::string& command, const std::string& scene, const Args& a);

// The scene on the GPU (meshes at the renderer's vertex size, textures, cube) and/or in the
// reference (BVH, double-precision textures).
memory::Estimate sceneEstimate(const Scene& scene, bool gpu, bool reference);
// The process, and with `gpu` the Vulkan device (memory_estimate.h: measured allowances).
memory::Estimate processEstimate(bool gpu);

// A GPU frame of the request's size and samples: the scene on the GPU and the capture; with
// --check also the whole reference frame the check compares against.
memory::Estimate gpuFrameEstimate(const Args& a, const Scene& scene);

// The benchmarks (texmap bench NAME) at the request's size: the GPU captures of their frames,
// and for noise and filtering the lookups' inputs and results (an allowance per lookup, see
// docs/memory.md). 0 or kExitError as refuseOverLimit.
int refuseBenchOverLimit(const Args& a, const std::string& name);

// The viewer of `scenePath` (loaded here once more, for its meshes and textures): the scene on the
// GPU, its swapchain's images (three BGRA8) and a capture of the window's size (screenshots).
// 0 or kExitError as refuseOverLimit; a scene that does not load is left to the viewer.
int refuseViewOverLimit(const Args& a, const std::string& scenePath);

// bench report: every reference its points need, held at once for the measuring phase (whole
// reference frames, from the cache or rendered), and the largest point's GPU capture.
int refuseReportOverLimit(const Args& a, const std::vector<report::PlannedPoint>& points,
                          const std::vector<report::ReferenceRequest>& references);

}  // namespace texmap::cli
