// The CPU reference renderer: ray casting in double precision, written from the conventions in
// the scene format (camera, lighting, materials, environment), never ported from the shaders, so
// that it disagrees with the GPU when the GPU is wrong.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "bvh.h"
#include "core/frame.h"
#include "core/result.h"
#include "core/scene.h"

namespace texmap::reference {

// Region ids (Frame::region): 0 is the background; a hit has 1 + hash mod (2^24 - 2); a pixel
// whose samples disagree gets kMixedRegion. All are < 2^24, so exactly representable as float.
constexpr uint32_t kBackgroundRegion = 0;
constexpr uint32_t kMixedRegion = 0xFFFFFF;

struct Options {
    int width = 0, height = 0;
    // k: k*k stratified samples per pixel at ((i+0.5)/k, (j+0.5)/k) inside the pixel,
    // box-averaged.
    int samplesPerAxis = 1;
    int threads = 0;  // 0 = std::thread::hardware_concurrency()
    // Latitude-longitude image (linear RGBA), used when scene.environment.image is set.
    const Frame* environment = nullptr;
    // How far (in output pixels) the GPU's effective sample point may be from the pixel centre:
    // vertices are snapped to 2^-subPixelPrecisionBits of a pixel (8 bits on lavapipe), so a
    // silhouette or a hard texture edge can move by about that much. 4 * 2^-8 leaves room for the
    // float32 transform. At discontinuity pixels (3x3 region ids differ) the reference samples
    // the points at +-positionTolerance around each sample and stores their per-channel min and
    // max in Frame::lower / Frame::upper; 0 leaves the bounds out.
    double positionTolerance = 4.0 / 256.0;
};

// Renders the scene: linear RGBA (alpha 1) and a region id per pixel. The result is the same,
// bit for bit, for any thread count.
Result<Frame> render(const Scene& scene, const Options& options);

// What one camera ray sees, in double precision (before the frame's float storage).
struct Sample {
    glm::dvec3 color{0.0};  // linear RGB; alpha is always 1
    uint32_t region = kBackgroundRegion;
    bool hit = false;
    // The rest only for a hit.
    double depth = 0.0;  // view-space depth = the ray parameter (the direction is not unit)
    uint32_t object = 0;
    uint32_t triangle = 0;
    glm::dvec3 objectPoint{0.0};  // b0 p0 + b1 p1 + b2 p2 in object space
    glm::dvec3 worldPoint{0.0};
    glm::dvec3 normal{0.0};  // world-space shading normal, unit
    glm::dvec3 albedo{0.0};
};

// The scene prepared for ray casting (world-space triangles in a BVH, materials checked).
// It copies what it needs from the scene; `environment` must outlive it.
class Tracer {
  public:
    static Result<Tracer> create(const Scene& scene, const Frame* environment = nullptr);

    // The camera ray through image position (px, py) of a width x height image (pixel (x, y)
    // has its centre at (x + 0.5, y + 0.5), row 0 at the top); its component along the view
    // direction is 1.
    glm::dvec3 rayDirection(double px, double py, int width, int height) const;
    Sample trace(double px, double py, int width, int height) const;
    // What the camera sees along `direction` (from the camera position, any length; depth is
    // in units of its length).
    Sample traceDirection(const glm::dvec3& direction) const;

  private:
    struct Object {
        std::shared_ptr<const Mesh> mesh;
        glm::dmat4 model{1.0};
        glm::dmat3 normalMatrix{1.0};  // transpose(inverse(mat3(model)))
        size_t material = 0;
    };

    Tracer() = default;
    glm::dvec3 background(const glm::dvec3& direction) const;

    Camera camera_;
    glm::dvec3 forward_{0.0}, right_{0.0}, up_{0.0};
    double tanHalfFovY_ = 0.0;
    std::vector<Object> objects_;
    std::vector<MaterialDesc> materials_;
    std::vector<Light> lights_;
    glm::dvec3 ambient_{0.0};
    Environment environment_;
    const Frame* environmentImage_ = nullptr;  // set only when the scene uses one
    std::shared_ptr<const Bvh> bvh_;
};

// Latitude-longitude coordinates of a direction: with d = normalize(direction),
// u = 0.5 + atan2(d.x, -d.z) / (2 pi), v = acos(clamp(d.y, -1, 1)) / pi.
glm::dvec2 latLongCoordinates(const glm::dvec3& direction);
// Bilinear lookup by Vulkan's rules (texel centres at +0.5): x = u w - 0.5, i0 = floor(x),
// alpha = x - i0, likewise in v; REPEAT on the u indices (each wrapped separately) and
// CLAMP_TO_EDGE on the v indices. RGB only.
glm::dvec3 sampleLatLong(const Frame& image, double u, double v);

// The region id of a hit: 1 + hash(object, group, material region) mod (2^24 - 2).
uint32_t hitRegion(uint32_t object, uint32_t group, uint32_t materialRegion);

}  // namespace texmap::reference
