// Environment mapping (engine/core/surface_options.h has the formulas, which the CPU reference's
// engine/reference/environment_cube.h is written from too). Include only where the scene's
// environment cube exists (the TEXMAP_REFLECT and TEXMAP_SKYBOX variants): it declares its
// binding. The compute path's shade pass can call the same functions.
#ifndef TEXMAP_REFLECTION_GLSL
#define TEXMAP_REFLECTION_GLSL

#include "bindings.glsl"

layout(set = 0, binding = kBindingEnvironmentCube) uniform samplerCube environmentCube;

// R = reflect(-v, n) = 2 (n.v) n - v, all unit and in one space; a reflection below the surface
// (R.g < 0, g the geometric normal facing the viewer: grazing views, bumped normals) is mirrored
// above its plane, R - 2 (R.g) g.
vec3 reflectionDirection(vec3 viewDirection, vec3 normal, vec3 geometricNormal) {
    vec3 r = reflect(-viewDirection, normal);
    float below = dot(r, geometricNormal);
    return below < 0.0 ? r - 2.0 * below * geometricNormal : r;
}

// A view-space direction in world space: view x, y, z are the camera's right, up and -forward
// (FrameUniforms holds them scaled; the cube is indexed by world directions).
vec3 viewToWorldDirection(vec3 d) {
    return d.x * normalize(frame.cameraRight.xyz) + d.y * normalize(frame.cameraUp.xyz) -
           d.z * normalize(frame.cameraForward.xyz);
}

// The environment along a world direction at a LOD: E = intensity * cube(d).
vec3 environmentAlong(vec3 worldDirection, float lod) {
    return frame.environment.x * textureLod(environmentCube, worldDirection, lod).rgb;
}

// What the surface mirrors (view-space vectors): E(R) at LOD roughness * (levels - 1).
vec3 environmentReflection(MaterialParams m, vec3 viewDirection, vec3 normal,
                           vec3 geometricNormal) {
#ifdef TEXMAP_DEFECT_REFLECT_GEOMETRIC_NORMAL
    normal = geometricNormal;  // sabotage (core/defects.h): the bump and the smooth normal ignored
#endif
    vec3 r = viewToWorldDirection(reflectionDirection(viewDirection, normal, geometricNormal));
    float lod = m.surfaceReflect.y * float(textureQueryLevels(environmentCube) - 1);
    return environmentAlong(r, lod);
}

// colour = (1 - k) lit + k E, k the reflectance.
vec3 withReflection(MaterialParams m, vec3 lit, vec3 environment) {
    return mix(lit, environment, m.surfaceReflect.x);
}

#endif
