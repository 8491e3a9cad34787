// The built-in sphere and plane as the exact surfaces they tessellate (core/mesh.h, MeshShape), in
// double precision, for the reference's exact-shape option (Options::exactShapes: the compute
// path's geometry). Written from mesh.h's definitions, not from the compute path's GLSL:
//   sphere: |p| = 1, p = (sin(theta) cos(phi), cos(theta), -sin(theta) sin(phi)),
//           uv = (phi / 2 pi, theta / pi), phi in [0, 2 pi) (0 where x = z = 0);
//   plane:  y = 0, |x| <= 1, |z| <= 1, uv = ((x + 1) / 2, (1 - z) / 2).
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "core/material_kind.h"
#include "core/mesh.h"
#include "core/result.h"

namespace texmap::reference {

// What the exact-shape option intersects `mesh` as: its built-in shape (sphere, plane), except
// under a Gouraud material, which lights vertices and so needs the triangles (the compute path
// does the same, engine/gpu/ray_geometry.cpp); a bump's tangent frame on an exact shape is the
// tangent triangle's (tangentTriangle below).
MeshShape exactShape(const Mesh& mesh, const MaterialDesc& material);

// The nearest t in [tMin, tMax] where the object-space ray o + t d (d of any length) meets the
// shape. The sphere's roots are taken in the form that keeps their precision for a ray passing far
// from the centre (the discriminant as 1 - |o - (o.n) n|^2 with n = d / |d|, then c / q and q).
std::optional<double> intersectShape(MeshShape shape, const glm::dvec3& o, const glm::dvec3& d,
                                     double tMin, double tMax);

// The surface at (or, after rounding, next to) object-space point p: the point on the shape, its
// unit outward normal, the UV, and the UV's gradient in p (du, dv: d u / d p, d v / d p). On the
// sphere, by the chain rule: du = (z, 0, -x) / (2 pi (x^2 + z^2)), dv = (0, -1, 0) / (pi sqrt(1 -
// y^2)), with x^2 + z^2 and 1 - y^2 kept at least 1e-12 at the poles (as mapping.h's guard): large
// but finite there.
struct ShapeSurface {
    glm::dvec3 point{0.0}, normal{0.0};
    glm::dvec2 uv{0.0};
    glm::dvec3 du{0.0}, dv{0.0};
};
ShapeSurface shapeSurface(MeshShape shape, const glm::dvec3& p);

// The hit handed to the shading as a triangle of the tangent plane: corners point, point + t1 and
// point + t2 (t1, t2 unit, t1 x t2 = normal), each with the exact normal and the UV of the linear
// map uv + J (q - point). So barycentric weights (1, 0, 0) give the point, the normal and the UV;
// its plane is the tangent plane (the ray differentials' plane); and the barycentric change of UV
// over an offset in the plane is the chain rule J dP. Like every mesh it is in the scene's
// float32 vertex format (the point rounded by at most 2^-24 relative).
void tangentTriangle(const ShapeSurface& surface, Mesh& out);

}  // namespace texmap::reference
