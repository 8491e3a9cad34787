#version 460
// Shade pass of the compute path: the hits of the band in one shade queue, shaded by the same
// material file the fragment pass includes (<texmap/material.glsl> resolves to
// shaders/materials/<kind>.glsl; MATERIAL_VARIANT is specialization constant 0), the same bump,
// lighting and reflection (SHADING_VARIANT, constant 1: Lambert or Blinn-Phong, per hit or
// Gouraud; the environment cube), written to the frame image with alpha 1 (a covered pixel).
// One pipeline per material kind and variant in use (S. Laine, T. Karras, T. Aila, "Megakernels
// Considered Harmful", HPG 2013). The materials of a queue share this pipeline and have no set 1 of their own (a material
// with textures has a queue alone: engine/gpu/features/ray_cast.h), so each hit's material comes
// from its record. Push constants: indices.y = the queue, indices.z = the band's first row.
#include "common/bindings.glsl"
#include "common/lighting.glsl"
#include "common/normal_tilt.glsl"
#include "common/ray_surface.glsl"
#include "common/wavefront.glsl"

layout(constant_id = 0) const uint MATERIAL_VARIANT = 0u;
// The options every kind has (core/surface_options.h): lighting model, Gouraud or Phong, bump.
layout(constant_id = 1) const uint SHADING_VARIANT = 0u;
layout(local_size_x = kShadeGroupSize) in;

#include <texmap/material.glsl>

#include "common/bump.glsl"
#ifdef TEXMAP_REFLECT
#include "common/reflection.glsl"
#endif

// Gouraud on this path: the lighting terms at the hit triangle's three corners, each from its own
// normal (normalised after the normal matrix) and view-space position, as surface.vert.glsl lights
// a vertex, blended by the hit's barycentric weights (which are the rasterizer's
// perspective-correct weights of the same point). A Gouraud material's sphere or plane is
// ray-cast as its triangles (engine/gpu/ray_geometry.cpp), so every Gouraud hit has a triangle.
LightingTerms gouraudTerms(HitRecord r, vec4 specular, bool blinnPhong) {
    RayInstance inst = rayInstances[r.ids.z];
    RayTriangle tri = rayTriangles[r.ids.w];
    RayTriangleShading sh = rayTriangleShading[r.ids.w];
    mat3 normalMatrix = mat3(inst.normalColumns[0].xyz, inst.normalColumns[1].xyz,
                             inst.normalColumns[2].xyz);
    vec3 p[3] = vec3[3](tri.p0.xyz, tri.p1.xyz, tri.p2.xyz);
    vec3 n[3] = vec3[3](sh.n0.xyz, sh.n1.xyz, sh.n2.xyz);
    float w[3] = float[3](1.0 - r.barycentric.x - r.barycentric.y, r.barycentric.x,
                          r.barycentric.y);
    LightingTerms sum = LightingTerms(vec3(0.0), vec3(0.0));
    for (int c = 0; c < 3; ++c) {
        vec3 view = (inst.objectToView * vec4(p[c], 1.0)).xyz;
        LightingTerms t = lightingTerms(normalize(normalMatrix * n[c]), view, normalize(-view),
                                        specular, blinnPhong);
        sum.diffuse += w[c] * t.diffuse;
        sum.specular += w[c] * t.specular;
    }
    return sum;
}

void main() {
    uint queue = object.indices.y;
    uint entry = gl_GlobalInvocationID.x;
    if (entry >= shadeQueueCounts[queue].dispatch.w) return;
    uint slot = shadeQueues[queue * rayFrame.sizes.w + entry];
    HitRecord r = hitRecords[slot];
    SurfacePoint s = surfacePointOf(r);
    uint bump = (SHADING_VARIANT >> kShadingBumpShift) & kShadingBumpMask;
    if (bump != kBumpNone) {  // the tangent frame only where a bump uses it
        BumpFrame f = bumpFrame(s.normal, r.tangent, s.geometricNormal);
        s.tangent = f.tangent;
        s.bitangent = f.bitangent;
    }
    MaterialParams m = materials[r.ids.y];
    ShadingSample shading = materialShade(m, s);
    // The bump changes the shading normal the material returned, and nothing else.
    if (bump != kBumpNone) {
        RayInstance inst = rayInstances[r.ids.z];
        shading.normal = bumpedNormal(m, s, shading.normal, r.tangent, bump,
                                      mat3(inst.normalColumns[0].xyz, inst.normalColumns[1].xyz,
                                           inst.normalColumns[2].xyz));
    }
    shading.normal = tiltedNormal(shading.normal);  // a sabotage only (common/normal_tilt.glsl)
    bool blinnPhong = (SHADING_VARIANT & kShadingBlinnPhong) != 0u;
    LightingTerms t = (SHADING_VARIANT & kShadingGouraud) != 0u
                          ? gouraudTerms(r, m.surfaceSpecular, blinnPhong)
                          : lightingTerms(shading.normal, r.viewPosition.xyz, s.viewDirection,
                                          m.surfaceSpecular, blinnPhong);
    vec3 color = shading.albedo * t.diffuse + t.specular;
#ifdef TEXMAP_REFLECT
    // The raster path's reflection (the environment cube along R from the bumped normal).
    color = withReflection(m, color, environmentReflection(m, s.viewDirection, shading.normal,
                                                           s.geometricNormal));
#endif
    imageStore(computeFrame, pixelOfSlot(slot, object.indices.z), vec4(color, 1.0));
}
