// A bounding volume hierarchy over world-space triangles, in double precision, for the CPU
// reference. Rays are tested two-sided with a watertight ray/triangle test (shared edges and
// vertices are never missed by both neighbours), so the reference has no cracks of its own.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace texmap::reference {

struct BvhTriangle {
    glm::dvec3 v0, v1, v2;  // world space
    uint32_t object = 0;    // index into Scene::objects
    uint32_t triangle = 0;  // index into that object's mesh triangles
};

struct RayHit {
    double t = 0.0;               // ray parameter: origin + t * direction
    glm::dvec3 barycentric{0.0};  // weights of v0, v1, v2; they sum to 1
    uint32_t object = 0;
    uint32_t triangle = 0;
};

// Watertight ray/triangle intersection (the shear-and-scale edge-function formulation of
// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection", JCGT 2013), accepting both
// windings. Returns a hit only for tMin <= t <= tMax. `object` and `triangle` are left 0.
std::optional<RayHit> intersectTriangle(const glm::dvec3& origin, const glm::dvec3& direction,
                                        const glm::dvec3& v0, const glm::dvec3& v1,
                                        const glm::dvec3& v2, double tMin, double tMax);

// True when the triangle has (numerically) no area, so it can never be hit meaningfully.
bool isDegenerate(const glm::dvec3& v0, const glm::dvec3& v1, const glm::dvec3& v2);

class Bvh {
  public:
    // Degenerate triangles are dropped here.
    explicit Bvh(std::vector<BvhTriangle> triangles);

    // The nearest hit with tMin <= t <= tMax. Equal t is broken by the smaller (object,
    // triangle), so the answer does not depend on the tree's layout or traversal order.
    std::optional<RayHit> intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                    double tMin, double tMax) const;

    size_t triangleCount() const { return triangles_.size(); }

  private:
    struct Node {
        glm::dvec3 lo{0.0}, hi{0.0};
        uint32_t first = 0;  // leaf: first triangle; inner: index of the left child
        uint32_t count = 0;  // leaf: number of triangles; inner: 0 (right child = left + 1)
    };

    void build(uint32_t index, uint32_t first, uint32_t count, std::vector<glm::dvec3>& centroids);

    std::vector<BvhTriangle> triangles_;
    std::vector<Node> nodes_;
};

}  // namespace texmap::reference
