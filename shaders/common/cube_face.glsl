// Cube map faces (Vulkan spec, "Cube Map Face Selection and Transformations"): the table
//   layer  major axis  sc    tc    rc
//   0      +x          -rz   -ry   rx
//   1      -x          +rz   -ry   rx
//   2      +y          +rx   +rz   ry
//   3      -y          +rx   -rz   ry
//   4      +z          +rx   -ry   rz
//   5      -z          -rx   -ry   rz
// with s_face = 0.5 sc / |rc| + 0.5, t_face = 0.5 tc / |rc| + 0.5, inverted: the direction that
// looks up face coordinates (s, t) of a face. The CPU reference has its own (sampler.h cubeFace,
// environment_cube.h cubeTexelDirection).
#ifndef TEXMAP_CUBE_FACE_GLSL
#define TEXMAP_CUBE_FACE_GLSL

// a = 2 s - 1 = sc / |rc|, b = 2 t - 1 = tc / |rc|; the result has |rc| = 1 (not unit).
vec3 cubeFaceDirection(uint face, float a, float b) {
    if (face == 0u) return vec3(1.0, -b, -a);
    if (face == 1u) return vec3(-1.0, -b, a);
    if (face == 2u) return vec3(a, 1.0, b);
    if (face == 3u) return vec3(a, -1.0, -b);
    if (face == 4u) return vec3(a, -b, 1.0);
    return vec3(-a, -b, -1.0);
}

// The direction through the centre of texel (i, j) of a face `size` texels wide:
// s = (i + 0.5) / size, t = (j + 0.5) / size.
vec3 cubeTexelDirection(uint face, uvec2 texel, uint size) {
    vec2 st = (vec2(texel) + 0.5) / float(size);
    return cubeFaceDirection(face, 2.0 * st.x - 1.0, 2.0 * st.y - 1.0);
}

#endif
