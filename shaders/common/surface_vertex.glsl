// The surface pass's per-vertex outputs, written by the vertex stage (surface.vert.glsl) or, for
// a displaced material, by the tessellation evaluation stage (surface.tese.glsl) from the
// refined vertex: object-space position for solid textures, view-space normal and position for
// lighting (camera-relative: see FrameUniforms).
#ifndef TEXMAP_SURFACE_VERTEX_GLSL
#define TEXMAP_SURFACE_VERTEX_GLSL

#include "drawn_material.glsl"
#include "lighting.glsl"

layout(location = 0) out vec3 outObjectPosition;
layout(location = 1) out vec3 outViewNormal;
#ifdef TEXMAP_DEFECT_UV_AFFINE
layout(location = 2) noperspective out vec2 outUv;  // sabotage (core/defects.h)
#else
layout(location = 2) out vec2 outUv;  // perspective-correct (the default interpolation)
#endif
layout(location = 3) out vec3 outViewPosition;
layout(location = 4) out vec4 outViewTangent;
layout(location = 5) out vec3 outDiffuse;   // Gouraud: the vertex's diffuse irradiance D
layout(location = 6) out vec3 outSpecular;  // Gouraud: the vertex's specular radiance S

// `shading` is SHADING_VARIANT (specialization constant 1).
void emitSurfaceVertex(vec3 position, vec3 normal, vec2 uv, vec4 tangent, uint shading) {
    vec4 view = object.modelView * vec4(position, 1.0);
    mat3 normalMatrix = mat3(object.normalColumns[0].xyz, object.normalColumns[1].xyz,
                             object.normalColumns[2].xyz);
    outObjectPosition = position;
    // Not normalised here: interpolated, then normalised once per fragment (as the reference).
    outViewNormal = normalMatrix * normal;
    outUv = uv;
    outViewPosition = view.xyz;
    // The tangent is a direction in the surface: it moves with modelView's linear part; a
    // mirroring transform (negative determinant) flips the frame's handedness.
    mat3 linear = mat3(object.modelView);
    outViewTangent = vec4(linear * tangent.xyz, determinant(linear) < 0.0 ? -tangent.w : tangent.w);
    outDiffuse = vec3(0.0);
    outSpecular = vec3(0.0);
    if ((shading & kShadingGouraud) != 0u) {
        // Gouraud: D and S at the vertex from its own normal and position, interpolated by the
        // rasterizer (perspective-correct, i.e. barycentric on the triangle, as the reference).
        LightingTerms t = lightingTerms(normalize(outViewNormal), view.xyz, normalize(-view.xyz),
                                        drawnMaterial.surfaceSpecular,
                                        (shading & kShadingBlinnPhong) != 0u);
        outDiffuse = t.diffuse;
        outSpecular = t.specular;
    }
    gl_Position = frame.projection * view;
}

#endif
