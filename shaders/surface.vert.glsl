#version 460
// Surface pass, vertex stage (common/surface_vertex.glsl has the outputs).
#include "common/bindings.glsl"
#include "common/surface_vertex.glsl"

// The options every kind has (core/surface_options.h); Gouraud lights the vertices.
layout(constant_id = 1) const uint SHADING_VARIANT = 0u;

layout(location = kAttributePosition) in vec3 inPosition;
layout(location = kAttributeNormal) in vec3 inNormal;
layout(location = kAttributeUv) in vec2 inUv;
layout(location = kAttributeTangent) in vec4 inTangent;

void main() { emitSurfaceVertex(inPosition, inNormal, inUv, inTangent, SHADING_VARIANT); }
