#include "mapping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace texmap::reference {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPoleGuard = 1e-12;

// u = (atan2(y, x) mod 2 pi) / 2 pi, 0 on the axis; and its derivatives along dpx, dpy.
void azimuth(const glm::dvec3& d, const glm::dvec3& dpx, const glm::dvec3& dpy, double scale2,
             MappedUv& m) {
    const double rho2 = d.x * d.x + d.y * d.y;
    double phi = rho2 > 0.0 ? std::atan2(d.y, d.x) : 0.0;
    if (phi < 0.0) phi += 2.0 * kPi;
    m.uv.x = std::min(phi / (2.0 * kPi), std::nextafter(1.0, 0.0));
    const double rho2Safe = std::max(rho2, kPoleGuard * scale2);
    m.dx.x = (d.x * dpx.y - d.y * dpx.x) / (2.0 * kPi * rho2Safe);
    m.dy.x = (d.x * dpy.y - d.y * dpy.x) / (2.0 * kPi * rho2Safe);
}

}  // namespace

MappedUv sphericalUv(const glm::dvec3& p, const glm::dvec3& dpx, const glm::dvec3& dpy,
                     const glm::dvec3& c, double r) {
    // The formula is for a point on the sphere; a point off it (on a tessellated sphere's facet)
    // stands for its direction from the centre: n = (p - c) / |p - c|, on the unit sphere, with
    // dn = (dp - n (n . dp)) / |p - c| (the normalisation's derivative). |p - c| is kept at least
    // 1e-12 r (the centre itself has no direction).
    const glm::dvec3 d = p - c;
    const double length = std::max(glm::length(d), kPoleGuard * r);
    const glm::dvec3 n = d / length;
    const auto directionStep = [&](const glm::dvec3& dp) {
        return (dp - n * glm::dot(n, dp)) / length;
    };
    const glm::dvec3 dnx = directionStep(dpx), dny = directionStep(dpy);
    MappedUv m;
    azimuth(n, dnx, dny, 1.0, m);
    const double theta = std::acos(std::clamp(n.z, -1.0, 1.0));
    m.uv.y = (kPi - theta) / kPi;
    const double sinTheta = std::sqrt(std::max(1.0 - n.z * n.z, kPoleGuard));
    m.dx.y = dnx.z / (kPi * sinTheta);
    m.dy.y = dny.z / (kPi * sinTheta);
    return m;
}

MappedUv cylindricalUv(const glm::dvec3& p, const glm::dvec3& dpx, const glm::dvec3& dpy,
                       const glm::dvec3& c, const glm::dvec3& lo, const glm::dvec3& hi) {
    MappedUv m;
    const glm::dvec3 e = hi - lo;
    azimuth(p - c, dpx, dpy, std::max(glm::dot(e, e), 1e-300), m);
    const double height = std::max(e.z, 1e-300);
    m.uv.y = (p.z - lo.z) / height;
    m.dx.y = dpx.z / height;
    m.dy.y = dpy.z / height;
    return m;
}

MappedUv planarUv(const glm::dvec3& p, const glm::dvec3& dpx, const glm::dvec3& dpy,
                  const glm::dvec3& lo, const glm::dvec3& hi) {
    const glm::dvec2 size = glm::max(glm::dvec2(hi - lo), glm::dvec2(1e-300));
    MappedUv m;
    m.uv = (glm::dvec2(p) - glm::dvec2(lo)) / size;
    m.dx = glm::dvec2(dpx) / size;
    m.dy = glm::dvec2(dpy) / size;
    return m;
}

}  // namespace texmap::reference
