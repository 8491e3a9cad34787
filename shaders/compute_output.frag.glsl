#version 460
// The compute path's write into the render target: the frame image the shade and miss passes
// filled, pixel for pixel, drawn over the target with one triangle (background.vert.glsl), so
// that any target (an offscreen image, a swapchain image of any format) receives it through its
// colour attachment. Alpha passes through: 1 where a surface was hit, 0 for the background.
#include "common/final_color.glsl"
#include "shared/gpu_types.h"

layout(set = 0, binding = kBindingComputeFrame, rgba32f) uniform readonly image2D computeFrame;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 c = imageLoad(computeFrame, ivec2(gl_FragCoord.xy));
    outColor = vec4(finalColor(c.rgb), c.a);
}
