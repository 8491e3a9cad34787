// Displacement mapping: a refined vertex from three base vertices and its barycentric weights,
// moved along its normal by the bump's height field (the formula is in
// engine/core/surface_options.h, "Displacement mapping"; the CPU reference's twin is
// engine/reference/displacement.h). Used by the tessellation evaluation stage
// (surface.tese.glsl) and the compute refinement (displace_refine.comp.glsl); the includer
// declares MATERIAL_VARIANT and SHADING_VARIANT (specialization constants 0 and 1) and sets the
// bump's defines (TEXMAP_BUMP_TEXTURE or TEXMAP_BUMP_NOISE).
#ifndef TEXMAP_DISPLACEMENT_GLSL
#define TEXMAP_DISPLACEMENT_GLSL

#include "surface_point.glsl"
#include "bump.glsl"

struct DisplacedVertex {
    vec3 position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
};

// h: the bump's height at the base point (uv, p): the height map's red channel at
// st = uvScale uv (the lecture's bilinear at level 0, as the bump reads it), or n(scale p +
// offset).
float displacementHeight(MaterialParams m, uint shading, vec2 uv, vec3 p) {
    uint bump = (shading >> kShadingBumpShift) & kShadingBumpMask;
#ifdef TEXMAP_BUMP_TEXTURE
    if (bump == kBumpHeight) return lectureBilinear(bumpTexture, m.surfaceBump.zw * uv, 0).r;
#endif
#ifdef TEXMAP_BUMP_NOISE
    if (bump == kBumpNoise)
        return perlinNoiseWithGradient(m.surfaceBump.z * p + m.surfaceBumpOffset.xyz, false).x;
#endif
    return 0.0;
}

// p = sum b_i p_i, uv, t likewise, n = normalize(sum b_i n_i) (no direction below |n|^2 = 1e-12:
// the vertex stays), P = p + a h n. `faceNormal` is only for the crack sabotage.
DisplacedVertex displacedVertex(MaterialParams m, uint shading, vec3 b, vec3 p0, vec3 p1, vec3 p2,
                                vec3 n0, vec3 n1, vec3 n2, vec2 uv0, vec2 uv1, vec2 uv2,
                                vec4 t0, vec4 t1, vec4 t2) {
    DisplacedVertex v;
    precise vec3 p = b.x * p0 + b.y * p1 + b.z * p2;
    vec3 n = b.x * n0 + b.y * n1 + b.z * n2;
    float n2len = dot(n, n);
    n = n2len < 1e-12 ? vec3(0.0) : n * inversesqrt(n2len);
    v.uv = b.x * uv0 + b.y * uv1 + b.z * uv2;
    vec4 t = b.x * t0 + b.y * t1 + b.z * t2;
    v.tangent = vec4(t.xyz, t.w < 0.0 ? -1.0 : 1.0);
    v.normal = n;
#ifdef TEXMAP_DEFECT_DISPLACE_FACE_NORMAL
    // Sabotage (core/defects.h): each triangle moves its copy of a shared vertex along its own
    // face normal, so neighbours pull their shared edges apart (cracks).
    vec3 face = cross(p1 - p0, p2 - p0);
    vec3 direction = dot(face, face) > 0.0 ? normalize(face) : n;
#else
    vec3 direction = n;
#endif
    float h = displacementHeight(m, shading, v.uv, p);
    v.position = p + (m.surfaceDisplace.x * h) * direction;
    return v;
}

#endif
