#include "environment_faces.h"

#include <algorithm>
#include <limits>

namespace texmap {

CubeFaceView cubeFaceView(int face) {
    switch (face) {
        case 0:
            return {{1, 0, 0}, {0, 1, 0}};
        case 1:
            return {{-1, 0, 0}, {0, 1, 0}};
        case 2:
            return {{0, 1, 0}, {0, 0, -1}};
        case 3:
            return {{0, -1, 0}, {0, 0, 1}};
        case 4:
            return {{0, 0, 1}, {0, 1, 0}};
        default:
            return {{0, 0, -1}, {0, 1, 0}};
    }
}

namespace {

bool reflects(const Scene& scene, const SceneObject& o) {
    return scene.materials[o.material].surface.reflectance > 0.0;
}

// The world box of an object's mesh (its vertices through the model matrix).
void extend(const SceneObject& o, glm::dvec3& lo, glm::dvec3& hi) {
    for (const glm::vec3& p : o.mesh->positions) {
        const glm::dvec3 w = glm::dvec3(o.model * glm::dvec4(glm::dvec3(p), 1.0));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
}

}  // namespace

Result<glm::dvec3> cubeCentre(const Scene& scene) {
    const EnvironmentCube& cube = scene.environment.cube;
    if (cube.centerObject.empty() && cube.center != glm::dvec3(0.0)) return cube.center;
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (const SceneObject& o : scene.objects) {
        const bool named =
            !cube.centerObject.empty() &&
            (o.name == cube.centerObject || o.name.rfind(cube.centerObject + " ", 0) == 0);
        if (named) extend(o, lo, hi);
    }
    if (!cube.centerObject.empty()) {
        if (!(lo.x <= hi.x))
            return makeError("environment.cube.center: no object is named \"" + cube.centerObject +
                             "\"");
        return 0.5 * (lo + hi);
    }
    for (const SceneObject& o : scene.objects)
        if (reflects(scene, o)) {
            extend(o, lo, hi);
            return 0.5 * (lo + hi);
        }
    return cube.center;
}

Result<Scene> surroundingsScene(const Scene& scene, int face) {
    TEXMAP_TRY_ASSIGN(const glm::dvec3 centre, cubeCentre(scene));
    Scene faces = scene;
    faces.objects.clear();
    for (const SceneObject& o : scene.objects)
        if (!reflects(scene, o)) faces.objects.push_back(o);
    const CubeFaceView view = cubeFaceView(face);
    faces.camera = Camera{};
    faces.camera.position = centre;
    faces.camera.target = centre + view.forward;
    faces.camera.up = view.up;
    faces.camera.fovYDegrees = 90.0;
    faces.camera.nearPlane = 1e-3;
    return faces;
}

}  // namespace texmap
