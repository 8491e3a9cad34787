// Bump mapping: three sources, each changing only the shading normal (the formulas, and the rule
// for zero vectors and normals below the surface, are in engine/core/surface_options.h; the CPU
// reference's twin is engine/reference/bump.h). The source is the bump bits of SHADING_VARIANT
// (specialization constant 1); the parameters are MaterialParams.surfaceBump (x strength, y 1 for
// raw vectors, zw uvScale or z the noise's scale) and surfaceBumpOffset.xyz (the noise's offset).
// The maps are read at level 0 by the lecture's bilinear lookup over texelFetch (Vulkan's texel
// centres, REPEAT), whose weights are exact in float.
#ifndef TEXMAP_BUMP_GLSL
#define TEXMAP_BUMP_GLSL

#ifdef TEXMAP_BUMP_TEXTURE
#include "lecture_sampling.glsl"
layout(set = 1, binding = kBindingBumpTexture) uniform sampler2D bumpTexture;
#endif
#ifdef TEXMAP_BUMP_NOISE
#include "noise.glsl"
#endif

// View space: N the unit normal being bumped, T and B unit (T perpendicular to N, B = w N x T),
// geometricOut the triangle's plane turned to N's side.
struct BumpFrame {
    vec3 normal;
    vec3 tangent;
    vec3 bitangent;
    vec3 geometricOut;
};

// pbrt-v4's CoordinateSystem (core/tangents.h): a unit tangent perpendicular to unit n.
vec3 orthonormalTangent(vec3 n) {
    float s = n.z < 0.0 ? -1.0 : 1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
}

// T = normalize(t - (t.N) N) when |t - (t.N) N|^2 > 1e-12 |t|^2, else CoordinateSystem(N);
// B = sign(w) (N x T); `geometric` faces the viewer.
BumpFrame bumpFrame(vec3 n, vec4 tangent, vec3 geometric) {
    BumpFrame f;
    f.normal = n;
    vec3 t = tangent.xyz - dot(tangent.xyz, n) * n;
    float t2 = dot(t, t);
    f.tangent = t2 > 1e-12 * dot(tangent.xyz, tangent.xyz) ? t * inversesqrt(t2)
                                                           : orthonormalTangent(n);
    f.bitangent = (tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, f.tangent);
    f.geometricOut = dot(geometric, n) < 0.0 ? -geometric : geometric;
    return f;
}

// The guards every source shares: n' equal to N returns N as it is (strength 0 is then
// bit-identical to no bump); |n'|^2 < 1e-12 (normalize(0) is undefined; below |n'| = 1e-6 only
// rounding is left) returns geometricOut;
// a unit normal below the surface (n.gOut < 0) is mirrored in its plane, n - 2 (n.gOut) gOut.
vec3 finishBump(BumpFrame f, vec3 perturbed) {
    if (all(equal(perturbed, f.normal))) return f.normal;
    float length2 = dot(perturbed, perturbed);
#ifndef TEXMAP_DEFECT_BUMP_ZERO_UNGUARDED
    if (isnan(length2) || length2 < 1e-12) return f.geometricOut;
#endif
#ifdef TEXMAP_DEFECT_BUMP_NOT_RENORMALIZED
    vec3 n = perturbed;  // sabotage (core/defects.h): the bumped normal keeps its length
#else
    vec3 n = perturbed * inversesqrt(length2);
#endif
    float below = dot(n, f.geometricOut);
    return below < 0.0 ? n - 2.0 * below * f.geometricOut : n;
}

#ifdef TEXMAP_BUMP_TEXTURE
// The lecture's bump map: n' = N + s (vx T + vy B + vz N), v the texel (raw) or 2c - 1.
vec3 mapPerturbed(MaterialParams m, BumpFrame f, vec2 uv) {
    vec3 c = lectureBilinear(bumpTexture, m.surfaceBump.zw * uv, 0).rgb;
    vec3 v = m.surfaceBump.y > 0.5 ? c : 2.0 * c - 1.0;
    return f.normal + m.surfaceBump.x * (v.x * f.tangent + v.y * f.bitangent + v.z * f.normal);
}

// REPEAT's wrap of a texel index in [-2, w + 1] (the footprint below): one select each way, no
// integer division (which lavapipe runs lane by lane: measured, the height-map row took 1.4x as
// long with i % w). The clamp makes it exact for w = 1 too, where every index is texel 0.
int wrapTexel(int i, int w) {
    return clamp(i < 0 ? i + w : (i >= w ? i - w : i), 0, w - 1);
}

