#version 460
// Surface pass, fragment stage. The material is chosen per pipeline: <texmap/material.glsl> is
// resolved by the engine to shaders/materials/<kind>.glsl, and MATERIAL_VARIANT (specialization
// constant 0) picks a variant inside it.
#include "common/bindings.glsl"
#include "common/lighting.glsl"
#include "common/surface_point.glsl"

layout(constant_id = 0) const uint MATERIAL_VARIANT = 0u;

#include <texmap/material.glsl>

layout(location = 0) in vec3 inObjectPosition;
layout(location = 1) in vec3 inViewNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inViewPosition;

layout(location = 0) out vec4 outColor;

void main() {
    SurfacePoint s;
    s.objectPosition = inObjectPosition;
    s.dPdx = dFdx(inObjectPosition);
    s.dPdy = dFdy(inObjectPosition);
    s.uv = inUv;
    s.dUVdx = dFdx(inUv);
    s.dUVdy = dFdy(inUv);
    vec3 albedo = materialAlbedo(materials[object.indices.x], s);
    outColor = vec4(lambertShade(albedo, normalize(inViewNormal), inViewPosition), 1.0);
}
