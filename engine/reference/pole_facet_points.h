// Test points for the spherical mapping on a tessellated sphere (issue 20, part 9 (c)), shared by
// the reference's mapping test and the GPU's mapping probe test: points on the facets of the
// globe's mesh (makeUvSphere(96, 192), the unit sphere) near the mapping's poles (object z), each
// with the (u, v) that the lecture's formula gives at the point where the same camera ray meets
// the EXACT unit sphere. Written here from the formulas, without the code under test:
//   ray o + t w, |o + t w| = 1: with b = -o.w / w.w (the closest approach) and
//   f = o + b w, t = b - sqrt((1 - |f|^2) / w.w)  (Ray Tracing Gems, ch. 7: the discriminant
//   from the closest-approach vector rather than b^2 - 4ac);
//   theta = acos(q.z), phi = atan2(q.y, q.x), u = (phi mod 2 pi) / 2 pi, v = (pi - theta) / pi.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>
#include <optional>
#include <vector>

#include "core/mesh.h"

namespace texmap::test {

struct PoleFacetPoint {
    glm::dvec3 onFacet;   // object space, on a facet of the mesh (inside the unit sphere)
    glm::dvec2 sphereUv;  // the lecture's (u, v) at the ray's hit on the exact sphere
    double poleDistance;  // theta from the nearer pole, radians
};

// The first hit of o + t w (t > 0) on the unit sphere about the origin.
inline std::optional<glm::dvec3> hitUnitSphere(const glm::dvec3& o, const glm::dvec3& w) {
    const double ww = glm::dot(w, w);
    const double b = -glm::dot(o, w) / ww;
    const glm::dvec3 f = o + b * w;
    const double h = (1.0 - glm::dot(f, f)) / ww;
    if (h < 0.0) return std::nullopt;
    const double t = b - std::sqrt(h);
    if (t <= 0.0) return std::nullopt;
    return o + t * w;
}

inline glm::dvec2 lectureSphericalUv(const glm::dvec3& q) {
    constexpr double kPi = std::numbers::pi;
    const double theta = std::acos(std::clamp(q.z / glm::length(q), -1.0, 1.0));
    double phi = std::atan2(q.y, q.x);
    if (phi < 0.0) phi += 2.0 * kPi;
    return {phi / (2.0 * kPi), (kPi - theta) / kPi};
}

// Points at several barycentric positions of every facet within `maxPoleAngle` of either pole
// (the mapping's z axis) that faces a camera at `cameraNorth` (for the north pole) or at its
// mirror -cameraNorth.z (south).
inline std::vector<PoleFacetPoint> poleFacetPoints(const Mesh& mesh, double maxPoleAngle,
                                                   const glm::dvec3& cameraNorth) {
    const glm::dvec3 cameraSouth(cameraNorth.x, cameraNorth.y, -cameraNorth.z);
    const glm::dvec3 weights[] = {{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                  {0.6, 0.2, 0.2},
                                  {0.2, 0.6, 0.2},
                                  {0.2, 0.2, 0.6},
                                  {0.45, 0.45, 0.1}};
    std::vector<PoleFacetPoint> out;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a(mesh.positions[mesh.indices[3 * t]]);
        const glm::dvec3 b(mesh.positions[mesh.indices[3 * t + 1]]);
        const glm::dvec3 c(mesh.positions[mesh.indices[3 * t + 2]]);
        const glm::dvec3 normal = glm::cross(b - a, c - a);
        if (glm::length(normal) == 0.0) continue;
        for (const glm::dvec3& w : weights) {
            const glm::dvec3 p = w.x * a + w.y * b + w.z * c;
            const double poleDistance = std::acos(std::min(std::abs(p.z) / glm::length(p), 1.0));
            if (poleDistance > maxPoleAngle) continue;
            const glm::dvec3 camera = p.z > 0.0 ? cameraNorth : cameraSouth;
            if (glm::dot(normal, camera - p) <= 0.0) continue;  // a back face
            const std::optional<glm::dvec3> q = hitUnitSphere(camera, p - camera);
            if (!q) continue;
            out.push_back({p, lectureSphericalUv(*q), poleDistance});
        }
    }
    return out;
}

// The globe's texture is 2048 x 1024: a texel is 1/2048 in u and 1/1024 in v.
constexpr double kGlobeTexelU = 1.0 / 2048.0, kGlobeTexelV = 1.0 / 1024.0;

// The distance between two u values on the circle of u (0 and 1 are the same meridian).
inline double wrappedDistance(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 1.0 - d);
}

}  // namespace texmap::test
