#version 460
// Cube probe (engine/gpu/cube_probe.h): one textureLod of a cube map per invocation, at the
// direction coord.xyz and the LOD coord.w, for the face-selection and edge-filtering tests.
layout(local_size_x = 64) in;

#include "shared/gpu_types.h"

layout(std430, set = 0, binding = 0) readonly buffer Lookups {
    TextureProbeLookup lookups[];
};
layout(std430, set = 0, binding = 1) writeonly buffer Results {
    vec4 results[];
};
layout(set = 0, binding = 2) uniform samplerCube cube;
layout(push_constant) uniform ProbeBlock {
    TextureProbeConstants probe;
};

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= probe.counts.x) return;
    TextureProbeLookup l = lookups[i];
    results[i] = textureLod(cube, l.coord.xyz, l.coord.w);
}
