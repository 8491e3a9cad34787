// The colour a pass writes into the frame (surface.frag, background.frag, compute_output.frag),
// where the final-colour sabotages act (core/defects.h; GPU side only, the reference never sees
// them): a global gain the point-value layer must catch, and a gain on the channels above 1 the
// unclamped HDR rule must catch (docs/tolerances-point-values.md).
#ifndef TEXMAP_FINAL_COLOR_GLSL
#define TEXMAP_FINAL_COLOR_GLSL

vec3 finalColor(vec3 color) {
#if defined(TEXMAP_DEFECT_COLOR_GAIN_HALF_PERCENT)
    color *= 1.005;  // sabotage (core/defects.h)
#elif defined(TEXMAP_DEFECT_COLOR_GAIN_1PCT)
    color *= 1.01;  // sabotage (core/defects.h)
#elif defined(TEXMAP_DEFECT_COLOR_GAIN_2PCT)
    color *= 1.02;  // sabotage (core/defects.h)
#elif defined(TEXMAP_DEFECT_COLOR_GAIN_4PCT)
    color *= 1.04;  // sabotage (core/defects.h)
#endif
#if defined(TEXMAP_DEFECT_HDR_GAIN_2PCT)
    color = mix(color, 1.02 * color, greaterThan(color, vec3(1.0)));  // sabotage
#elif defined(TEXMAP_DEFECT_HDR_GAIN_5PCT)
    color = mix(color, 1.05 * color, greaterThan(color, vec3(1.0)));  // sabotage
#endif
    return color;
}

#endif
