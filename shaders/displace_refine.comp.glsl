#version 460
// The compute refinement of a displaced mesh (core/surface_options.h, "displacement" with
// "method": "compute"): one invocation per refined vertex, from its three base vertices and
// weights (DisplaceSource, core/displacement.h's refineTopology, made on the host with the index
// buffer), by the same function as the tessellation evaluation stage (common/displacement.glsl).
// The surface pass then draws the written vertices with the host's indices like any mesh.
#include "common/bindings.glsl"

layout(constant_id = 0) const uint MATERIAL_VARIANT = 0u;
layout(constant_id = 1) const uint SHADING_VARIANT = 0u;

#include "common/displacement.glsl"

layout(local_size_x = 64) in;

// gpu::Vertex is 48 tightly packed bytes: 12 floats (position, normal, uv, tangent).
layout(std430, set = 1, binding = kBindingRefineBase) readonly buffer BaseBlock {
    float baseVertices[];
};
layout(std430, set = 1, binding = kBindingRefineSources) readonly buffer SourceBlock {
    DisplaceSource sources[];
};
layout(std430, set = 1, binding = kBindingRefineOut) writeonly buffer OutBlock {
    float refinedVertices[];
};

vec3 baseVec3(uint v, uint at) {
    uint i = 12u * v + at;
    return vec3(baseVertices[i], baseVertices[i + 1u], baseVertices[i + 2u]);
}

void main() {
    uint id = gl_GlobalInvocationID.x;
    if (id >= object.indices.y) return;  // indices.y: the refined vertex count
    DisplaceSource s = sources[id];
    uvec3 b = s.base.xyz;
    DisplacedVertex v = displacedVertex(
        materials[object.indices.x], SHADING_VARIANT, s.weights.xyz, baseVec3(b.x, 0u),
        baseVec3(b.y, 0u), baseVec3(b.z, 0u), baseVec3(b.x, 3u), baseVec3(b.y, 3u),
        baseVec3(b.z, 3u), vec2(baseVertices[12u * b.x + 6u], baseVertices[12u * b.x + 7u]),
        vec2(baseVertices[12u * b.y + 6u], baseVertices[12u * b.y + 7u]),
        vec2(baseVertices[12u * b.z + 6u], baseVertices[12u * b.z + 7u]),
        vec4(baseVec3(b.x, 8u), baseVertices[12u * b.x + 11u]),
        vec4(baseVec3(b.y, 8u), baseVertices[12u * b.y + 11u]),
        vec4(baseVec3(b.z, 8u), baseVertices[12u * b.z + 11u]));
    float values[12] = float[12](v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y,
                                 v.normal.z, v.uv.x, v.uv.y, v.tangent.x, v.tangent.y,
                                 v.tangent.z, v.tangent.w);
    for (uint k = 0u; k < 12u; ++k) refinedVertices[12u * id + k] = values[k];
}
