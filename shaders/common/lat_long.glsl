// Latitude-longitude coordinates of a direction (README, "Scene files", environment):
//   u = 1/2 + atan2(d.x, -d.z) / (2 pi),  v = acos(d.y / |d|) / pi.
#ifndef TEXMAP_LAT_LONG_GLSL
#define TEXMAP_LAT_LONG_GLSL

vec2 latLongCoordinates(vec3 direction) {
    const float pi = 3.14159265358979323846;
    vec3 d = normalize(direction);
    return vec2(0.5 + atan(d.x, -d.z) / (2.0 * pi), acos(clamp(d.y, -1.0, 1.0)) / pi);
}

#endif
