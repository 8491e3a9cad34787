// Image material (engine/core/materials/texture_materials.h): uv = mesh uv * uvScale (scalars.xy).
// MATERIAL_VARIANT 0: the hardware sampler (filter, mip mode, wrap, LOD bias and anisotropy live in
// its VkSampler), looked up with textureGrad so the derivatives are explicit inputs.
// MATERIAL_VARIANT 1: the lecture's lookup over texelFetch (common/lecture_sampling.glsl), with
// integers.x = 0 nearest, 1 bilinear, 2 trilinear, integers.y = mip levels, scalars.z = LOD bias,
// lambda = log2(max(|du/dx, dv/dx| * size, |du/dy, dv/dy| * size)) + bias (the spec's scale factor).
#include "../common/lecture_sampling.glsl"

layout(set = 1, binding = kBindingMaterialTexture) uniform sampler2D materialImage;

vec3 materialAlbedo(MaterialParams m, SurfacePoint s) {
    vec2 scale = m.scalars.xy;
    vec2 uv = s.uv * scale, dx = s.dUVdx * scale, dy = s.dUVdy * scale;
    if (MATERIAL_VARIANT == 0u) return textureGrad(materialImage, uv, dx, dy).rgb;
    vec2 size = vec2(textureSize(materialImage, 0));
    float lambda = log2(max(length(dx * size), length(dy * size))) + m.scalars.z;
    // Huge or NaN derivatives (at the horizon, in partly covered quads) must still name a level:
    // float->int of Inf or NaN is undefined, and a level outside the loop's range reads as black.
    lambda = lambda > -64.0 ? min(lambda, 64.0) : -64.0;
    int levels = int(m.integers.y);
    if (m.integers.x == 2u) return lectureTrilinear(materialImage, uv, lambda, levels).rgb;
    // Nearest level: the spec's ceil(lambda + 1/2) - 1 for lambda > 1/2, else level 0.
    int level = lambda <= 0.5 ? 0 : clamp(int(ceil(lambda + 0.5)) - 1, 0, levels - 1);
    if (m.integers.x == 1u) return lectureBilinearAtLevel(materialImage, uv, level, levels).rgb;
    return lectureNearestAtLevel(materialImage, uv, level, levels).rgb;
}
