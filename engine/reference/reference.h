// The CPU reference renderer: ray casting in double precision, written from the conventions in
// the scene format (camera, lighting, materials, environment), never ported from the shaders, so
// that it disagrees with the GPU when the GPU is wrong.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "bump.h"
#include "bvh.h"
#include "core/frame.h"
#include "core/result.h"
#include "core/scene.h"
#include "lighting.h"
#include "materials.h"
#include "sampler.h"

namespace texmap::reference {

// Region ids (Frame::region): 0 is the background; a hit has 1 + hash mod (2^24 - 2); a pixel
// whose samples disagree gets kMixedRegion. All are < 2^24, so exactly representable as float.
constexpr uint32_t kBackgroundRegion = 0;
constexpr uint32_t kMixedRegion = 0xFFFFFF;

// Where the GPU's footprint (dP/dx, dP/dy and the UV derivatives) comes from, which decides how
// wide the bounds of the footprint-dependent rules are.
enum class FootprintRule {
    // The raster path: finite differences per 2x2 quad (dFdx/dFdy), forward or backward and
    // possibly from the neighbouring row or column; the octave clamp is checked over
    // footprintInterval() and a texture's LOD over the interval of the sample and its 8
    // neighbours (the CTS's rule).
    FiniteDifferences,
    // The compute path: ray differentials per sample, the same definition as the reference's
    // (the neighbouring pixels' rays met with the hit's tangent plane), so the finite-difference
    // interval collapses to the sample's own footprint and a texture's LOD interval to the
    // sample's own (still widened by the spec's LOD precision).
    RayDifferentials,
};

struct Options {
    int width = 0, height = 0;
    // k: k*k stratified samples per pixel at ((i+phase)/k, (j+phase)/k) inside the pixel,
    // box-averaged (pixelSampleOffsets).
    int samplesPerAxis = 1;
    // Where each sample sits in its 1/k x 1/k cell, in [0, 1) of the cell: 0.5 is its centre
    // (where the GPU's k-times larger render samples).
    double samplePhase = 0.5;
    // The cells of the pixel's second half per axis (i >= k/2, k even) at 1 - samplePhase, so that
    // the samples are symmetric about the pixel's centre (their mean is the centre): at phase
    // 0.25 these are every other sample per axis of the 2k grid at phase 0.5 (indices 0, 2, ..,
    // k - 2, then k + 1, k + 3, .., 2k - 1), one in each 1/k cell.
    bool mirroredPhase = false;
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
    // Widen the bounds where a noise material's octave clamp depends on the footprint: the colour
    // is evaluated over footprintInterval() (the GPU's possible derivatives) and its extremes go
    // into lower/upper. Off: the bounds follow positionTolerance only.
    bool footprintBounds = true;
    // The device's precision for textured materials' bounds (VkPhysicalDeviceLimits).
    int subTexelPrecisionBits = 8;
    int mipmapPrecisionBits = 4;
    // The compute path's rules (computePathOptions): its built-in spheres and planes are the
    // exact shapes (exact_shapes.h), not their triangles; and its footprint rule.
    bool exactShapes = false;
    FootprintRule footprint = FootprintRule::FiniteDifferences;
};

// The offsets from a pixel's top-left corner of its samples, in the order they are summed (row
// j, then column i): ((i + phase_i) / k, (j + phase_j) / k) for i, j in 0 .. k - 1, with
// phase_i = samplePhase, or 1 - samplePhase for i >= k/2 when mirrored. render() and the bounds
// sample exactly these.
std::vector<glm::dvec2> pixelSampleOffsets(int samplesPerAxis, double samplePhase,
                                           bool mirroredPhase = false);

// `options` with the compute path's rules: exact shapes and the ray-differential footprint.
Options computePathOptions(Options options);

// Renders the scene: linear RGB, alpha the fraction of the pixel's samples that see a surface
// (0 for background, as the GPU's coverage), and a region id per pixel. The result is the same,
// bit for bit, for any thread count.
Result<Frame> render(const Scene& scene, const Options& options);

// The same frame in bands of `bandRows` rows (the last may be shorter), top band first, each
// handed to `sink` with the image row of its first row, so that a large frame can be written as
// it is made instead of held whole (docs/memory.md). The bands are render()'s rows bit for bit:
// a pixel depends only on its own samples and, for the bounds, its neighbours' region ids, which
// are traced again for the row above and below each band. A sink's error stops the render.
using BandSink = std::function<Status(int firstRow, Frame& band)>;
Status renderBands(const Scene& scene, const Options& options, int bandRows, const BandSink& sink);

// What one camera ray sees, in double precision (before the frame's float storage).
struct Sample {
    glm::dvec3 color{0.0};  // linear RGB (the frame's alpha counts the samples with `hit`)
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
    glm::dvec2 uv{0.0}, dUVdx{0.0}, dUVdy{0.0};  // mesh UV and its change per sample step
    glm::dvec3 irradiance{0.0};  // colour = albedo * irradiance + specular (surface_options.h)
    glm::dvec3 specular{0.0};    // the Blinn-Phong term (0 for Lambert)
    // Environment mapping (core/surface_options.h): colour = (1 - k) (albedo irradiance +
    // specular) + k environment, with E = intensity * cube(reflected) at reflectionLod.
    double reflectance = 0.0;
    glm::dvec3 reflected{0.0};  // world space, unit
    double reflectionLod = 0.0;
    glm::dvec3 environment{0.0};
    // Object-space footprint (SurfaceHit::dPdx/dPdy): zero without ray differentials, infinite
    // where a differential ray is parallel to the triangle's plane or meets it behind the camera.
    glm::dvec3 dPdx{0.0}, dPdy{0.0};
};

// The directions of the camera rays one sample-grid step to the right (+x) and down (+y) of a
// sample (any length, like the sample's own direction).
struct RayDifferential {
    glm::dvec3 dx{0.0}, dy{0.0};
};

// The scene prepared for ray casting (world-space triangles in a BVH, materials checked).
// It copies what it needs from the scene; `environment` must outlive it.
class Tracer {
  public:
    // `threads` bakes the baked noise materials' fields (0 = hardware_concurrency); the result
    // does not depend on it.
    // `exactShapes`: the built-in spheres and planes are intersected exactly (Options).
    static Result<Tracer> create(const Scene& scene, const Frame* environment = nullptr,
                                 int threads = 0, bool exactShapes = false);

