// Texture coordinates from the object-space point, in double precision, written from the
// lecture's formulas (the GPU's are shaders/common/mapping.glsl, written separately), with their
// derivatives by the chain rule from the point's (dP/dx, dP/dy of the sample grid).
#pragma once

#include <glm/glm.hpp>

namespace texmap::reference {

struct MappedUv {
    glm::dvec2 uv{0.0}, dx{0.0}, dy{0.0};
};

// The lecture's spherical mapping about centre c with radius r and pole axis z, at the point's
// direction from the centre n = (p - c) / |p - c| (the formula is for a point on the sphere; a
// point on a tessellated sphere's facet lies inside it and stands for its direction):
//   theta = acos(n.z) with the argument clamped to [-1, 1],
//   phi = atan2(y - yc, x - xc) (atan2, not atan of a quotient: the x < 0 half is not mirrored),
//   u = (phi mod 2 pi) / 2 pi in [0, 1), v = (pi - theta) / pi in [0, 1] (south to north);
//   u = 0 at the pole (x = xc, y = yc), where atan2 is undefined.
// Derivatives, of n with dn = (dp - n (n . dp)) / |p - c|: d phi = (n.x dn.y - n.y dn.x) /
// (n.x^2 + n.y^2), d theta = -dn.z / sqrt(1 - n.z^2), so
//   du = d phi / 2 pi, dv = dn.z / (pi sqrt(1 - n.z^2)),
// with n.x^2 + n.y^2 and 1 - n.z^2 kept at least 1e-12 (the poles: large, finite), and |p - c|
// at least 1e-12 r. On the sphere (|p - c| = r, dp tangent) these are the lecture's
// dv = dz / (pi sqrt(r^2 - z^2)) and du = (x dy - y dx) / (2 pi (x^2 + y^2)).
MappedUv sphericalUv(const glm::dvec3& p, const glm::dvec3& dpx, const glm::dvec3& dpy,
                     const glm::dvec3& c, double r);
// Around the z axis through c: u as the sphere's, v = (z - zlo) / (zhi - zlo).
MappedUv cylindricalUv(const glm::dvec3& p, const glm::dvec3& dpx, const glm::dvec3& dpy,
                       const glm::dvec3& c, const glm::dvec3& lo, const glm::dvec3& hi);
// Projected along z: u = (x - xlo) / (xhi - xlo), v = (y - ylo) / (yhi - ylo).
MappedUv planarUv(const glm::dvec3& p, const glm::dvec3& dpx, const glm::dvec3& dpy,
                  const glm::dvec3& lo, const glm::dvec3& hi);

}  // namespace texmap::reference
