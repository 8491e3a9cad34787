#include "displacement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace texmap {

uint32_t displacementLevel(double requested) {
    if (!(requested > 1.0)) return 1;  // NaN, <= 1
    return uint32_t(std::ceil(std::min(requested, double(kMaxDisplacementLevel))));
}

namespace {

glm::dvec3 corner(int i) {
    glm::dvec3 e(0.0);
    e[i] = 1.0;
    return e;
}

// Ring k's corner near corner i (the header's formula).
glm::dvec3 ringCorner(uint32_t level, uint32_t k, int i) {
    const double side = 2.0 * k / (3.0 * level);
    glm::dvec3 b(side);
    b[i] = 1.0 - 2.0 * side;
    return b;
}

// One side of the strip between an outer ring side (n segments, outer[0..n]) and the inner ring
// side (n - 2 segments, inner[0..n-2]; inner[l] lies on the perpendicular through outer[l + 1]).
void stripSide(const std::vector<uint32_t>& outer, const std::vector<uint32_t>& inner,
               std::vector<glm::uvec3>& out) {
    const size_t n = outer.size() - 1, m = inner.size() - 1;
    out.push_back({outer[0], outer[1], inner[0]});
    for (size_t l = 0; l < m; ++l) {
        if (2 * l < m) {  // first half: the diagonal outer[l + 2] - inner[l]
            out.push_back({outer[l + 1], outer[l + 2], inner[l]});
            out.push_back({outer[l + 2], inner[l + 1], inner[l]});
        } else {  // second half, mirrored: outer[l + 1] - inner[l + 1]
            out.push_back({outer[l + 1], outer[l + 2], inner[l + 1]});
            out.push_back({outer[l + 1], inner[l + 1], inner[l]});
        }
    }
    out.push_back({outer[n - 1], outer[n], inner[m]});
}

}  // namespace

TessellationPattern tessellationPattern(uint32_t level) {
    const uint32_t L = std::max(level, 1u);
    TessellationPattern p;
    for (int i = 0; i < 3; ++i) p.points.push_back(corner(i));
    // sides[s]: the indices of ring side s, corner s to corner s + 1 (both included).
    std::array<std::vector<uint32_t>, 3> outer;
    for (int s = 0; s < 3; ++s) outer[s].push_back(uint32_t(s));
    for (int s = 0; s < 3; ++s) {
        for (uint32_t j = 1; j < L; ++j) {
            const double t = double(j) / L;
            outer[s].push_back(uint32_t(p.points.size()));
            p.points.push_back((1.0 - t) * corner(s) + t * corner((s + 1) % 3));
        }
        outer[s].push_back(uint32_t((s + 1) % 3));
    }
    for (uint32_t k = 1;; ++k) {
        const uint32_t n = L - 2 * (k - 1);  // the outer ring's segments per side
        if (n == 1) {                        // the innermost ring is one triangle
            p.triangles.push_back({outer[0][0], outer[1][0], outer[2][0]});
            break;
        }
        if (n == 0) break;  // (only for L = 0, which the clamp excludes)
        const uint32_t m = n - 2;
        std::array<std::vector<uint32_t>, 3> inner;
        if (m == 0) {  // the centre point
            const uint32_t centre = uint32_t(p.points.size());
            p.points.push_back(glm::dvec3(1.0 / 3.0));
            for (int s = 0; s < 3; ++s) inner[s] = {centre};
        } else {
            uint32_t first = uint32_t(p.points.size());
            for (int s = 0; s < 3; ++s) {
                const glm::dvec3 a = ringCorner(L, k, s), b = ringCorner(L, k, (s + 1) % 3);
                for (uint32_t j = 0; j < m; ++j) p.points.push_back(a + (double(j) / m) * (b - a));
            }
            for (int s = 0; s < 3; ++s) {
                for (uint32_t j = 0; j < m; ++j) inner[s].push_back(first + s * m + j);
                inner[s].push_back(first + ((s + 1) % 3) * m);
            }
        }
        for (int s = 0; s < 3; ++s) stripSide(outer[s], inner[s], p.triangles);
        if (m == 0) break;
        outer = inner;
    }
    return p;
}

