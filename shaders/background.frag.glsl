#version 460
// Background pass: the latitude-longitude environment image seen along each camera ray,
//   u = 1/2 + atan2(d.x, -d.z) / (2 pi),  v = acos(d.y / |d|) / pi,
// sampled at level 0 (the image has one level, so the u seam cannot pick a coarse mip).
#include "common/bindings.glsl"
#include "common/final_color.glsl"
#include "common/surface_point.glsl"

#ifdef TEXMAP_SKYBOX
// The skybox: the scene reflects, so the background comes from the same cube map, E(d) at level 0.
#include "common/reflection.glsl"
#else
layout(set = 0, binding = kBindingEnvironment) uniform sampler2D environmentImage;
#endif

layout(location = 0) out vec4 outColor;

void main() {
    vec2 ndc = vec2(2.0 * gl_FragCoord.x / frame.viewport.x - 1.0,
                    1.0 - 2.0 * gl_FragCoord.y / frame.viewport.y);
    vec3 d = normalize(frame.cameraForward.xyz + ndc.x * frame.cameraRight.xyz +
                       ndc.y * frame.cameraUp.xyz);
#ifdef TEXMAP_SKYBOX
    outColor = vec4(finalColor(environmentAlong(d, 0.0)), 0.0);
    return;
#else
    vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * kPi), acos(clamp(d.y, -1.0, 1.0)) / kPi);
#ifdef TEXMAP_DEFECT_BACKGROUND_U_SHIFT
    uv.x += 0.002;  // sabotage (core/defects.h)
#endif
    // Alpha 0: the background, not a surface (the tests count covered pixels by alpha).
    outColor =
        vec4(finalColor(frame.environment.x * textureLod(environmentImage, uv, 0.0).rgb), 0.0);
#endif
}
