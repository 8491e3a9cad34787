// The environment cube made from the surroundings (environment.cube.source "surroundings", issue
// 10 (a)), as both renderers build it: each face is the scene rendered from the cube's centre
// with a 90-degree camera along the face's major axis, the reflecting objects left out and
// nothing reflecting (one bounce). The face's camera has forward f and up u of the spec's table
// ("Cube Map Face Selection and Transformations": texel (i, j) of face f looks along
// f + a r_c + b u_c with a = 2 (i + 0.5)/size - 1, b = 2 (j + 0.5)/size - 1); the camera's own
// right, f x u, is the table's -s_c axis, so cube texel (i, j) is the face image's pixel
// (size - 1 - i, j) (cube maps are mirrored against a camera's image).
#pragma once

#include <glm/glm.hpp>

#include "result.h"
#include "scene.h"

namespace texmap {

struct CubeFaceView {
    glm::dvec3 forward, up;
};
// +X, -X, +Y, -Y, +Z, -Z: (f, u) = (+x, +y), (-x, +y), (+y, -z), (-y, +z), (+z, +y), (-z, +y).
CubeFaceView cubeFaceView(int face);

// The cube's centre: environment.cube.center, or the centre of the world box of the objects named
// environment.cube.center (a glTF model's parts too), or by default of the first reflecting
// object.
Result<glm::dvec3> cubeCentre(const Scene& scene);

// The scene face `face` shows: the camera at the centre (near 1e-3), the reflecting objects left
// out.
Result<Scene> surroundingsScene(const Scene& scene, int face);

}  // namespace texmap
