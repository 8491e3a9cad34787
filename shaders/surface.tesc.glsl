#version 460
// Surface pass, tessellation control stage of a displaced material: every outer level and the
// inner level are the material's level (MaterialParams.surfaceDisplace.y, clamped on the host by
// core/displacement.h's displacementLevel). Clamped here again to [1, kMaxDisplacementLevel]
// (NaN to 1): the spec discards a patch whose outer level is <= 0 or NaN, which would leave a
// hole, and a level above maxTessellationGenerationLevel is clamped by the tessellator anyway.
#include "common/bindings.glsl"
#include "common/drawn_material.glsl"

layout(vertices = 3) out;

layout(location = 0) in vec3 inPosition[];
layout(location = 1) in vec3 inNormal[];
layout(location = 2) in vec2 inUv[];
layout(location = 3) in vec4 inTangent[];

layout(location = 0) out vec3 outPosition[];
layout(location = 1) out vec3 outNormal[];
layout(location = 2) out vec2 outUv[];
layout(location = 3) out vec4 outTangent[];

const float kMaxDisplacementLevel = 64.0;  // core/displacement.h

void main() {
    outPosition[gl_InvocationID] = inPosition[gl_InvocationID];
    outNormal[gl_InvocationID] = inNormal[gl_InvocationID];
    outUv[gl_InvocationID] = inUv[gl_InvocationID];
    outTangent[gl_InvocationID] = inTangent[gl_InvocationID];
    if (gl_InvocationID == 0) {
        float requested = drawnMaterial.surfaceDisplace.y;
        float level = requested > 1.0 ? min(ceil(requested), kMaxDisplacementLevel) : 1.0;
        gl_TessLevelOuter[0] = level;
        gl_TessLevelOuter[1] = level;
        gl_TessLevelOuter[2] = level;
        gl_TessLevelInner[0] = level;
    }
}
