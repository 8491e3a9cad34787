#version 460
// Miss pass of the compute path: the background of every pixel of the band whose ray met
// nothing (the miss queue), with alpha 0 (not a surface), as the raster path's clear and
// background pass: the frame's colour, or with TEXMAP_ENVIRONMENT_IMAGE the latitude-longitude
// environment along the world-space camera ray, the formula of shaders/background.frag.glsl:
//   u = 1/2 + atan2(d.x, -d.z) / (2 pi),  v = acos(d.y / |d|) / pi, at level 0;
// or with TEXMAP_SKYBOX (the scene reflects a cube made from the panorama) that cube along the
// ray, at level 0, as the raster path's skybox.
// Push constants: indices.z = the band's first row.
#include "common/bindings.glsl"
#include "common/surface_point.glsl"
#include "common/wavefront.glsl"

layout(local_size_x = kShadeGroupSize) in;

#ifdef TEXMAP_SKYBOX
#include "common/reflection.glsl"
#elif defined(TEXMAP_ENVIRONMENT_IMAGE)
layout(set = 0, binding = kBindingEnvironment) uniform sampler2D environmentImage;
#endif

void main() {
    uint entry = gl_GlobalInvocationID.x;
    if (entry >= shadeQueueCounts[kMissQueue].dispatch.w) return;
    ivec2 pixel = pixelOfSlot(shadeQueues[entry], object.indices.z);
    vec3 color = frame.background.rgb;
#ifdef TEXMAP_ENVIRONMENT_IMAGE
    vec2 ndc = vec2(2.0 * (float(pixel.x) + 0.5) / frame.viewport.x - 1.0,
                    1.0 - 2.0 * (float(pixel.y) + 0.5) / frame.viewport.y);
    vec3 d = normalize(frame.cameraForward.xyz + ndc.x * frame.cameraRight.xyz +
                       ndc.y * frame.cameraUp.xyz);
#ifdef TEXMAP_SKYBOX
    color = environmentAlong(d, 0.0);
#else
    vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * kPi), acos(clamp(d.y, -1.0, 1.0)) / kPi);
#ifdef TEXMAP_DEFECT_BACKGROUND_U_SHIFT
    uv.x += 0.002;  // sabotage (core/defects.h)
#endif
    color = frame.environment.x * textureLod(environmentImage, uv, 0.0).rgb;
#endif
#endif
    imageStore(computeFrame, pixel, vec4(color, 0.0));
}
