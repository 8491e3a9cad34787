#version 460
// Environment cube, level n + 1 from level n, per face: the 2x2 box mean
//   c(i, j) = (t(2i, 2j) + t(2i + 1, 2j) + t(2i, 2j + 1) + t(2i + 1, 2j + 1)) / 4
// (face sizes are powers of two). gl_GlobalInvocationID.z is the face.
#include "shared/gpu_types.h"

layout(local_size_x = kCubeGroupSize, local_size_y = kCubeGroupSize, local_size_z = 1) in;

layout(set = 1, binding = kBindingCubeTarget, rgba32f) uniform writeonly image2DArray target;
layout(set = 1, binding = kBindingCubeSource, rgba32f) uniform readonly image2DArray source;
layout(push_constant) uniform CubeBlock {
    CubeBuildConstants build;
};

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= build.size.x || id.y >= build.size.x) return;
    ivec3 p = ivec3(2 * ivec2(id.xy), int(id.z));
    vec4 sum = imageLoad(source, p) + imageLoad(source, p + ivec3(1, 0, 0)) +
               imageLoad(source, p + ivec3(0, 1, 0)) + imageLoad(source, p + ivec3(1, 1, 0));
    imageStore(target, ivec3(id), 0.25 * sum);
}
