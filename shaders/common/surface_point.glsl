// What a material sees of a surface point. Derivatives are inputs, computed by the caller
// (dFdx/dFdy in the fragment pass; passed explicitly by a compute pass), so the material
// functions use no fragment-only built-ins.
#ifndef TEXMAP_SURFACE_POINT_GLSL
#define TEXMAP_SURFACE_POINT_GLSL

struct SurfacePoint {
    vec3 objectPosition;  // solid textures are evaluated here
    vec3 dPdx;            // d objectPosition / d screen x (one pixel)
    vec3 dPdy;
    vec2 uv;
    vec2 dUVdx;
    vec2 dUVdy;
};

const float kPi = 3.14159265358979323846;

#endif
