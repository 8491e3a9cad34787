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

// Per object (indexed by BvhTriangle::object, objectCount of them) and triangle (by
// BvhTriangle::triangle): bit e set when the triangle's edge e (corner e to corner (e + 1) mod 3:
// v0-v1, v1-v2, v2-v0) is open, i.e. no other triangle in `triangles` has an edge with the same
// two endpoints (bit-identical world coordinates, either order): a mesh's boundary, or one side of
// a T-junction.
std::vector<std::vector<uint8_t>> openEdgeMasks(const std::vector<BvhTriangle>& triangles,
                                                size_t objectCount);

class Bvh {
  public:
    // Degenerate triangles are dropped here.
    explicit Bvh(std::vector<BvhTriangle> triangles);

    // The nearest hit with tMin <= t <= tMax. Equal t is broken by the smaller (object,
    // triangle), so the answer does not depend on the tree's layout or traversal order.
    std::optional<RayHit> intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                    double tMin, double tMax) const;

    // A half-space {p : dot(normal, p) >= offset}.
    struct HalfSpace {
        glm::dvec3 normal{0.0};
        double offset = 0.0;
    };
    // Every triangle in a leaf whose box meets each of the half-spaces: a superset of the
    // triangles that meet their intersection (a pyramid of camera rays, say), for the caller to
    // test one by one.
    std::vector<BvhTriangle> trianglesNear(const std::vector<HalfSpace>& region) const;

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
