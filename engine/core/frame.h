// A rendered frame on the CPU: linear RGBA in float, row 0 at the top, plus an optional
// per-pixel region id from the CPU reference (equal ids = the image is continuous between them).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "result.h"

namespace texmap {

// Region id of a pixel that itself straddles a discontinuity (e.g. a downsampled block whose
// samples had different ids); comparison treats its neighbourhood as a discontinuity.
inline constexpr uint32_t kMixedRegion = 0xFFFFFF;

// The rules by which the CPU reference widens a pixel's legal interval [lower, upper]
// (engine/reference/reference.h); the comparison reports the failing pixels inside each.
enum BoundRule : uint8_t {
    kRulePosition = 1,    // a discontinuity within the rasterizer's position error
    kRuleFootprint = 2,   // a noise octave clamp over the GPU's possible footprints
    kRuleTexture = 4,     // a texture lookup over the CTS's LOD interval and sub-texel precision
    kRuleBackground = 8,  // the environment's lat-long lookup within atan/acos's error
};
inline constexpr int kBoundRuleCount = 4;
const char* boundRuleName(int index);  // index i names bit 1 << i

struct Frame {
    int width = 0;
    int height = 0;
    // Linear, width * height, row-major from the top row. Rendered frames: alpha is the coverage,
    // the fraction of the pixel's samples where a surface was drawn (0 for the background).
    std::vector<glm::vec4> rgba;
    std::vector<uint32_t> region;  // empty, or width * height region ids (reference frames)
    // Empty, or per pixel the least and greatest legal value of each channel (reference frames):
    // at a discontinuity, what the scene shows within the rasterizer's position error of the
    // sample point, so a comparison can accept either side; elsewhere both equal rgba.
    std::vector<glm::vec4> lower, upper;
    // Empty, or per pixel 1 where the GPU drew a surface (GPU frames; the alpha of the target).
    std::vector<uint8_t> coverage;
    // Empty, or per pixel (reference frames with bounds) the BoundRule bits of the rules that
    // widened [lower, upper] beyond the pixel's value.
    std::vector<uint8_t> boundRules;

    Frame() = default;
    Frame(int w, int h) : width(w), height(h), rgba(size_t(w) * h, glm::vec4(0.0f)) {}
    glm::vec4& at(int x, int y) { return rgba[size_t(y) * width + x]; }
    const glm::vec4& at(int x, int y) const { return rgba[size_t(y) * width + x]; }
    bool hasRegions() const { return region.size() == rgba.size() && !region.empty(); }
    bool hasBoundRules() const { return boundRules.size() == rgba.size() && !rgba.empty(); }
    bool hasCoverage() const { return coverage.size() == rgba.size() && !rgba.empty(); }
    bool hasBounds() const {
        return lower.size() == rgba.size() && upper.size() == rgba.size() && !rgba.empty();
    }
};

// Writes .png (sRGB-encoded 8-bit, IEC 61966-2-1) or .exr (linear half float; the region ids, if
// any, as an extra 32-bit float channel "region"; with bounds, everything as 32-bit float plus
// channels lower.R, lower.G, lower.B, upper.R, upper.G, upper.B). Writes to a temporary file and
// renames it, so a failure leaves no partial output.
Status writeFrame(const std::string& path, const Frame& frame);
// Reads .png/.jpg (decoded from sRGB to linear) or .exr/.hdr (linear), with "region" and the
// bounds channels if present.
Result<Frame> readFrame(const std::string& path);

// Box-filters a frame rendered at (factor*w) x (factor*h) down to w x h (supersampling).
// A block keeps its region id when all its samples agree, else it gets kMixedRegion; it is covered
// when any of its samples is. Columns and
// rows beyond the last whole block are dropped; factor <= 1 returns a copy.
Frame downsample(const Frame& frame, int factor);

}  // namespace texmap
