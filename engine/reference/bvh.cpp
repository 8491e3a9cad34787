#include "bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace texmap::reference {

namespace {

constexpr uint32_t kLeafSize = 4;

int largestAxis(const glm::dvec3& v) {
    return v.x >= v.y && v.x >= v.z ? 0 : (v.y >= v.z ? 1 : 2);
}

// Edge functions of the sheared triangle (Woop et al. 2013, section 3): U weighs v0, V v1, W v2.
template <typename Real>
void edgeFunctions(Real ax, Real ay, Real bx, Real by, Real cx, Real cy, Real& u, Real& v,
                   Real& w) {
    u = cx * by - cy * bx;
    v = ax * cy - ay * cx;
    w = bx * ay - by * ax;
}

// Whether the ray's parameter interval [tMin, tMax] meets the box; an axis the ray does not
// move along is tested by position, which avoids 0 * inf.
bool rayMeetsBox(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& lo,
                 const glm::dvec3& hi, double tMin, double tMax) {
    for (int a = 0; a < 3; ++a) {
        if (direction[a] == 0.0) {
            if (origin[a] < lo[a] || origin[a] > hi[a]) return false;
            continue;
        }
        double t0 = (lo[a] - origin[a]) / direction[a];
        double t1 = (hi[a] - origin[a]) / direction[a];
        if (t0 > t1) std::swap(t0, t1);
        tMin = std::max(tMin, t0);
        tMax = std::min(tMax, t1);
        if (tMin > tMax) return false;
    }
    return true;
}

// a is nearer than b: smaller t, then smaller (object, triangle).
bool nearer(const RayHit& a, const RayHit& b) {
    if (a.t != b.t) return a.t < b.t;
    if (a.object != b.object) return a.object < b.object;
    return a.triangle < b.triangle;
}

}  // namespace

bool isDegenerate(const glm::dvec3& v0, const glm::dvec3& v1, const glm::dvec3& v2) {
    const glm::dvec3 e1 = v1 - v0, e2 = v2 - v0;
    const double area2 = glm::length(glm::cross(e1, e2));
    // Relative to the edge lengths: |e1 x e2| = |e1||e2| sin(angle), so this rejects triangles
    // whose edges are collinear to about 1e-14 radians (and all with a zero-length edge).
    return !(area2 > 1e-14 * glm::length(e1) * glm::length(e2));
}

std::optional<RayHit> intersectTriangle(const glm::dvec3& origin, const glm::dvec3& direction,
                                        const glm::dvec3& v0, const glm::dvec3& v1,
                                        const glm::dvec3& v2, double tMin, double tMax) {
    // Permute axes so that the ray travels mainly along kz, then shear the triangle (relative to
    // the origin) so that the ray becomes the +z axis with unit speed.
    const int kz = largestAxis(glm::abs(direction));
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (direction[kz] < 0.0) std::swap(kx, ky);  // keeps the winding (U, V, W signs) consistent
    if (direction[kz] == 0.0) return std::nullopt;
    const double sx = direction[kx] / direction[kz];
    const double sy = direction[ky] / direction[kz];
    const double sz = 1.0 / direction[kz];

    const glm::dvec3 a = v0 - origin, b = v1 - origin, c = v2 - origin;
    const double ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
    const double bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
    const double cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];

    double u, v, w;
    edgeFunctions(ax, ay, bx, by, cx, cy, u, v, w);
    // An exact zero means the ray passes (to double precision) through an edge: decide it in
    // more precision so that neighbouring triangles agree (the paper's fallback).
    if (u == 0.0 || v == 0.0 || w == 0.0) {
        long double lu, lv, lw;
        edgeFunctions<long double>(ax, ay, bx, by, cx, cy, lu, lv, lw);
        u = double(lu);
        v = double(lv);
        w = double(lw);
    }
    // Two-sided: all edge functions of one sign (zeros allowed on either side).
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return std::nullopt;
    const double det = u + v + w;
    if (det == 0.0) return std::nullopt;

    const double az = sz * a[kz], bz = sz * b[kz], cz = sz * c[kz];
    const double t = (u * az + v * bz + w * cz) / det;
    if (!(t >= tMin && t <= tMax)) return std::nullopt;

    RayHit hit;
    hit.t = t;
    hit.barycentric = glm::dvec3(u, v, w) / det;
    return hit;
}

Bvh::Bvh(std::vector<BvhTriangle> triangles) {
    std::erase_if(triangles,
                  [](const BvhTriangle& tri) { return isDegenerate(tri.v0, tri.v1, tri.v2); });
    triangles_ = std::move(triangles);
    if (triangles_.empty()) return;
    std::vector<glm::dvec3> centroids;
    centroids.reserve(triangles_.size());
    for (const BvhTriangle& tri : triangles_) centroids.push_back((tri.v0 + tri.v1 + tri.v2) / 3.0);
    nodes_.reserve(2 * triangles_.size());
    nodes_.emplace_back();
    build(0, 0, uint32_t(triangles_.size()), centroids);
}

