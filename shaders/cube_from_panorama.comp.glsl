#version 460
// Environment cube, level 0, from the latitude-longitude panorama (engine/gpu/environment_cube.h):
// texel (i, j) of face f holds the panorama's bilinear value (level 0, u repeating, v clamped)
// along the direction through the texel's centre (common/cube_face.glsl), at the lat-long
// coordinates of common/lat_long.glsl. gl_GlobalInvocationID.z is the face.
#include "common/cube_face.glsl"
#include "common/lat_long.glsl"
#include "shared/gpu_types.h"

layout(local_size_x = kCubeGroupSize, local_size_y = kCubeGroupSize, local_size_z = 1) in;

layout(set = 0, binding = kBindingEnvironment) uniform sampler2D panorama;
layout(set = 1, binding = kBindingCubeTarget, rgba32f) uniform writeonly image2DArray target;
layout(push_constant) uniform CubeBlock {
    CubeBuildConstants build;
};

void main() {
    uvec3 id = gl_GlobalInvocationID;
    uint size = build.size.x;
    if (id.x >= size || id.y >= size) return;
    vec3 d = cubeTexelDirection(id.z, id.xy, size);
    vec3 c = textureLod(panorama, latLongCoordinates(d), 0.0).rgb;
    uint layer = id.z;
#ifdef TEXMAP_DEFECT_CUBE_FACE_SWAPPED
    if (layer < 2u) layer = 1u - layer;  // sabotage (core/defects.h): +X and -X swapped
#endif
    imageStore(target, ivec3(id.xy, layer), vec4(c, 1.0));
}
