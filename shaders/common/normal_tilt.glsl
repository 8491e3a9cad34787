// The shading normal's graded sabotage for the sensitivity sweep (core/defects.h, GPU side only;
// docs/sensitivity.md): the normal the lighting and the reflection use, after the bump, turned by
// TEXMAP_DEFECT_NORMAL_TILT_DEGREES towards t = normalize(cross(e, n)), with e the view space's
// up (its x where n is within about 8 degrees of up): n' = cos(a) n + sin(a) t, still unit length.
#ifndef TEXMAP_NORMAL_TILT_GLSL
#define TEXMAP_NORMAL_TILT_GLSL

vec3 tiltedNormal(vec3 n) {
#ifdef TEXMAP_DEFECT_NORMAL_TILT_DEGREES
    const float a = radians(float(TEXMAP_DEFECT_NORMAL_TILT_DEGREES));
    vec3 e = abs(n.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(e, n));
    return cos(a) * n + sin(a) * t;
#else
    return n;
#endif
}

#endif