    // The camera ray through image position (px, py) of a width x height image (pixel (x, y)
    // has its centre at (x + 0.5, y + 0.5), row 0 at the top); its component along the view
    // direction is 1.
    glm::dvec3 rayDirection(double px, double py, int width, int height) const;
    // With k = samplesPerAxis the sample grid's spacing is 1/k pixel, and the footprint comes
    // from the ray differentials through (px + 1/k, py) and (px, py + 1/k) (pbrt's method: the
    // GPU renders a k-times larger image and differentiates per pixel of that image).
    Sample trace(double px, double py, int width, int height, int samplesPerAxis = 1) const;
    RayDifferential rayDifferential(double px, double py, int width, int height,
                                    int samplesPerAxis = 1) const;
    // What the camera sees along `direction` (from the camera position, any length; depth is
    // in units of its length). Without `differential` the footprint is zero (no octave clamp).
    Sample traceDirection(const glm::dvec3& direction,
                          const RayDifferential* differential = nullptr) const;
    // As traceDirection, with the material's footprint set to `objectFootprint` (object-space
    // length of one sample step) instead of one from ray differentials.
    Sample traceWithFootprint(const glm::dvec3& direction, double objectFootprint) const;
    // The interval of object-space footprints a GPU may use for the sample at (px, py): its
    // derivatives are finite differences over one sample step within the hit triangle's plane
    // (helper invocations extrapolate the same triangle), taken forward or backward, and per 2x2
    // quad possibly from the neighbouring row or column (coarse derivatives, as the CTS allows by
    // taking the LOD interval over a pixel and its neighbours). Each candidate is
    // max(|dP/dx|, |dP/dy|); the result is their min and max. Empty for a miss.
    std::optional<std::pair<double, double>> footprintInterval(double px, double py, int width,
                                                               int height,
                                                               int samplesPerAxis) const;
    // Positions inside the image square [px - h, px + h] x [py - h, py + h], one per triangle
    // whose projection meets the square (clipped at the near plane): the mean of the corners of
    // that triangle's part of the square, so a ray there meets the triangle however thin it is.
    // The position rule's own samples (a 3x3 grid over the square) can miss a sliver that the
    // rasterizer's vertex snapping lets cover the sample (tracer_coverage.cpp).
    std::vector<glm::dvec2> coveringPositions(double px, double py, int width, int height,
                                              double h) const;
    // Whether the hit's triangle has an open edge (one no other triangle of the scene shares,
    // endpoint for endpoint: a mesh boundary or a T-junction) whose projection meets that square:
    // there the rasterizer's vertex snapping may open a crack through which the surface behind
    // shows (tracer_coverage.cpp). False for exact shapes.
    bool openEdgeNear(uint32_t object, uint32_t triangle, double px, double py, int width,
                      int height, double h) const;
    // As trace, but what the ray sees beyond view depth `depth` (the next surface behind a hit
    // there; a relative 1e-9 beyond it, so the hit's own coplanar neighbours are not it).
    Sample traceBehind(double px, double py, int width, int height, int samplesPerAxis,
                       double depth) const;
    const MaterialContext& materialContext() const { return *materialContext_; }
    // The environment cube (environment_cube.h), or null when the scene reflects nothing.
    const Texture* environmentCube() const { return environmentCube_.get(); }

