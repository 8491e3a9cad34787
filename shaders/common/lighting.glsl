// Lambert shading, no shadows:
//   colour = albedo * (ambient + sum_l max(0, n.L_l) E_l)
// directional: L = -direction, E = radiance; point: L = (x_l - x)/|x_l - x|, E = radiance/|x_l - x|^2.
#ifndef TEXMAP_LIGHTING_GLSL
#define TEXMAP_LIGHTING_GLSL

#include "bindings.glsl"

// Lambert or Blinn-Phong (engine/core/surface_options.h has the formulas and the reference's
// twin is engine/reference/lighting.h):
//   diffuse  D = ambient + sum_l max(0, n.L_l) E_l
//   specular S = sum_l ks (s + 8)/8 max(0, n.h_l)^s max(0, n.L_l) E_l, h_l = normalize(L_l + v)
// (s + 8)/(8 pi) normalises the Blinn-Phong lobe so its cosine-weighted integral stays about ks
// whatever the shininess s; the pi is dropped as in texmap's diffuse term albedo * E cos. Colour
// = albedo * D + S. `specular` is MaterialParams.surfaceSpecular (rgb ks, w = s); `toEye` is
// unit, from the point towards the eye. All vectors in view space.
// Specialization constants 2 and 3: the scene's light count, and a mask with bit i set where
// light i is a point light, where the pipeline is built for one scene (the surface pipelines,
// features/surfaces.cpp), so that the loop below has a bound known at compile time and each
// iteration's kind is folded. Measured on lavapipe 22.3 (README, "Frames against glmark2"): the
// loop over the count read from the uniform buffer made the surface pass 1.8-2.4x slower than
// the same loop over a constant count, which lavapipe unrolls. LIGHT_COUNT's default (all bits
// set, never a count: a scene has at most kMaxLights) reads the count and the kinds from the
// frame's uniforms instead (the compute path's shading pass, built once for every scene).
layout(constant_id = 2) const uint LIGHT_COUNT = 0xFFFFFFFFu;
layout(constant_id = 3) const uint POINT_LIGHTS = 0u;

bool lightsAreConstants() { return LIGHT_COUNT != 0xFFFFFFFFu; }
uint lightCount() { return lightsAreConstants() ? LIGHT_COUNT : frame.counts.x; }
bool isPointLight(uint i) {
    return lightsAreConstants() ? ((POINT_LIGHTS >> i) & 1u) != 0u
                                : uint(frame.lights[i].vector.w) == kLightPoint;
}

struct LightingTerms {
    vec3 diffuse;
    vec3 specular;
};

LightingTerms lightingTerms(vec3 n, vec3 position, vec3 toEye, vec4 specular, bool blinnPhong) {
    LightingTerms t = LightingTerms(frame.ambient.rgb, vec3(0.0));
    float shininess = specular.w;
    float normalisation = (shininess + 8.0) * 0.125;
    for (uint i = 0u; i < lightCount(); ++i) {
        Light light = frame.lights[i];
        vec3 toLight = -light.vector.xyz;
        vec3 radiance = light.radiance.rgb;
        if (isPointLight(i)) {
            vec3 d = light.vector.xyz - position;
            float r2 = dot(d, d);
            toLight = d * inversesqrt(r2);
            radiance /= r2;
        }
        float cosine = max(dot(n, toLight), 0.0);
        t.diffuse += cosine * radiance;
        if (blinnPhong) {
            // L = -v exactly has no half vector (and n.L > 0 there means n.v < 0: a surface seen
            // from behind): no specular term, as in the reference, instead of normalize(0).
            vec3 h = toLight + toEye;
            float h2 = dot(h, h);
            float nh = h2 > 0.0 ? max(dot(n, h), 0.0) * inversesqrt(h2) : 0.0;
            float lobe = nh > 0.0 ? pow(nh, shininess) : 0.0;
            t.specular += specular.rgb * (normalisation * lobe * cosine) * radiance;
        }
    }
    return t;
}

#endif
