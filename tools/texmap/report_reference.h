// The high-quality CPU reference of `texmap bench report` and `texmap render --check`: the
// reference renderer (engine/reference, double precision) with k x k stratified samples per pixel
// and no bounds, cached on disk under a hash of everything it depends on, so a rerun is quick.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/result.h"

namespace texmap::report {

// The truth: k x k samples per pixel at ((i + phase)/k, (j + phase)/k) (reference::Options),
// here 16 x 16 at the centres of their cells, (2i + 1)/32. It out-resolves every point of the
// sweep: more samples than its finest (8 x 8), and on none of the points' positions, since the
// GPU's k-times larger render samples a pixel at (i + 0.5)/k for k = 1, 2, 4, 8, all multiples of
// 1/16, and the truth's are odd multiples of 1/32, half the truth's own spacing from each.
inline constexpr int kTruthSamplesPerAxis = 16;
inline constexpr double kTruthSamplePhase = 0.5;
// The truth's own error is estimated as before issue 26, by a twin of half its samples per axis
// against it; the twin's 8 x 8 are every other of the truth's own positions per axis, (4i + 1)/32
// in the pixel's first half and (4i + 3)/32 in its second (phase 0.25, mirrored: their mean is
// the pixel's centre, as the truth's is), so on none of the points' positions either (the
// centred 8 x 8 grid would be the 64 spp point's).
inline constexpr int kConvergenceSamplesPerAxis = kTruthSamplesPerAxis / 2;
inline constexpr double kConvergenceSamplePhase = kTruthSamplePhase / 2;
inline constexpr bool kConvergenceMirroredPhase = true;

struct ReferenceRequest {
    std::string scenePath;
    std::vector<std::string> overrides;  // --set strings, applied in order
    int width = 0, height = 0;
    int samplesPerAxis = kTruthSamplesPerAxis;
    double samplePhase = kTruthSamplePhase;  // reference::Options::samplePhase
    bool mirroredPhase = false;              // reference::Options::mirroredPhase
    // The built-in spheres and planes as the exact shapes they tessellate (reference::Options),
    // the truth `texmap bench paths` holds both paths to.
    bool exactShapes = false;
};

struct ReferenceResult {
    Frame frame;
    bool fromCache = false;
    double renderMs = 0;  // the render's time (when it was rendered now, else when it was cached)
    std::string key;
    // Why the cached entry was not trusted (truncated, checksum, format), when one was found and
    // rendered again instead; empty otherwise.
    std::string discarded;
};

// "16x16 phase 0.5", "8x8 phase 0.25 mirrored": a request's sample pattern, as its cache key
// holds it.
std::string samplePatternName(const ReferenceRequest& request);
// The offsets in a pixel of the reference's samples for `request` (reference::pixelSampleOffsets).
std::vector<glm::dvec2> referenceSampleOffsets(const ReferenceRequest& request);
// The offsets of a GPU capture's samples at k samples per axis: it renders k times larger per
// axis and box-filters k x k blocks (gpu/capture.h), and Vulkan samples a pixel of the larger
// image at its centre (+0.5), so pixel (x, y) is sampled at ((i + 0.5)/k, (j + 0.5)/k).
std::vector<glm::dvec2> gpuSampleOffsets(int samplesPerAxis);
// Whether the reference of `request` traces any position a capture at k samples per axis samples
// (within 1e-9 of a pixel): then the error between them is arithmetic, not the capture's distance
// from the picture.
bool sharesSamplePositions(const ReferenceRequest& request, int gpuSamplesPerAxis);

// $TEXMAP_REFERENCE_CACHE, else $XDG_CACHE_HOME/texmap/reference, else ~/.cache/texmap/reference.
std::string defaultReferenceCacheDir();

class ReferenceCache {
  public:
    // An empty `dir` caches nothing.
    explicit ReferenceCache(std::string dir);
    // The cache key: a 128-bit hash of the scene file's text, the overrides, the size and the
    // sample pattern (samples per axis and phase), the reference's fixed settings, the content of
    // every file the scene reads (textures, the environment image) and the source text of the
    // reference and of the core it uses (engine/reference, engine/core under TEXMAP_SOURCE_DIR), so
    // that a change to any of them makes a new reference instead of reusing a stale one.
    Result<std::string> key(const ReferenceRequest& request) const;
    bool contains(const ReferenceRequest& request) const;
    // From the cache, or rendered on all cores (and stored).
    Result<ReferenceResult> get(const ReferenceRequest& request);
    const std::string& dir() const { return dir_; }

  private:
    std::string dir_;
    std::string codeHash_;
};

}  // namespace texmap::report
