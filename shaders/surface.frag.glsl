#version 460
// Surface pass, fragment stage. The material is chosen per pipeline: <texmap/material.glsl> is
// resolved by the engine to shaders/materials/<kind>.glsl, and MATERIAL_VARIANT (specialization
// constant 0) picks a variant inside it. The material returns a ShadingSample (albedo and shading
// normal), which lighting uses.

#include "common/bindings.glsl"
#include "common/drawn_material.glsl"
#include "common/final_color.glsl"
#include "common/lighting.glsl"
#include "common/surface_point.glsl"

layout(constant_id = 0) const uint MATERIAL_VARIANT = 0u;
// The options every kind has (core/surface_options.h): lighting model, Gouraud or Phong, bump.
layout(constant_id = 1) const uint SHADING_VARIANT = 0u;

#include <texmap/material.glsl>

#include "common/bump.glsl"
#ifdef TEXMAP_REFLECT
#include "common/reflection.glsl"
#endif

layout(location = 0) in vec3 inObjectPosition;
layout(location = 1) in vec3 inViewNormal;
#ifdef TEXMAP_DEFECT_UV_AFFINE
layout(location = 2) noperspective in vec2 inUv;  // sabotage (core/defects.h)
#else
layout(location = 2) in vec2 inUv;
#endif
layout(location = 3) in vec3 inViewPosition;
layout(location = 4) in vec4 inViewTangent;  // xyz not unit; w: handedness (mirror included)
// Gouraud: the lighting terms of the vertices, interpolated (perspective-correct).
layout(location = 5) in vec3 inDiffuse;
layout(location = 6) in vec3 inSpecular;

layout(location = 0) out vec4 outColor;

void main() {
    SurfacePoint s;
    s.objectPosition = inObjectPosition;
    s.dPdx = dFdx(inObjectPosition);
    s.dPdy = dFdy(inObjectPosition);
    s.uv = inUv;
    s.dUVdx = dFdx(inUv);
    s.dUVdy = dFdy(inUv);
    s.normal = normalize(inViewNormal);
    s.viewDirection = normalize(-inViewPosition);
    // The plane of the triangle from the position's derivatives, turned towards the viewer.
    vec3 plane = normalize(cross(dFdx(inViewPosition), dFdy(inViewPosition)));
    s.geometricNormal = dot(plane, s.viewDirection) < 0.0 ? -plane : plane;
    uint bump = (SHADING_VARIANT >> kShadingBumpShift) & kShadingBumpMask;
    s.tangent = vec3(0.0);
    s.bitangent = vec3(0.0);
    if (bump != kBumpNone) {  // the tangent frame only where a bump uses it
        BumpFrame f = bumpFrame(s.normal, inViewTangent, s.geometricNormal);
        s.tangent = f.tangent;
        s.bitangent = f.bitangent;
    }
    MaterialParams m = drawnMaterial;
    ShadingSample shading = materialShade(m, s);
    // The bump changes the shading normal the material returned, and nothing else.
    if (bump != kBumpNone)
        shading.normal = bumpedNormal(m, s, shading.normal, inViewTangent, bump,
                                      mat3(object.normalColumns[0].xyz, object.normalColumns[1].xyz,
                                           object.normalColumns[2].xyz));
    vec3 color;
    if ((SHADING_VARIANT & kShadingGouraud) != 0u) {
        color = shading.albedo * inDiffuse + inSpecular;
    } else {
        LightingTerms t =
            lightingTerms(shading.normal, inViewPosition, s.viewDirection, m.surfaceSpecular,
                          (SHADING_VARIANT & kShadingBlinnPhong) != 0u);
        color = shading.albedo * t.diffuse + t.specular;
    }
#ifdef TEXMAP_REFLECT
    color = withReflection(m, color, environmentReflection(m, s.viewDirection, shading.normal,
                                                           s.geometricNormal));
#endif
    // Alpha 1 marks a covered pixel (the background pass and the clear leave 0).
    outColor = vec4(finalColor(color), 1.0);
}
