#version 460
// Surface pass, tessellation evaluation stage of a displaced material: each generated point is
// the refined vertex at barycentric gl_TessCoord (u, v, w the weights of patch vertices 0, 1, 2),
// moved by the height field (common/displacement.glsl), and leaves with the outputs the vertex
// stage gives an undisplaced mesh (common/surface_vertex.glsl).
#include "common/bindings.glsl"
#include "common/drawn_material.glsl"

layout(constant_id = 0) const uint MATERIAL_VARIANT = 0u;
layout(constant_id = 1) const uint SHADING_VARIANT = 0u;

#include "common/displacement.glsl"
#include "common/surface_vertex.glsl"

// Equal spacing: the spec's subdivision that core/displacement.h writes out for the reference
// and the compute refinement. ccw: generated triangles keep the base mesh's winding.
layout(triangles, equal_spacing, ccw) in;

layout(location = 0) in vec3 inPosition[];
layout(location = 1) in vec3 inNormal[];
layout(location = 2) in vec2 inUv[];
layout(location = 3) in vec4 inTangent[];

void main() {
    DisplacedVertex v = displacedVertex(
        drawnMaterial, SHADING_VARIANT, gl_TessCoord, inPosition[0], inPosition[1],
        inPosition[2], inNormal[0], inNormal[1], inNormal[2], inUv[0], inUv[1], inUv[2],
        inTangent[0], inTangent[1], inTangent[2]);
    emitSurfaceVertex(v.position, v.normal, v.uv, v.tangent, SHADING_VARIANT);
}
