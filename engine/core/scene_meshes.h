// How a scene object's "mesh" becomes geometry (README, "Scene files"):
// - a built-in mesh: "plane" | "cube" | "sphere", or {"type": ..., "rings", "segments",
//   "divisions"} (engine/core/mesh.h);
// - an inline triangle mesh: {"triangles": {"positions": [[x,y,z], ...], "uvs": [[u,v], ...],
//   "normals": [[x,y,z], ...] (optional), "indices": [i, ...] (optional: 0, 1, 2, ...)}}, checked
//   (counts, index range, finite float32 values) with errors naming the key path; without normals
//   every triangle gets its face normal (flatSoup);
// - a glTF 2.0 model: {"gltf": "file.gltf|.glb" (relative to the scene), "node": "name"
//   (optional: that node's subtree only)}: one part per drawn primitive, placed by its node's
//   world transform (engine/core/gltf_model.h);
// and on any of them "faceNormals": true replaces the mesh by its flat soup (flat_soup.h), which
// both renderers then draw.
// Meshes are shared where they are the same: built-in ones by their parameters, glTF models by
// (file, node), and a glTF mesh that several nodes draw once. All distinct meshes of a scene
// together have at most kMaxSceneTriangles triangles.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gltf_model.h"
#include "json_reader.h"
#include "mesh.h"
#include "result.h"
#include "scene.h"

namespace texmap {

// The largest sphere the built-in limits allow has 2^26 triangles and takes about 2 GB to build:
// a scene could exhaust memory before anything checks it. The example scenes use under 1% of the
// budget (2CylinderEngine: 121,496 triangles); 2^24 triangles take about 0.5 GB.
inline constexpr uint64_t kMaxSceneTriangles = uint64_t(1) << 24;

// One piece of an object's geometry: a built-in or inline mesh is one part, a glTF model one part
// per drawn primitive.
struct MeshPart {
    std::string name;  // "" for the only part; glTF: "nodes[n] meshes[m].primitives[p]"
    std::shared_ptr<const Mesh> mesh;
    glm::dmat4 local{1.0};   // part to object space: the glTF node's world transform
    int modelMaterial = -1;  // glTF: index into the model's GltfModel::materials
};

struct ObjectMeshes {
    std::vector<MeshPart> parts;
    std::shared_ptr<const GltfModel> model;  // glTF meshes only
};

class SceneMeshes {
  public:
    // `object` is the scene object; reads its "mesh".
    Result<ObjectMeshes> parse(const JsonReader& object);
    // The scene material of the model's material `material` (GltfModel::materials): appended to
    // scene.materials as a `gltf` material the first time it is asked for.
    size_t modelMaterial(Scene& scene, const GltfModel& model, size_t material);
    // "camera": {"gltf": "file", "index": i}: the i-th perspective camera the model's nodes place
    // (GltfModel::cameras, in node order), by gltf_model.h's texmapCamera; no far plane where the
    // glTF camera has none.
    Result<Camera> camera(const JsonReader& camera);
    // The loaded models' notes, each named by its scene key and model file (Scene::notes).
    const std::vector<std::string>& notes() const { return notes_; }

  private:
    Result<ObjectMeshes> builtin(const JsonReader& owner, const JsonReader& mesh);
    Result<ObjectMeshes> gltf(const JsonReader& mesh);
    Result<ObjectMeshes> triangles(const JsonReader& mesh);
    Result<std::shared_ptr<const GltfModel>> loadModel(const JsonReader& at, const char* key,
                                                       const std::string& node);
    Status spend(const JsonReader& at, const char* key, uint64_t triangles);
    std::shared_ptr<const Mesh> flat(const std::shared_ptr<const Mesh>& mesh);

    std::map<std::string, std::shared_ptr<const Mesh>> builtins_;
    std::map<std::pair<std::string, std::string>, std::shared_ptr<const GltfModel>> models_;
    std::map<const Mesh*, std::shared_ptr<const Mesh>> flats_;
    std::map<std::pair<const GltfModel*, size_t>, size_t> materials_;
    uint64_t triangles_ = 0;
    std::vector<std::string> notes_;
};

// The inline mesh of {"triangles": {...}} (`r` is the value of "triangles"), named `name`.
Result<Mesh> parseTriangleMesh(const JsonReader& r, const std::string& name,
                               uint64_t maxTriangles = kMaxSceneTriangles);

// Triangles that share a vertex index are in one group, numbered from 0 in order of first
// appearance (so a crease, where vertices are split, separates groups).
std::vector<uint32_t> sharedVertexGroups(const std::vector<uint32_t>& indices, size_t vertices);

}  // namespace texmap
