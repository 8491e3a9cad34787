// Image material (engine/core/materials/texture_materials.h). The texture coordinate is
//   st = uvScale * uv + uvOffset  (scalars.xy, colorA.xy)
// with uv the mesh's UVs, or, by the mapping in MATERIAL_VARIANT's bits 1-2
// (kImageMappingShift), the lecture's spherical, a cylindrical or a planar mapping of the object's
// point (common/mapping.glsl) about the object's box: vectorA = (centre, radius), vectorB.xyz and
// scalarsB.xyz its corners. A mapping's v grows northward (the lecture), Vulkan's t from the top
// row, so mapped lookups take st from (u, 1 - v).
// MATERIAL_VARIANT bit 0 clear: the hardware sampler (filter, mip mode, wrap, LOD bias and
// anisotropy live in its VkSampler), looked up with textureGrad so the derivatives are explicit.
// Bit 0 set (kImageLecture): the lecture's lookup over texelFetch (common/lecture_sampling.glsl),
// with integers.x = 0 nearest, 1 bilinear, 2 trilinear, integers.y = mip levels, scalars.z = LOD
// bias, lambda = log2(max(|dst/dx| * size, |dst/dy| * size)) + bias (the spec's scale factor).
#include "../common/lecture_sampling.glsl"
#include "../common/mapping.glsl"

layout(set = 1, binding = kBindingMaterialTexture) uniform sampler2D materialImage;

// The texture coordinate and its derivatives, by the variant's mapping.
MappedUv imageCoordinate(MaterialParams m, SurfacePoint s) {
    uint mapping = (MATERIAL_VARIANT >> kImageMappingShift) & 3u;
    MappedUv t;
    if (mapping == kMappingUv) {
        t.uv = s.uv;
        t.dx = s.dUVdx;
        t.dy = s.dUVdy;
    } else {
        if (mapping == kMappingSpherical)
            t = sphericalUv(s.objectPosition, s.dPdx, s.dPdy, m.vectorA.xyz, m.vectorA.w);
        else if (mapping == kMappingCylindrical)
            t = cylindricalUv(s.objectPosition, s.dPdx, s.dPdy, m.vectorA.xyz, m.vectorB.xyz,
                              m.scalarsB.xyz);
        else
            t = planarUv(s.objectPosition, s.dPdx, s.dPdy, m.vectorB.xyz, m.scalarsB.xyz);
        t.uv.y = 1.0 - t.uv.y;
        t.dx.y = -t.dx.y;
        t.dy.y = -t.dy.y;
#ifdef TEXMAP_DEFECT_SEAM_RAW_DERIVATIVE
        // Sabotage (core/defects.h): finite differences of the wrapped u, as a naive shader takes.
        t.dx = dFdx(t.uv);
        t.dy = dFdy(t.uv);
#endif
    }
    vec2 scale = m.scalars.xy;
    t.uv = t.uv * scale + m.colorA.xy;
    t.dx *= scale;
    t.dy *= scale;
    return t;
}

vec3 imageAlbedo(MaterialParams m, SurfacePoint s) {
    MappedUv t = imageCoordinate(m, s);
    vec2 uv = t.uv, dx = t.dx, dy = t.dy;
#ifdef TEXMAP_DEFECT_UV_SHIFT_TEXELS
    // Graded sabotage (core/defects.h): the lookup TEXMAP_DEFECT_UV_SHIFT_TEXELS level-0 texels
    // off in u and in v.
    uv += float(TEXMAP_DEFECT_UV_SHIFT_TEXELS) / vec2(textureSize(materialImage, 0));
#endif
    if ((MATERIAL_VARIANT & kImageLecture) == 0u) return textureGrad(materialImage, uv, dx, dy).rgb;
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

ShadingSample materialShade(MaterialParams m, SurfacePoint s) {
    return shadingSample(imageAlbedo(m, s), s);
}
