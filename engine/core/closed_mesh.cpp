#include "closed_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace texmap {

MeshBox meshBox(const Mesh& mesh) {
    MeshBox b;
    if (mesh.positions.empty()) return b;
    b.lo = b.hi = glm::dvec3(mesh.positions[0]);
    for (const glm::vec3& p : mesh.positions) {
        b.lo = glm::min(b.lo, glm::dvec3(p));
        b.hi = glm::max(b.hi, glm::dvec3(p));
    }
    return b;
}

bool isClosedOutward(const Mesh& mesh) {
    if (mesh.triangleCount() == 0) return false;
    const MeshBox box = meshBox(mesh);
    const double extent = std::max({box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z});
    if (!(extent > 0.0) || !std::isfinite(extent)) return false;
    const double cell = 1e-6 * extent;
    // Weld: one id per grid cell of size `cell`.
    std::map<std::tuple<long long, long long, long long>, uint32_t> cells;
    std::vector<uint32_t> weld(mesh.positions.size());
    for (size_t i = 0; i < weld.size(); ++i) {
        const glm::dvec3 q = glm::round((glm::dvec3(mesh.positions[i]) - box.lo) / cell);
        weld[i] = cells
                      .try_emplace({(long long)q.x, (long long)q.y, (long long)q.z},
                                   uint32_t(cells.size()))
                      .first->second;
    }
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    double volume6 = 0.0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t* v = &mesh.indices[3 * t];
        const uint32_t a = weld[v[0]], b = weld[v[1]], c = weld[v[2]];
        if (a == b || b == c || c == a) continue;  // degenerate: covers nothing
        for (auto [from, to] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
            if (++directed[{from, to}] > 1) return false;  // non-manifold or folded
        const glm::dvec3 p0(mesh.positions[v[0]]), p1(mesh.positions[v[1]]),
            p2(mesh.positions[v[2]]);
        volume6 += glm::dot(p0, glm::cross(p1, p2));
    }
    if (directed.empty()) return false;
    for (const auto& [edge, count] : directed)
        if (!directed.count({edge.second, edge.first})) return false;  // an open edge
    return volume6 > 0.0;
}

}  // namespace texmap