// Fills node `index` for triangles [first, first + count): a median split on the axis of
// largest centroid extent. Both children are allocated together, so the right one is left + 1.
void Bvh::build(uint32_t index, uint32_t first, uint32_t count,
                std::vector<glm::dvec3>& centroids) {
    glm::dvec3 lo(INFINITY), hi(-INFINITY), cLo(INFINITY), cHi(-INFINITY);
    for (uint32_t i = first; i < first + count; ++i) {
        const BvhTriangle& tri = triangles_[i];
        for (const glm::dvec3& p : {tri.v0, tri.v1, tri.v2}) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        cLo = glm::min(cLo, centroids[i]);
        cHi = glm::max(cHi, centroids[i]);
    }
    // Pad the box so that rounding in the slab test can never cull a ray the (watertight)
    // triangle test would hit.
    const glm::dvec3 pad = 1e-9 * (hi - lo + glm::max(glm::abs(lo), glm::abs(hi))) + 1e-300;
    nodes_[index].lo = lo - pad;
    nodes_[index].hi = hi + pad;

    if (count <= kLeafSize) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return;
    }
    const int axis = largestAxis(cHi - cLo);
    const uint32_t half = count / 2;
    std::vector<uint32_t> order(count);
    std::iota(order.begin(), order.end(), first);
    // Ties broken by index, so the tree depends only on the input order.
    std::nth_element(order.begin(), order.begin() + half, order.end(), [&](uint32_t x, uint32_t y) {
        if (centroids[x][axis] != centroids[y][axis])
            return centroids[x][axis] < centroids[y][axis];
        return x < y;
    });
    std::vector<BvhTriangle> tris(count);
    std::vector<glm::dvec3> cents(count);
    for (uint32_t i = 0; i < count; ++i) {
        tris[i] = triangles_[order[i]];
        cents[i] = centroids[order[i]];
    }
    std::copy(tris.begin(), tris.end(), triangles_.begin() + first);
    std::copy(cents.begin(), cents.end(), centroids.begin() + first);

    const uint32_t left = uint32_t(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[index].first = left;
    nodes_[index].count = 0;
    build(left, first, half, centroids);
    build(left + 1, first + half, count - half, centroids);
}

std::optional<RayHit> Bvh::intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                     double tMin, double tMax) const {
    std::optional<RayHit> best;
    if (nodes_.empty()) return best;
    uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        const double limit = best ? best->t : tMax;
        if (!rayMeetsBox(origin, direction, node.lo, node.hi, tMin, limit)) continue;
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                const BvhTriangle& tri = triangles_[i];
                std::optional<RayHit> hit =
                    intersectTriangle(origin, direction, tri.v0, tri.v1, tri.v2, tMin, limit);
                if (!hit) continue;
                hit->object = tri.object;
                hit->triangle = tri.triangle;
                if (!best || nearer(*hit, *best)) best = hit;
            }
        } else {
            stack[top++] = node.first + 1;
            stack[top++] = node.first;
        }
    }
    return best;
}

// A box misses a half-space when even its corner farthest along the normal lies outside.
std::vector<BvhTriangle> Bvh::trianglesNear(const std::vector<HalfSpace>& region) const {
    std::vector<BvhTriangle> out;
    if (nodes_.empty()) return out;
    const auto meets = [&](const Node& node) {
        for (const HalfSpace& h : region) {
            const glm::dvec3 farthest(h.normal.x > 0.0 ? node.hi.x : node.lo.x,
                                      h.normal.y > 0.0 ? node.hi.y : node.lo.y,
                                      h.normal.z > 0.0 ? node.hi.z : node.lo.z);
            if (glm::dot(h.normal, farthest) < h.offset) return false;
        }
        return true;
    };
    uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (!meets(node)) continue;
        if (node.count > 0) {
            out.insert(out.end(), triangles_.begin() + node.first,
                       triangles_.begin() + node.first + node.count);
        } else {
            stack[top++] = node.first + 1;
            stack[top++] = node.first;
        }
    }
    return out;
}

std::vector<std::vector<uint8_t>> openEdgeMasks(const std::vector<BvhTriangle>& triangles,
                                                size_t objectCount) {
    using Point = std::array<double, 3>;
    using Edge = std::pair<Point, Point>;
    const auto edge = [](const glm::dvec3& a, const glm::dvec3& b) {
        Point p{a.x, a.y, a.z}, q{b.x, b.y, b.z};
        if (q < p) std::swap(p, q);
        return Edge{p, q};
    };
    const auto corners = [](const BvhTriangle& t) {
        return std::array<glm::dvec3, 3>{t.v0, t.v1, t.v2};
    };
    std::map<Edge, uint32_t> uses;
    std::vector<std::vector<uint8_t>> masks(objectCount);
    for (const BvhTriangle& t : triangles) {
        const auto v = corners(t);
        for (int e = 0; e < 3; ++e) ++uses[edge(v[size_t(e)], v[size_t(e + 1) % 3])];
        std::vector<uint8_t>& m = masks[t.object];
        if (m.size() <= t.triangle) m.resize(size_t(t.triangle) + 1, 0);
    }
    for (const BvhTriangle& t : triangles) {
        const auto v = corners(t);
        for (int e = 0; e < 3; ++e)
            if (uses[edge(v[size_t(e)], v[size_t(e + 1) % 3])] == 1)
                masks[t.object][t.triangle] |= uint8_t(1u << e);
    }
    return masks;
}

}  // namespace texmap::reference