  private:
    struct Object {
        std::shared_ptr<const Mesh> mesh;
        glm::dmat4 model{1.0};
        glm::dmat3 normalMatrix{1.0};   // transpose(inverse(mat3(model)))
        glm::dmat3 inverseLinear{1.0};  // inverse(mat3(model)): world offsets to object offsets
        size_t material = 0;
        // Per vertex of the mesh (core/tangents.h), for bumped materials; else null.
        std::shared_ptr<const std::vector<glm::vec4>> tangents;
        MeshShape exact = MeshShape::Triangles;  // exactShapes: intersected as this shape
    };
    // The nearest hit along the camera ray `direction`: the BVH's triangles and, with exact
    // shapes, the spheres and planes (exact_shapes.h, tracer_hits.cpp); an exact hit is the
    // triangle 0 of its tangent triangle, at barycentric (1, 0, 0).
    std::optional<RayHit> closestHit(const glm::dvec3& direction, double tMin) const;
    // The mesh whose triangle a hit names: the object's, or for an exact shape the tangent
    // triangle of this thread's last closestHit.
    const Mesh& hitMesh(const RayHit& hit) const;

    Tracer() = default;
    // tMin: the nearest view depth seen (< 0: the near plane).
    Sample shade(const glm::dvec3& direction, const RayDifferential* differential,
                 const double* objectFootprint, double tMin = -1.0) const;
    glm::dvec3 background(const glm::dvec3& direction) const;
    // The material's normal `normal` bumped by its surface options (unchanged without a bump).
    glm::dvec3 bumpedShadingNormal(const Object& object, const RayHit& hit,
                                   const SurfaceHit& surface, const glm::dvec3& normal) const;
    // The lighting terms of the sample (sample.normal, sample.worldPoint), per the material's
    // options: at the sample (Phong) or at the triangle's corners, interpolated (Gouraud).
    LightingTerms shadingTerms(const Object& object, const RayHit& hit, const Sample& sample,
                               const glm::dvec3& toEye) const;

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
    // Per object and triangle: bit e set when edge e (corner e to corner e + 1) is open
    // (openEdgeNear); filled from the BVH's world-space triangles.
    std::vector<std::vector<uint8_t>> openEdges_;
    std::vector<uint32_t> exactObjects_;  // objects intersected as exact shapes
    std::shared_ptr<const MaterialContext> materialContext_;
    std::shared_ptr<const BumpTextures> bumpTextures_;
    std::shared_ptr<const Texture> environmentCube_;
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