uint64_t patternPointCount(uint32_t level) {
    if (level == 0) return 1;
    if (level == 1) return 3;
    return 3 * uint64_t(level) + patternPointCount(level - 2);
}

uint64_t patternTriangleCount(uint32_t level) {
    if (level == 0) return 0;
    if (level == 1) return 1;
    return 6 * uint64_t(level - 1) + patternTriangleCount(level - 2);
}

RefinedTopology refineTopology(const Mesh& mesh, uint32_t level) {
    const uint32_t L = std::max(level, 1u);
    const TessellationPattern pattern = tessellationPattern(L);
    RefinedTopology r;
    std::vector<uint32_t> cornerVertex(mesh.positions.size(), UINT32_MAX);
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> edgeFirst;  // (lo, hi) -> its first point
    std::vector<uint32_t> local(pattern.points.size());
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t v[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1],
                               mesh.indices[3 * t + 2]};
        for (int i = 0; i < 3; ++i) {
            if (cornerVertex[v[i]] == UINT32_MAX) {
                cornerVertex[v[i]] = uint32_t(r.vertices.size());
                r.vertices.push_back({glm::uvec3(v[i]), glm::dvec3(1.0, 0.0, 0.0)});
            }
            local[size_t(i)] = cornerVertex[v[i]];
        }
        // Edge s's inner points are pattern points 3 + s (L - 1) + (j - 1), j = 1 .. L - 1, at
        // t = j / L from corner s. A degenerate edge (the same vertex twice) is still split.
        for (int s = 0; s < 3; ++s) {
            const uint32_t a = v[s], b = v[(s + 1) % 3];
            const uint32_t lo = std::min(a, b), hi = std::max(a, b);
            auto [it, inserted] = edgeFirst.try_emplace({lo, hi}, uint32_t(r.vertices.size()));
            if (inserted)
                for (uint32_t j = 1; j < L; ++j) {
                    const double f = double(j) / L;  // from lo
                    r.vertices.push_back({glm::uvec3(lo, hi, hi), glm::dvec3(1.0 - f, f, 0.0)});
                }
            for (uint32_t j = 1; j < L; ++j) {
                const uint32_t fromLo = a == lo ? j : L - j;
                local[3 + size_t(s) * (L - 1) + (j - 1)] = it->second + (fromLo - 1);
            }
        }
        for (size_t p = 3 + 3 * size_t(L - 1); p < pattern.points.size(); ++p) {
            local[p] = uint32_t(r.vertices.size());
            r.vertices.push_back({glm::uvec3(v[0], v[1], v[2]), pattern.points[p]});
        }
        for (const glm::uvec3& tri : pattern.triangles) {
            for (int k = 0; k < 3; ++k) r.indices.push_back(local[tri[k]]);
            r.sourceTriangle.push_back(uint32_t(t));
        }
    }
    return r;
}

RefinedSize refinedSize(const RefinedTopology& topology) {
    RefinedSize s;
    s.vertices = topology.vertices.size();
    s.triangles = topology.indices.size() / 3;
    s.vertexBytes = s.vertices * 48;
    s.indexBytes = topology.indices.size() * 4;
    s.sourceBytes = s.vertices * 32;
    return s;
}

RefinedSize refinedSize(const Mesh& mesh, uint32_t level) {
    const uint32_t L = std::max(level, 1u);
    std::vector<bool> used(mesh.positions.size(), false);
    std::set<std::pair<uint32_t, uint32_t>> edges;
    uint64_t corners = 0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t)
        for (int s = 0; s < 3; ++s) {
            const uint32_t a = mesh.indices[3 * t + s], b = mesh.indices[3 * t + (s + 1) % 3];
            if (!used[a]) ++corners;
            used[a] = true;
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    RefinedSize r;
    const uint64_t triangles = mesh.triangleCount();
    r.vertices =
        corners + edges.size() * (L - 1) + triangles * (patternPointCount(L) - 3 * uint64_t(L));
    r.triangles = triangles * patternTriangleCount(L);
    r.vertexBytes = r.vertices * 48;
    r.indexBytes = r.triangles * 12;
    r.sourceBytes = r.vertices * 32;
    return r;
}

}  // namespace texmap
