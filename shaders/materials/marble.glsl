// Marble: v = sin(frequency * dot(p, axis) + amplitude * turbulence(q)), t = (1 + v) / 2, through
// a ramp of two or three colours (colorC.w = count).
#include "../common/noise_material.glsl"

#ifndef TEXMAP_BAKE_PASS
vec3 materialAlbedo(MaterialParams m, SurfacePoint s) {
    float f = noiseField(m, s);
    float v = sin(m.vectorA.w * dot(s.objectPosition, m.vectorA.xyz) + m.vectorB.w * f);
    float t = 0.5 + 0.5 * v;
    if (m.colorC.w > 2.5) {
        return t < 0.5 ? mix(m.colorA.rgb, m.colorB.rgb, 2.0 * t) : mix(m.colorB.rgb, m.colorC.rgb, 2.0 * t - 1.0);
    }
    return mix(m.colorA.rgb, m.colorB.rgb, t);
}
#endif
