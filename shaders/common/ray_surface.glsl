// What a material needs at a ray's hit, made without fragment derivatives: the point, the
// normals, the UV, and their change per pixel from ray differentials (H. Igehy, "Tracing Ray
// Differentials", SIGGRAPH 1999). The rays through the neighbouring pixel centres (px + 1, py)
// and (px, py + 1) are met with the plane tangent to the surface at the hit (the triangle's plane;
// the sphere's tangent plane): dP/dx is that point minus the hit, exactly what the CPU reference
// computes for this path (engine/reference/reference.cpp, the ray-differentials footprint). For a
// point P = o + t d on the plane with normal n, the ray o + s d' meets it at s = t (n.d) / (n.d'),
// so dP = t ((n.d) / (n.d') d' - d): no difference of large numbers when o is far away.
// Where the neighbouring ray is parallel to the plane or meets it behind the eye, the footprint is
// infinite in the reference; here it is kHugeFootprint (every octave fades, the coarsest mip).
#ifndef TEXMAP_RAY_SURFACE_GLSL
#define TEXMAP_RAY_SURFACE_GLSL

#include "ray_scene.glsl"
#include "surface_point.glsl"

layout(std430, set = 0, binding = kBindingRayTriangleShading) readonly buffer RayShadingBlock {
    RayTriangleShading rayTriangleShading[];
};
layout(std430, set = 0, binding = kBindingRayTriangleTangents) readonly buffer RayTangentBlock {
    RayTriangleTangents rayTriangleTangents[];
};

const float kHugeFootprint = 1e15;  // squares stay finite in float32
// Keeps x^2 + z^2 and 1 - y^2 off zero at the sphere's poles (as mapping.glsl's kPoleGuard).
const float kSpherePoleGuard = 1e-12;

// The change of the hit point when the ray direction d becomes dNext, on the plane with normal n.
vec3 planeDifferential(vec3 n, vec3 d, vec3 dNext, float t) {
    float s = dot(n, d) / dot(n, dNext);
    if (!(s > 0.0) || isinf(s)) return vec3(kHugeFootprint);
    return t * (s * dNext - d);
}

struct SurfaceGeometry {
    vec3 p;       // object space
    vec3 n;       // object-space normal (interpolated, or exact), not unit
    vec3 plane;   // object-space normal of the tangent plane (the differentials' plane)
    vec2 uv;
    vec3 dPdx, dPdy;
    vec2 dUVdx, dUVdy;
};

// A triangle: barycentric point, normal and UV; UV change by the offset's barycentric change
// (the least-squares solution in the triangle's own edges, as the reference).
void triangleSurface(uint index, vec2 b, inout SurfaceGeometry g) {
    RayTriangle tri = rayTriangles[index];
    RayTriangleShading sh = rayTriangleShading[index];
    float b0 = 1.0 - b.x - b.y;
    g.p = b0 * tri.p0.xyz + b.x * tri.p1.xyz + b.y * tri.p2.xyz;
    g.n = b0 * sh.n0.xyz + b.x * sh.n1.xyz + b.y * sh.n2.xyz;
    vec2 uv0 = vec2(sh.n0.w, sh.v.x), uv1 = vec2(sh.n1.w, sh.v.y), uv2 = vec2(sh.n2.w, sh.v.z);
    g.uv = b0 * uv0 + b.x * uv1 + b.y * uv2;
    vec3 e1 = tri.p1.xyz - tri.p0.xyz, e2 = tri.p2.xyz - tri.p0.xyz;
    g.plane = cross(e1, e2);
    float d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2);
    float den = d11 * d22 - d12 * d12;
    mat2x3 offsets = mat2x3(g.dPdx, g.dPdy);
    vec2 change[2];
    for (int i = 0; i < 2; ++i) {
        vec3 o = offsets[i];
        float a = dot(o, e1), c = dot(o, e2);
        float beta = (d22 * a - d12 * c) / den, gamma = (d11 * c - d12 * a) / den;
        change[i] = beta * (uv1 - uv0) + gamma * (uv2 - uv0);
        if (den == 0.0 || any(greaterThanEqual(abs(o), vec3(kHugeFootprint))))
            change[i] = vec2(kHugeFootprint);
    }
    g.dUVdx = change[0];
    g.dUVdy = change[1];
}

// The unit sphere: uv = (phi / 2 pi, theta / pi) with p = (sin t cos f, cos t, -sin t sin f), and
// by the chain rule du = (z dx - x dz) / (2 pi (x^2 + z^2)), dv = -dy / (pi sqrt(1 - y^2)).
vec2 sphereUvChange(vec3 p, vec3 dp) {
    if (any(greaterThanEqual(abs(dp), vec3(kHugeFootprint)))) return vec2(kHugeFootprint);
    float rho2 = max(p.x * p.x + p.z * p.z, kSpherePoleGuard);
    float sinTheta = sqrt(max(1.0 - p.y * p.y, kSpherePoleGuard));
    return vec2((p.z * dp.x - p.x * dp.z) / (2.0 * kPi * rho2), -dp.y / (kPi * sinTheta));
}

vec2 sphereUv(vec3 p) {
    float phi = (p.x * p.x + p.z * p.z) > 0.0 ? atan(-p.z, p.x) : 0.0;
    float u = (phi < 0.0 ? phi + 2.0 * kPi : phi) / (2.0 * kPi);
    return vec2(min(u, 1.0), acos(clamp(p.y, -1.0, 1.0)) / kPi);
}

