// The high-quality CPU reference of `texmap bench report` and `texmap render --check`: the
// reference renderer (engine/reference, double precision) with k x k stratified samples per pixel
// and no bounds, cached on disk under a hash of everything it depends on, so a rerun is quick.
#pragma once

#include <string>
#include <vector>

#include "core/frame.h"
#include "core/result.h"

namespace texmap::report {

// The truth's stratified samples per axis, and the coarser one whose difference from it shows
// the truth's convergence.
inline constexpr int kTruthSamplesPerAxis = 8;
inline constexpr int kConvergenceSamplesPerAxis = 4;

struct ReferenceRequest {
    std::string scenePath;
    std::vector<std::string> overrides;  // --set strings, applied in order
    int width = 0, height = 0;
    int samplesPerAxis = kTruthSamplesPerAxis;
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

// $TEXMAP_REFERENCE_CACHE, else $XDG_CACHE_HOME/texmap/reference, else ~/.cache/texmap/reference.
std::string defaultReferenceCacheDir();

class ReferenceCache {
  public:
    // An empty `dir` caches nothing.
    explicit ReferenceCache(std::string dir);
    // The cache key: a 128-bit hash of the scene file's text, the overrides, the size and the
    // samples per axis, the reference's fixed settings, the content of every file the scene
    // reads (textures, the environment image) and the source text of the reference and of the
    // core it uses (engine/reference, engine/core under TEXMAP_SOURCE_DIR), so that a change to
    // any of them makes a new reference instead of reusing a stale one.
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
