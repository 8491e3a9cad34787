// Solid stripes (formula and parameters: engine/core/materials/stripes.cpp):
//   colorA = color0, colorB = color1, vectorA.xyz = unit axis, vectorA.w = width,
//   integers.x = 1: box-filtered over the footprint ("antialias": true);
//   hard (MATERIAL_VARIANT == kStripesHard): t = sin(pi s / w) > 0 ? 1 : 0, else t = (1 + sin(pi s / w)) / 2.
// Both colours equal (MATERIAL_VARIANT == kStripesUniform): that colour, the pattern left out.
// The phase is reduced in whole periods before sin: q = fract(s / (2 w)), and
// sin(pi s / w) = sin(2 pi q) = -sin(2 pi (q - 1/2)), an argument in [-pi, pi) where the Vulkan spec
// bounds sin's error by 2^-11; the hard test sin(2 pi q) > 0 <=> 0 < q < 1/2 needs no sin at all.
// Antialiased, t is its mean over a box of width D along s, half-width h = D / (4 w) in periods:
// hard, the covered fraction (boxCoverage); smooth, 1/2 - 1/2 sin(2 pi (q - 1/2)) sinc(2 pi h).
// The sinc factor's error is at most 2^-12 (common/box_filter.glsl), so t's stays within 2^-11.

#include "../common/box_filter.glsl"

ShadingSample materialShade(MaterialParams m, SurfacePoint s) {
    if (MATERIAL_VARIANT == kStripesUniform) return shadingSample(m.colorA.rgb, s);
    float width = max(m.vectorA.w, 1e-30);  // width -> 0 would give inf * 0 = NaN
#ifdef TEXMAP_DEFECT_STRIPES_WIDTH_101
    width *= 1.01;  // sabotage (core/defects.h)
#endif
    vec3 p = s.objectPosition;
#ifdef TEXMAP_DEFECT_STRIPES_WORLD_SPACE
    // Sabotage (core/defects.h): the point goes through float32 world space and back (the model
    // matrix's rows in vectorB, scalars, scalarsB; its inverse's in colorC, bakeOrigin,
    // bakeInvExtent), as a renderer that keeps world-space positions in float does.
    vec3 world = vec3(dot(m.vectorB, vec4(p, 1.0)), dot(m.scalars, vec4(p, 1.0)),
                      dot(m.scalarsB, vec4(p, 1.0)));
    p = vec3(dot(m.colorC, vec4(world, 1.0)), dot(m.bakeOrigin, vec4(world, 1.0)),
             dot(m.bakeInvExtent, vec4(world, 1.0)));
#endif
    float q = fract(dot(p, m.vectorA.xyz) / (2.0 * width));
    bool antialias = m.integers.x != 0u;
    float h = antialias ? boxWidth(m.vectorA.xyz, s.dPdx, s.dPdy) / (4.0 * width) : 0.0;
    float t;
    if (MATERIAL_VARIANT == kStripesHard) {
        t = (q > 0.0 && q < 0.5) ? 1.0 : 0.0;
        if (antialias) t = boxCoverage(q, h, t);
    } else {
        float wave = -sin(2.0 * kPi * (q - 0.5));
        if (antialias && h >= kBoxPointWidth) wave *= boxSinc(h);
        t = 0.5 + 0.5 * wave;
    }
    return shadingSample(mix(m.colorA.rgb, m.colorB.rgb, t), s);
}
