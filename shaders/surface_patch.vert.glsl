#version 460
// Surface pass, vertex stage of the tessellated (displaced) variant: the base mesh's vertices go
// to the tessellation stages as they are (surface.tesc.glsl, surface.tese.glsl).
#include "common/bindings.glsl"

layout(location = kAttributePosition) in vec3 inPosition;
layout(location = kAttributeNormal) in vec3 inNormal;
layout(location = kAttributeUv) in vec2 inUv;
layout(location = kAttributeTangent) in vec4 inTangent;

layout(location = 0) out vec3 outPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outTangent;

void main() {
    outPosition = inPosition;
    outNormal = inNormal;
    outUv = inUv;
    outTangent = inTangent;
}
