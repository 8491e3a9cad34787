#version 460
// Texture probe: one lookup per invocation, for the filtering tests. MODE (constant 0):
//   0 textureLod 2D, 1 textureGrad 2D, 2 textureLod 3D, 3 textureGrad 3D,
//   4 lecture nearest (level = lod), 5 lecture bilinear (level = lod), 6 lecture trilinear (lod)
// Compute shaders have no implicit derivatives, so every lookup passes its LOD or gradients.
layout(constant_id = 0) const uint MODE = 0u;
layout(local_size_x = 64) in;

#include "common/lecture_sampling.glsl"

#include "shared/gpu_types.h"

layout(std430, set = 0, binding = 0) readonly buffer Lookups {
    TextureProbeLookup lookups[];
};
layout(std430, set = 0, binding = 1) writeonly buffer Results {
    vec4 results[];
};
layout(set = 0, binding = 2) uniform sampler2D texture2D_;
layout(set = 0, binding = 3) uniform sampler3D texture3D_;
layout(push_constant) uniform ProbeBlock {
    TextureProbeConstants probe;
};

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= probe.counts.x) return;
    TextureProbeLookup l = lookups[i];
    vec4 r;
    if (MODE == 0u) r = textureLod(texture2D_, l.coord.xy, l.coord.w);
    else if (MODE == 1u) r = textureGrad(texture2D_, l.coord.xy, l.dx.xy, l.dy.xy);
    else if (MODE == 2u) r = textureLod(texture3D_, l.coord.xyz, l.coord.w);
    else if (MODE == 3u) r = textureGrad(texture3D_, l.coord.xyz, l.dx.xyz, l.dy.xyz);
    else if (MODE == 4u) r = lectureNearest(texture2D_, l.coord.xy, int(l.coord.w));
    else if (MODE == 5u) r = lectureBilinearAtLevel(texture2D_, l.coord.xy, int(l.coord.w), int(probe.counts.y));
    else r = lectureTrilinear(texture2D_, l.coord.xy, l.coord.w, int(probe.counts.y));
    results[i] = r;
}
