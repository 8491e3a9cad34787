#include "exact_shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace texmap::reference {

namespace {

constexpr double kPoleGuard = 1e-12;

std::optional<double> nearestRoot(double r0, double r1, double tMin, double tMax) {
    const double lo = std::min(r0, r1), hi = std::max(r0, r1);
    const double t = lo >= tMin ? lo : hi;
    if (t >= tMin && t <= tMax) return t;
    return std::nullopt;
}

std::optional<double> intersectSphere(const glm::dvec3& o, const glm::dvec3& d, double tMin,
                                      double tMax) {
    const double len = glm::length(d);
    if (!(len > 0.0)) return std::nullopt;
    const glm::dvec3 n = d / len;
    const double b = -glm::dot(o, n);  // along n to the point nearest the centre
    const glm::dvec3 l = o + b * n;
    const double disc = 1.0 - glm::dot(l, l);
    if (!(disc >= 0.0)) return std::nullopt;
    const double q = b + std::copysign(std::sqrt(disc), b);
    if (q == 0.0) return nearestRoot(0.0, 0.0, tMin, tMax);
    const double c = glm::dot(o, o) - 1.0;
    return nearestRoot(c / q / len, q / len, tMin, tMax);
}

std::optional<double> intersectSquare(const glm::dvec3& o, const glm::dvec3& d, double tMin,
                                      double tMax) {
    if (d.y == 0.0) return std::nullopt;
    const double t = -o.y / d.y;
    const double x = o.x + t * d.x, z = o.z + t * d.z;
    if (t >= tMin && t <= tMax && std::abs(x) <= 1.0 && std::abs(z) <= 1.0) return t;
    return std::nullopt;
}

}  // namespace

MeshShape exactShape(const Mesh& mesh, const MaterialDesc& material) {
    return material.surface.shading == ShadingRate::PerVertex ? MeshShape::Triangles : mesh.shape;
}

std::optional<double> intersectShape(MeshShape shape, const glm::dvec3& o, const glm::dvec3& d,
                                     double tMin, double tMax) {
    if (shape == MeshShape::Sphere) return intersectSphere(o, d, tMin, tMax);
    if (shape == MeshShape::Plane) return intersectSquare(o, d, tMin, tMax);
    return std::nullopt;
}

ShapeSurface shapeSurface(MeshShape shape, const glm::dvec3& p) {
    const double pi = std::numbers::pi;
    ShapeSurface s;
    if (shape == MeshShape::Plane) {
        s.point = {p.x, 0.0, p.z};
        s.normal = {0.0, 1.0, 0.0};
        s.uv = {(p.x + 1.0) / 2.0, (1.0 - p.z) / 2.0};
        s.du = {0.5, 0.0, 0.0};
        s.dv = {0.0, 0.0, -0.5};
        return s;
    }
    const double length = glm::length(p);
    s.point = length > 0.0 ? p / length : glm::dvec3(0.0, 1.0, 0.0);
    s.normal = s.point;
    const double x = s.point.x, y = s.point.y, z = s.point.z;
    const double rho2 = x * x + z * z;
    double phi = rho2 > 0.0 ? std::atan2(-z, x) : 0.0;  // sin(phi) = -z / sin(theta)
    if (phi < 0.0) phi += 2.0 * pi;
    s.uv = {std::min(phi / (2.0 * pi), 1.0), std::acos(std::clamp(y, -1.0, 1.0)) / pi};
    const double rho2Safe = std::max(rho2, kPoleGuard);
    const double sinTheta = std::sqrt(std::max(1.0 - y * y, kPoleGuard));
    s.du = glm::dvec3(z, 0.0, -x) / (2.0 * pi * rho2Safe);
    s.dv = glm::dvec3(0.0, -1.0 / (pi * sinTheta), 0.0);
    return s;
}

void tangentTriangle(const ShapeSurface& s, Mesh& out) {
    const glm::dvec3 n = s.normal;
    // Any unit vector perpendicular to n, then t2 = n x t1 (so t1 x t2 = n).
    const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t1 = glm::normalize(glm::cross(axis, n)), t2 = glm::cross(n, t1);
    const glm::dvec3 corners[3] = {s.point, s.point + t1, s.point + t2};
    const glm::dvec3 offsets[3] = {glm::dvec3(0.0), t1, t2};
    out.positions.resize(3);
    out.normals.resize(3);
    out.uvs.resize(3);
    out.tangents.clear();
    for (int c = 0; c < 3; ++c) {
        out.positions[c] = glm::vec3(corners[c]);
        out.normals[c] = glm::vec3(n);
        out.uvs[c] =
            glm::vec2(s.uv + glm::dvec2(glm::dot(s.du, offsets[c]), glm::dot(s.dv, offsets[c])));
    }
    out.indices = {0, 1, 2};
    out.groups = {0};
}

}  // namespace texmap::reference
