// Peak memory of a request, estimated from the request before it starts (docs/memory.md): each
// command adds the terms of what it will hold at once (frames, bands, capture targets, meshes,
// BVHs, textures with their mip chains, cube faces) and refuses above a limit, with a message that
// names the estimate, its largest terms and the limit. The counts are the byte sizes of the
// vectors and images the engine allocates (the sizeof of their elements), not measurements.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "result.h"

namespace texmap {

struct Scene;

namespace memory {

// One named part of an estimate.
struct Term {
    std::string what;
    uint64_t bytes = 0;
    bool base = false;  // held before any request (kProcessBytes, kVulkanDeviceBytes)
};

struct Estimate {
    std::vector<Term> terms;
    void add(const std::string& what, uint64_t bytes);
    void addBase(const std::string& what, uint64_t bytes);
    void add(const Estimate& other);
    uint64_t total() const;
};

// Bytes per pixel of what holds a frame (core/frame.h; a vec4 is 16 bytes):
// a frame's colour (rgba)
inline constexpr uint64_t kFramePixelBytes = 16;
// a reference frame: rgba, lower, upper (16 each), region (4) and bound rules (1)
inline constexpr uint64_t kReferencePixelBytes = 3 * 16 + 4 + 1;
// a reference pixel as written to EXR: R G B A region lower.RGB upper.RGB rules, 32-bit floats
inline constexpr uint64_t kReferenceExrPixelBytes = 12 * 4;
// OpenEXR's writer, per thread of its pool (OpenImageIO gives it every hardware thread): two line
// buffers of 16 rows, each raw and compressed (at most the raw size), per pixel of a row
// (measured: 29 MiB a buffer at 20000 pixels a row, docs/memory.md)
inline constexpr uint64_t kExrWriterRowBytes = 2 * 16 * 2 * kReferenceExrPixelBytes;
// a GPU capture, per pixel of the k-times larger target: the RGBA32F colour image (16), the
// D32 depth image (4), the host read-back buffer (16), the frame read from it (16 + coverage 1)
inline constexpr uint64_t kCapturePixelBytes = 16 + 4 + 16 + 16 + 1;
// the reference's texels (engine/reference/sampler.h TextureLevel: a dvec4 per texel)
inline constexpr uint64_t kReferenceTexelBytes = 32;
// the reference's BVH (engine/reference/bvh.h): a triangle (three dvec3 and two ids) and a node
// (two dvec3 bounds and two ids); a binary tree over n triangles has at most 2n - 1 nodes.
inline constexpr uint64_t kBvhTriangleBytes = 3 * 24 + 8;
inline constexpr uint64_t kBvhNodeBytes = 2 * 24 + 8;
// What a process holds before any request, measured, not counted (the peak RSS, /usr/bin/time -v,
// of the texmap executable on Debian 12, 2026-12-25, docs/memory.md): its code and libraries
// (`texmap reference` at 64x48: 137 MiB), and the Vulkan device with lavapipe and the validation
// layer on top (`texmap render` at 64x48: 223 MiB, so 86 MiB more).
inline constexpr uint64_t kProcessBytes = uint64_t(140) << 20;
inline constexpr uint64_t kVulkanDeviceBytes = uint64_t(90) << 20;
// The reference streams its rows in bands of about this many bytes (reference.h renderBands).
inline constexpr uint64_t kStreamBandBytes = uint64_t(64) << 20;

// Texels of a full mip chain by the spec's sizing (level n+1 is max(1, floor(size_n / 2)) per
// axis) down to 1x1x1; only level 0 when `mipmapped` is false.
uint64_t mipChainTexels(uint64_t width, uint64_t height, uint64_t depth = 1, bool mipmapped = true);

// Rows per band of the streamed reference: as many as fit `bandBytes` with the band's two
// neighbouring rows at kReferencePixelBytes and the written rows at kReferenceExrPixelBytes per
// pixel; at least one, at most `height`.
int streamBandRows(int width, int height, uint64_t bandBytes = kStreamBandBytes);

// The reference's frame part: the whole frame with bounds and its written copy (writeFrame's
// buffer), or, `streamed`, a band of `rows` rows with the rows above and below it (whose region
// ids its bounds read) and the band as written.
// `writerThreads`: OpenEXR's threads (kExrWriterRowBytes each), std::thread::hardware_concurrency.
Estimate referenceBand(int width, int rows, bool streamed, int writerThreads);
// A GPU capture of width x height at k*k samples per pixel: the k-times larger target and its
// read-back, the box-filtered frame and the written file's row buffer (EXR half: 8 bytes).
Estimate gpuCapture(int width, int height, int samplesPerAxis);

// The scene's parts, read from the loaded scene and the headers of its image files (nothing is
// decoded): the meshes as loaded; the reference's BVH and tangents (`reference`); the GPU's
// vertex and index buffers with their staging copies at `gpuVertexBytes` per vertex (`gpu`);
// each texture's decoded level 0 and its mip chain on each side that draws it; the environment
// image and cube.
struct SceneSides {
    bool reference = false;
    bool gpu = false;
    uint64_t gpuVertexBytes = 0;
};
Estimate sceneParts(const Scene& scene, const SceneSides& sides);

// The pixels of an image file, from its header only; 0 when it cannot be read (the command's own
// error follows).
uint64_t imagePixels(const std::string& path);
// An image file read whole (readFrame): colour, region and bounds (16 + 4 + 32), and the file's
// channels read as floats first (at most 12: a reference EXR).
inline constexpr uint64_t kReadFramePixelBytes = 16 + 4 + 32 + 12 * 4;

// The memory the machine can give: /proc/meminfo's MemAvailable, else sysconf's available
// physical pages times the page size; 0 when neither is known.
uint64_t availableBytes();

// "4G", "512M", "64K", "1000" (bytes); binary units (K = 2^10), an optional "B" or "iB" after the
// unit, a decimal fraction allowed ("1.5G"). Positive only.
Result<uint64_t> parseByteSize(const std::string& text);
// "21.3 GiB", "512.0 MiB", "900 B".
std::string formatBytes(uint64_t bytes);

// Ok when estimate.total() <= limit; else an error naming `request`, the estimate, its three
// largest terms beside the base ones (which it sums), and the limit (`limitSource` says where the
// limit came from).
Status checkLimit(const Estimate& estimate, uint64_t limit, const std::string& request,
                  const std::string& limitSource);

}  // namespace memory
}  // namespace texmap
