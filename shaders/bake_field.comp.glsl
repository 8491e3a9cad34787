#version 460
// Bake pass: the noise field of one material evaluated once per texel of a 3D texture over its
// box in q space (engine/core/materials/noise_family.h, noiseBakeDomain): texel (i, j, k) holds
// f(origin + (ijk + 0.5) / N * extent) with the texel spacing as the footprint.
#define TEXMAP_BAKE_PASS 1
#include "common/bindings.glsl"

layout(constant_id = 0) const uint MATERIAL_VARIANT = 0u;
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

#include <texmap/material.glsl>

layout(set = 1, binding = kBindingBakedField, r32f) uniform writeonly image3D field;

void main() {
    ivec3 size = imageSize(field);
    ivec3 texel = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(texel, size))) return;
    MaterialParams m = materials[object.indices.x];
    vec3 extent = 1.0 / m.bakeInvExtent.xyz;
    vec3 q = m.bakeOrigin.xyz + (vec3(texel) + 0.5) / vec3(size) * extent;
    float footprint = max(extent.x, max(extent.y, extent.z)) / float(size.x);
    imageStore(field, texel, vec4(noiseFieldAt(m, q, footprint), 0.0, 0.0, 0.0));
}
