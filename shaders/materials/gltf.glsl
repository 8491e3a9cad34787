// glTF material (engine/core/materials/gltf_material.h): albedo = baseColorFactor.rgb times the
// base-colour texture at the mesh UVs (glTF's UV origin is the first texel row, as Vulkan's), the
// texture sRGB-decoded by its VkSampler (filter, mip mode and wrap are in the sampler).
//   colorA = baseColorFactor (rgb; a unused: texmap draws glTF materials opaque)
// MATERIAL_VARIANT bit 0 (kGltfBaseColorTexture) and TEXMAP_GLTF_BASE_COLOR_TEXTURE: textured.
#ifdef TEXMAP_GLTF_BASE_COLOR_TEXTURE
layout(set = 1, binding = kBindingMaterialTexture) uniform sampler2D baseColorTexture;
#endif

ShadingSample materialShade(MaterialParams m, SurfacePoint s) {
    vec3 albedo = m.colorA.rgb;
#ifdef TEXMAP_GLTF_BASE_COLOR_TEXTURE
    // textureGrad with the UV derivatives the surface point carries (as the image material).
    vec2 uv = s.uv;
#ifdef TEXMAP_DEFECT_UV_SHIFT_TEXELS
    // Graded sabotage (core/defects.h): the lookup TEXMAP_DEFECT_UV_SHIFT_TEXELS level-0 texels
    // off in u and in v.
    uv += float(TEXMAP_DEFECT_UV_SHIFT_TEXELS) / vec2(textureSize(baseColorTexture, 0));
#endif
    albedo *= textureGrad(baseColorTexture, uv, s.dUVdx, s.dUVdy).rgb;
#endif
    return shadingSample(albedo, s);
}