// A height map's gradient by central differences one texel apart (the step is the texel size of
// level 0, the only level read): h_u = (h(st + (1/w, 0)) - h(st - (1/w, 0))) w / 2, likewise h_v;
// n' = N - s (h_u T + h_v B). Each h is the lecture's bilinear lookup (lectureBilinear); a step of
// one whole texel moves its 2x2 footprint by one texel and keeps its weights (a, b), so the four
// lookups are written out over the 12 texels of their footprints with the weights of st, instead
// of four lookups of 4 texels each (measured: bench frames' height-map row, README).
vec2 heightGradient(sampler2D t, vec2 st) {
    ivec2 size = textureSize(t, 0);
    BilinearFootprint footprint = lectureBilinearFootprint(st, size);
    ivec2 i0 = footprint.i0;
    vec2 a = footprint.a;
    // Columns c[k] = i0.x - 1 + k and rows r[k] = i0.y - 1 + k, k = 0..3, wrapped.
    int c0 = wrapTexel(i0.x - 1, size.x), c1 = wrapTexel(i0.x, size.x),
        c2 = wrapTexel(i0.x + 1, size.x), c3 = wrapTexel(i0.x + 2, size.x);
    int r0 = wrapTexel(i0.y - 1, size.y), r1 = wrapTexel(i0.y, size.y),
        r2 = wrapTexel(i0.y + 1, size.y), r3 = wrapTexel(i0.y + 2, size.y);
    float h11 = texelFetch(t, ivec2(c1, r1), 0).r, h21 = texelFetch(t, ivec2(c2, r1), 0).r;
    float h12 = texelFetch(t, ivec2(c1, r2), 0).r, h22 = texelFetch(t, ivec2(c2, r2), 0).r;
    // h(st - du) over columns 0-1, h(st + du) over columns 2-3, both on rows 1-2.
    float minusU = mix(mix(texelFetch(t, ivec2(c0, r1), 0).r, h11, a.x),
                       mix(texelFetch(t, ivec2(c0, r2), 0).r, h12, a.x), a.y);
    float plusU = mix(mix(h21, texelFetch(t, ivec2(c3, r1), 0).r, a.x),
                      mix(h22, texelFetch(t, ivec2(c3, r2), 0).r, a.x), a.y);
    // h(st - dv) over rows 0-1, h(st + dv) over rows 2-3, both on columns 1-2.
    float minusV = mix(mix(texelFetch(t, ivec2(c1, r0), 0).r, texelFetch(t, ivec2(c2, r0), 0).r, a.x),
                       mix(h11, h21, a.x), a.y);
    float plusV = mix(mix(h12, h22, a.x),
                      mix(texelFetch(t, ivec2(c1, r3), 0).r, texelFetch(t, ivec2(c2, r3), 0).r, a.x),
                      a.y);
    return vec2((plusU - minusU) * (0.5 * float(size.x)), (plusV - minusV) * (0.5 * float(size.y)));
}

vec3 heightPerturbed(MaterialParams m, BumpFrame f, vec2 uv) {
    vec2 g = heightGradient(bumpTexture, m.surfaceBump.zw * uv);
    return f.normal - m.surfaceBump.x * (g.x * f.tangent + g.y * f.bitangent);
}
#endif

#ifdef TEXMAP_BUMP_NOISE
// The noise's analytic gradient: h = n(scale p + offset) (Hermite, the lecture's weight), G its
// view-space gradient (the normal matrix takes object-space gradients, which are covectors, to
// view space); n' = N - s (G - (G.N) N).
vec3 noisePerturbed(MaterialParams m, BumpFrame f, SurfacePoint s, mat3 normalMatrix) {
    float scale = m.surfaceBump.z;
    vec4 n = perlinNoiseWithGradient(scale * s.objectPosition + m.surfaceBumpOffset.xyz, false);
    vec3 g = normalMatrix * (scale * n.yzw);
    return f.normal - m.surfaceBump.x * (g - dot(g, f.normal) * f.normal);
}
#endif

// The bumped shading normal for the variant's source `bump` (kBump*); `normalMatrix` takes
// object-space covectors to view space (the object's, or on the compute path the instance's).
vec3 bumpedNormal(MaterialParams m, SurfacePoint s, vec3 normal, vec4 tangent, uint bump,
                  mat3 normalMatrix) {
    BumpFrame f = bumpFrame(normal, tangent, s.geometricNormal);
    vec3 perturbed = normal;
#ifdef TEXMAP_BUMP_TEXTURE
    if (bump == kBumpMap) perturbed = mapPerturbed(m, f, s.uv);
    if (bump == kBumpHeight) perturbed = heightPerturbed(m, f, s.uv);
#endif
#ifdef TEXMAP_BUMP_NOISE
    if (bump == kBumpNoise) perturbed = noisePerturbed(m, f, s, normalMatrix);
#endif
    return finishBump(f, perturbed);
}

#endif
