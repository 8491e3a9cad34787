// Texture coordinates made from the object-space point, per fragment (not interpolated from the
// vertices), with their derivatives by the chain rule from dP/dx and dP/dy. Analytic derivatives
// keep the footprint continuous where u wraps from 1 to 0 (a finite difference of u there is
// about 1 and picks the coarsest mip: a seam) and finite at the poles. The CPU reference has the
// same formulas in double (engine/reference/materials/mapping.h), written separately.
#ifndef TEXMAP_MAPPING_GLSL
#define TEXMAP_MAPPING_GLSL

#include "surface_point.glsl"

struct MappedUv {
    vec2 uv;
    vec2 dx;  // d uv / d screen x
    vec2 dy;
};

// Keeps x^2 + y^2 and r^2 - z^2 off zero at the poles: relative 1e-12 (1e-6 of the radius), so
// the derivatives there are large (the coarsest level) but finite.
const float kPoleGuard = 1e-12;

// The lecture's spherical mapping about centre c with radius r, pole axis z, at the point's
// direction from the centre n = (p - c) / |p - c| (the formula is for a point on the sphere; a
// point on a tessellated sphere's facet lies inside it and stands for its direction):
//   theta = acos(clamp(n.z, -1, 1)), phi = atan2(n.y, n.x),
//   u = (phi mod 2 pi) / (2 pi), v = (pi - theta) / pi   (v = 0 south, 1 north);
// at the pole itself (n.x = n.y = 0) atan2 is undefined and u = 0. With dn = (dp - n (n . dp)) /
// |p - c| (the normalisation's derivative; |p - c| kept at least 1e-6 r):
//   du = (n.x dn.y - n.y dn.x) / (2 pi (n.x^2 + n.y^2)),  dv = dn.z / (pi sqrt(1 - n.z^2)).
MappedUv sphericalUv(vec3 p, vec3 dpx, vec3 dpy, vec3 c, float r) {
    vec3 d = p - c;
    float len = max(length(d), 1e-6 * r);
    vec3 n = d / len;
    vec3 dnx = (dpx - n * dot(n, dpx)) / len, dny = (dpy - n * dot(n, dpy)) / len;
    float rho2 = n.x * n.x + n.y * n.y;
    float phi = rho2 > 0.0 ? atan(n.y, n.x) : 0.0;
    float u = (phi < 0.0 ? phi + 2.0 * kPi : phi) / (2.0 * kPi);
    float v = (kPi - acos(clamp(n.z, -1.0, 1.0))) / kPi;
    float rho2Safe = max(rho2, kPoleGuard);
    float sinTheta = sqrt(max(1.0 - n.z * n.z, kPoleGuard));
    vec2 du = vec2(n.x * dnx.y - n.y * dnx.x, n.x * dny.y - n.y * dny.x) / (2.0 * kPi * rho2Safe);
    vec2 dv = vec2(dnx.z, dny.z) / (kPi * sinTheta);
    MappedUv m;
    m.uv = vec2(min(u, 1.0), clamp(v, 0.0, 1.0));
    m.dx = vec2(du.x, dv.x);
    m.dy = vec2(du.y, dv.y);
    return m;
}

// Cylindrical about the z axis through c: u as the sphere's, v = (z - zlo) / (zhi - zlo).
MappedUv cylindricalUv(vec3 p, vec3 dpx, vec3 dpy, vec3 c, vec3 lo, vec3 hi) {
    vec3 d = p - c;
    float rho2 = d.x * d.x + d.y * d.y;
    float phi = rho2 > 0.0 ? atan(d.y, d.x) : 0.0;
    float u = (phi < 0.0 ? phi + 2.0 * kPi : phi) / (2.0 * kPi);
    float height = max(hi.z - lo.z, 1e-30);
    float rho2Safe = max(rho2, kPoleGuard * max(dot(hi - lo, hi - lo), 1e-30));
    vec2 du = vec2(d.x * dpx.y - d.y * dpx.x, d.x * dpy.y - d.y * dpy.x) / (2.0 * kPi * rho2Safe);
    MappedUv m;
    m.uv = vec2(min(u, 1.0), (p.z - lo.z) / height);
    m.dx = vec2(du.x, dpx.z / height);
    m.dy = vec2(du.y, dpy.z / height);
    return m;
}

// Planar, projected along z: u = (x - xlo) / (xhi - xlo), v = (y - ylo) / (yhi - ylo).
MappedUv planarUv(vec3 p, vec3 dpx, vec3 dpy, vec3 lo, vec3 hi) {
    vec2 size = max(hi.xy - lo.xy, vec2(1e-30));
    MappedUv m;
    m.uv = (p.xy - lo.xy) / size;
    m.dx = dpx.xy / size;
    m.dy = dpy.xy / size;
    return m;
}

#endif