// The object-space tangent frame at the hit (xyz: direction of increasing u, w: handedness, as
// core/tangents.h defines them), zero where the instance has none. A triangle mesh: its corners'
// frames, interpolated as the raster path's vertex outputs are. The exact shapes, from their
// parametrisations (exact_shapes.h): the sphere's dp/du is 2 pi (p.z, 0, -p.x) and its dp/dv
// (increasing theta) points along -(n x t), so w = -1; the plane's dp/du is +x and its dp/dv is
// -z = +(n x t) with n = +y, so w = +1. At the sphere's poles t is zero and the bump frame falls
// back to orthonormalTangent, as the reference's degenerate-UV rule does.
vec4 objectTangent(uint shape, uint tangents, uint triangle, vec2 b, vec3 p) {
    if (shape == kShapeSphere) return vec4(p.z, 0.0, -p.x, -1.0);
    if (shape == kShapePlane) return vec4(1.0, 0.0, 0.0, 1.0);
    if (tangents == 0u) return vec4(0.0);
    RayTriangleTangents t = rayTriangleTangents[triangle];
    return (1.0 - b.x - b.y) * t.t0 + b.x * t.t1 + b.y * t.t2;
}

// The hit's surface; d, dx, dy: view-space directions of the pixel's ray and its neighbours'.
HitRecord surfaceAt(RayHit hit, vec3 d, vec3 dx, vec3 dy) {
    RayInstance inst = rayInstances[hit.instance];
    mat3 toObject = mat3(inst.viewToObject);
    vec3 od = toObject * d, odx = toObject * dx, ody = toObject * dy;
    vec3 origin = inst.viewToObject[3].xyz;
    SurfaceGeometry g;
    uint shape = inst.geometry.x;
    if (shape == kShapeTriangles) {
        RayTriangle tri = rayTriangles[hit.triangle];
        g.plane = cross(tri.p1.xyz - tri.p0.xyz, tri.p2.xyz - tri.p0.xyz);
    } else if (shape == kShapeSphere) {
        g.p = normalize(origin + hit.t * od);  // onto the sphere: the root's rounding removed
        g.plane = g.p;
        g.n = g.p;
        g.uv = sphereUv(g.p);
    } else {
        g.p = origin + hit.t * od;
        g.p.y = 0.0;
        g.plane = vec3(0.0, 1.0, 0.0);
        g.n = g.plane;
        g.uv = vec2((g.p.x + 1.0) * 0.5, (1.0 - g.p.z) * 0.5);
    }
    g.dPdx = planeDifferential(g.plane, od, odx, hit.t);
    g.dPdy = planeDifferential(g.plane, od, ody, hit.t);
#ifdef TEXMAP_DEFECT_RAY_DIFFERENTIALS_ZERO
    g.dPdx = vec3(0.0);  // sabotage (core/defects.h): no footprint
    g.dPdy = vec3(0.0);
#endif
    if (shape == kShapeTriangles) {
        triangleSurface(hit.triangle, hit.barycentric, g);
    } else if (shape == kShapeSphere) {
        g.dUVdx = sphereUvChange(g.p, g.dPdx);
        g.dUVdy = sphereUvChange(g.p, g.dPdy);
    } else {
        g.dUVdx = vec2(0.5, -0.5) * g.dPdx.xz;
        g.dUVdy = vec2(0.5, -0.5) * g.dPdy.xz;
    }
    mat3 normalMatrix = mat3(inst.normalColumns[0].xyz, inst.normalColumns[1].xyz,
                             inst.normalColumns[2].xyz);
    HitRecord r;
    r.objectPosition = vec4(g.p, g.uv.x);
    r.dPdx = vec4(g.dPdx, g.uv.y);
    r.dPdy = vec4(g.dPdy, 0.0);
    r.dUV = vec4(g.dUVdx, g.dUVdy);
    r.viewPosition = vec4(hit.t * d, 0.0);
    r.normal = vec4(normalMatrix * g.n, 0.0);
    vec3 geometric = normalize(normalMatrix * g.plane);
    r.geometricNormal = vec4(dot(geometric, d) > 0.0 ? -geometric : geometric, 0.0);
    // The tangent moves with objectToView's linear part; a mirroring transform flips the
    // frame's handedness (as surface.vert.glsl does).
    mat3 linear = mat3(inst.objectToView);
    vec4 t = objectTangent(shape, inst.shading.z, hit.triangle, hit.barycentric, g.p);
    r.tangent = vec4(linear * t.xyz, determinant(linear) < 0.0 ? -t.w : t.w);
    r.barycentric = vec4(hit.barycentric, 0.0, 0.0);
    r.ids = uvec4(inst.geometry.z, inst.shading.x, hit.instance,
                  shape == kShapeTriangles ? hit.triangle : 0u);
    return r;
}

// The material's view of a hit record (what the fragment pass builds from its inputs).
SurfacePoint surfacePointOf(HitRecord r) {
    SurfacePoint s;
    s.objectPosition = r.objectPosition.xyz;
    s.dPdx = r.dPdx.xyz;
    s.dPdy = r.dPdy.xyz;
    s.uv = vec2(r.objectPosition.w, r.dPdx.w);
    s.dUVdx = r.dUV.xy;
    s.dUVdy = r.dUV.zw;
    s.normal = normalize(r.normal.xyz);
    s.viewDirection = normalize(-r.viewPosition.xyz);
    s.geometricNormal = r.geometricNormal.xyz;
    s.tangent = vec3(0.0);
    s.bitangent = vec3(0.0);
    return s;
}

#endif
