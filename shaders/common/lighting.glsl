// Lambert shading, no shadows:
//   colour = albedo * (ambient + sum_l max(0, n.L_l) E_l)
// directional: L = -direction, E = radiance; point: L = (x_l - x)/|x_l - x|, E = radiance/|x_l - x|^2.
#ifndef TEXMAP_LIGHTING_GLSL
#define TEXMAP_LIGHTING_GLSL

#include "bindings.glsl"

// All vectors in view space.
vec3 lambertShade(vec3 albedo, vec3 n, vec3 position) {
    vec3 irradiance = frame.ambient.rgb;
    for (uint i = 0u; i < frame.counts.x; ++i) {
        Light light = frame.lights[i];
        vec3 toLight = -light.vector.xyz;
        vec3 radiance = light.radiance.rgb;
        if (uint(light.vector.w) == kLightPoint) {
            vec3 d = light.vector.xyz - position;
            float r2 = dot(d, d);
            toLight = d * inversesqrt(r2);
            radiance /= r2;
        }
        irradiance += max(dot(n, toLight), 0.0) * radiance;
    }
    return albedo * irradiance;
}

#endif
