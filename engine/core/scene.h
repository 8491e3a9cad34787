// A scene read from JSON (format documented in README.md, "Scene files").
#pragma once

#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "features.h"
#include "material_kind.h"
#include "mesh.h"
#include "result.h"

namespace texmap {

// Pinhole camera. Image row 0 is at the top; pixel (x, y) has its centre at (x + 0.5, y + 0.5).
struct Camera {
    glm::dvec3 position{0.0, 0.0, 5.0};
    glm::dvec3 target{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fovYDegrees = 45.0;  // vertical field of view
    // The view-space depth range that is drawn. Without "far" in the scene the far plane is at
    // infinity (reversed-Z depth keeps the precision); a given far must be > near.
    double nearPlane = 0.05;
    double farPlane = std::numeric_limits<double>::infinity();
};

enum class LightKind { Directional, Point };

struct Light {
    LightKind kind = LightKind::Directional;
    glm::dvec3 vector{0.0, -1.0, 0.0};  // direction travelled (directional) or position (point)
    glm::dvec3 radiance{1.0};           // colour * intensity, linear RGB
};

// How the environment cube map is made (a preprocessing pass), for scenes whose materials
// reflect (sceneReflects): "panorama": from the latitude-longitude image by a compute pass (the
// texel centres' directions looked up in the panorama); "surroundings": the scene rendered from
// `center` onto the six faces, the reflecting objects left out.
enum class CubeSource { Panorama, Surroundings };
struct EnvironmentCube {
    int size = 256;  // texels per face edge, a power of two in [1, 4096]; full mip chain
    CubeSource source = CubeSource::Panorama;
    glm::dvec3 center{0.0};    // surroundings: the faces' camera position
    std::string centerObject;  // surroundings: else the centre of this object's box
};

struct Environment {
    glm::dvec3 color{0.0};  // background, linear RGB
    std::string image;      // latitude-longitude image (resolved path), empty for none
    double intensity = 1.0;
    EnvironmentCube cube;  // used only when the scene reflects
};

struct SceneObject {
    std::string name;
    std::shared_ptr<const Mesh> mesh;
    glm::dmat4 model{1.0};  // object to world
    size_t material = 0;    // index into Scene::materials
};

struct Scene {
    std::string path;  // the file it came from
    std::string name;  // file stem, used for out/<name>.png
    Camera camera;
    std::vector<SceneObject> objects;
    std::vector<MaterialDesc> materials;
    std::vector<Light> lights;
    glm::dvec3 ambient{0.0};
    Environment environment;
    uint64_t noiseSeed = 0;  // seed of the noise tables (engine/core/noise_tables.h)
    // What was read but is worth a word: the glTF models' notes (gltf_model.h), each as
    // "scene: key: model: note". The commands print them (docs/input-rules.md).
    std::vector<std::string> notes;
};

// Reads and validates a scene. `overrides` are "key.path=value" strings applied to the JSON
// before validation (value parsed as JSON, else taken as a string), e.g.
// "objects.0.material.blend=hard".
Result<Scene> loadScene(const std::string& path, const std::vector<std::string>& overrides = {});
Result<Scene> parseScene(const std::string& text, const std::string& path,
                         const std::vector<std::string>& overrides = {});

// Whether an object's material has reflectance > 0: only then is the environment cube built
// (and the skybox draws the background from it).
bool sceneReflects(const Scene& scene);

// deriveNeeds / deriveFeatures (what a scene uses) are in features.h.

}  // namespace texmap
