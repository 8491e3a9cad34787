// The lecture's texture lookups written out over texelFetch (REPEAT wrap), to be compared with the
// hardware sampler (engine/reference/sampler.h has the double-precision twin):
//   nearest: "remove the integer portion", u_f = u - floor(u), i = min(floor(u_f * w), w - 1)
//            (fract can round a tiny negative u up to 1.0, so the index is clamped to w - 1)
//   bilinear: x = u_f * w - 0.5, i0 = floor(x), a = x - i0, neighbours i0 and i0 + 1 wrapped mod w
//            (Vulkan's texel centres at +0.5; the slide's floor(u * w) form is half a texel off)
//   trilinear: bilinear in levels floor(lambda) and floor(lambda) + 1, blended by fract(lambda)
#ifndef TEXMAP_LECTURE_SAMPLING_GLSL
#define TEXMAP_LECTURE_SAMPLING_GLSL

#extension GL_KHR_shader_subgroup_vote : require
#extension GL_KHR_shader_subgroup_ballot : require

int lectureNearestIndex(float u, int w) {
    float f = u - floor(u);
    return min(int(floor(f * float(w))), w - 1);
}


vec4 lectureNearest(sampler2D t, vec2 uv, int level) {
    ivec2 size = textureSize(t, level);
    return texelFetch(t, ivec2(lectureNearestIndex(uv.x, size.x), lectureNearestIndex(uv.y, size.y)), level);
}

// The bilinear lookup's lower texel i0 (before the wrap) and its weights a on a level of `size`.
struct BilinearFootprint {
    ivec2 i0;
    vec2 a;
};

BilinearFootprint lectureBilinearFootprint(vec2 uv, ivec2 size) {
#ifdef TEXMAP_DEFECT_LECTURE_NO_HALF_TEXEL
    vec2 x = (uv - floor(uv)) * vec2(size);  // sabotage (core/defects.h): the slide's x = u w
#else
    vec2 x = (uv - floor(uv)) * vec2(size) - 0.5;
#endif
    vec2 base = floor(x);
    return BilinearFootprint(ivec2(base), x - base);
}

vec4 lectureBilinear(sampler2D t, vec2 uv, int level) {
    ivec2 size = textureSize(t, level);
    BilinearFootprint f = lectureBilinearFootprint(uv, size);
    ivec2 i0 = f.i0;
    vec2 a = f.a;
    // u - floor(u) is in [0, 1), so i0 is in [-1, w - 1] and i0 + 1 in [0, w]: the REPEAT wrap
    // of each neighbour is a single select, no division (u - floor(u) may round to 1.0, giving
    // i0 = w - 1 and i0 + 1 = w, which wraps to 0 as it should).
    int x0 = i0.x < 0 ? size.x - 1 : min(i0.x, size.x - 1), x1 = i0.x + 1 >= size.x ? 0 : i0.x + 1;
    int y0 = i0.y < 0 ? size.y - 1 : min(i0.y, size.y - 1), y1 = i0.y + 1 >= size.y ? 0 : i0.y + 1;
    vec4 bottom = mix(texelFetch(t, ivec2(x0, y0), level), texelFetch(t, ivec2(x1, y0), level), a.x);
    vec4 top = mix(texelFetch(t, ivec2(x0, y1), level), texelFetch(t, ivec2(x1, y1), level), a.x);
    return mix(bottom, top, a.y);
}

// lavapipe (Mesa 22.3.6) returns 0 from texelFetch when the level differs between the lanes it
// runs together (measured: TextureLookups.LectureLevelsMayDifferPerLookup), so the level is
// reached by a loop whose counter is the same in every lane.
vec4 lectureBilinearAtLevel(sampler2D t, vec2 uv, int level, int levels) {
    // Fast path: every lane of the subgroup wants the same level (the usual case).
    if (subgroupAllEqual(level)) return lectureBilinear(t, uv, subgroupBroadcastFirst(level));
    vec4 r = vec4(0.0);
    for (int l = 0; l < levels; ++l)
        if (l == level) r = lectureBilinear(t, uv, l);
    return r;
}

vec4 lectureNearestAtLevel(sampler2D t, vec2 uv, int level, int levels) {
    if (subgroupAllEqual(level)) return lectureNearest(t, uv, subgroupBroadcastFirst(level));
    vec4 r = vec4(0.0);
    for (int l = 0; l < levels; ++l)
        if (l == level) r = lectureNearest(t, uv, l);
    return r;
}

// `levels` is the texture's mip count (passed in, so the clamp does not depend on a query).
vec4 lectureTrilinear(sampler2D t, vec2 uv, float lambda, int levels) {
    int last = levels - 1;
    float l = lambda > 0.0 ? min(lambda, float(last)) : 0.0;  // NaN -> level 0
    int l0 = int(floor(l));
    int l1 = min(l0 + 1, last);
    return mix(lectureBilinearAtLevel(t, uv, l0, levels), lectureBilinearAtLevel(t, uv, l1, levels),
               l - float(l0));
}

#endif
