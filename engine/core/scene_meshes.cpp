#include "scene_meshes.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <set>

#include "file_access.h"
#include "flat_soup.h"
#include "materials/gltf_material.h"

namespace texmap {

namespace {

namespace fs = std::filesystem;

uint64_t builtinTriangles(const std::string& type, int rings, int segments, int divisions) {
    if (type == "plane") return 2 * uint64_t(divisions) * uint64_t(divisions);
    if (type == "sphere") return uint64_t(segments) * (2 * uint64_t(rings) - 2);  // (makeUvSphere)
    return 12;
}

// A path the scene names, relative to the scene file's folder.
fs::path scenePath(const JsonReader& r, const std::string& file) {
    fs::path p(file);
    return p.is_relative() ? fs::path(r.file()).parent_path() / p : p;
}

// [u, v]: two finite numbers float32 can hold.
Result<glm::dvec2> readVec2(const JsonReader& r) {
    const nlohmann::json& v = r.json();
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        return r.error("expected [u, v], two numbers");
    glm::dvec2 out(v[0].get<double>(), v[1].get<double>());
    for (int i = 0; i < 2; ++i)
        if (std::string problem = float32Problem(out[i]); !problem.empty())
            return makeError(jsonError(r.file(), jsonIndexPath(r.path(), size_t(i)), problem));
    return out;
}

// An array of at most `limit` elements.
Status requireArrayOf(const JsonReader& r, size_t limit, const char* what) {
    TEXMAP_TRY(r.requireArray());
    if (r.size() > limit)
        return r.error("has " + std::to_string(r.size()) + " " + what + ", more than the " +
                       std::to_string(limit) + " the scene's triangle budget allows");
    return Ok{};
}

Result<std::vector<uint32_t>> readIndices(const JsonReader& r, size_t positions, size_t limit) {
    TEXMAP_TRY(requireArrayOf(r, limit, "indices"));
    std::vector<uint32_t> indices(r.size());
    for (size_t i = 0; i < r.size(); ++i) {
        const nlohmann::json& v = r.json()[i];
        const JsonReader at = r.element(i);
        if (!v.is_number_integer())
            return at.error(std::string("expected an integer index, got ") + v.type_name());
        const bool negative =
            v.is_number_integer() && !v.is_number_unsigned() && v.get<int64_t>() < 0;
        if (negative || v.get<uint64_t>() >= positions)
            return at.error("index " + v.dump() + " out of range (" + std::to_string(positions) +
                            " positions: 0 to " + std::to_string(positions - 1) + ")");
        indices[i] = uint32_t(v.get<uint64_t>());
    }
    if (indices.empty() || indices.size() % 3 != 0)
        return r.error("needs a positive multiple of 3 indices (three per triangle), got " +
                       std::to_string(indices.size()));
    return indices;
}

}  // namespace

std::vector<uint32_t> sharedVertexGroups(const std::vector<uint32_t>& indices, size_t vertices) {
    std::vector<uint32_t> parent(vertices);
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
        return v;
    };
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
        for (int k = 1; k < 3; ++k) parent[root(indices[t + size_t(k)])] = root(indices[t]);
    std::map<uint32_t, uint32_t> numbers;  // root -> group, in order of first appearance
    std::vector<uint32_t> groups;
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
        groups.push_back(
            numbers.try_emplace(root(indices[t]), uint32_t(numbers.size())).first->second);
    return groups;
}

Result<Mesh> parseTriangleMesh(const JsonReader& r, const std::string& name,
                               uint64_t maxTriangles) {
    TEXMAP_TRY(r.allowOnlyKeys({"positions", "uvs", "normals", "indices"}));
    const size_t limit = size_t(std::min<uint64_t>(3 * maxTriangles, uint64_t(1) << 30));
    Mesh mesh;
    mesh.name = name;
    if (!r.has("positions")) return r.errorAt("positions", "missing (an array of [x, y, z])");
    const JsonReader positions = r.child("positions");
    TEXMAP_TRY(requireArrayOf(positions, limit, "positions"));
    if (positions.size() < 3)
        return positions.error("needs at least 3 positions (one triangle), got " +
                               std::to_string(positions.size()));
    for (size_t i = 0; i < positions.size(); ++i) {
        TEXMAP_TRY_ASSIGN(glm::dvec3 p, positions.element(i).asVec3());
        mesh.positions.push_back(glm::vec3(p));
    }
    const size_t n = mesh.positions.size();
    auto sameCount = [&](const JsonReader& a, const char* key) -> Status {
        if (a.size() != n)
            return a.error("has " + std::to_string(a.size()) + " entries, " + key +
                           " needs one per position (" + std::to_string(n) + ")");
        return Ok{};
    };
    if (!r.has("uvs")) return r.errorAt("uvs", "missing (an array of [u, v], one per position)");
    const JsonReader uvs = r.child("uvs");
    TEXMAP_TRY(requireArrayOf(uvs, limit, "uvs"));
    TEXMAP_TRY(sameCount(uvs, "uvs"));
    for (size_t i = 0; i < n; ++i) {
        TEXMAP_TRY_ASSIGN(glm::dvec2 uv, readVec2(uvs.element(i)));
        mesh.uvs.push_back(glm::vec2(uv));
    }
    if (r.has("indices")) {
        TEXMAP_TRY_ASSIGN(mesh.indices, readIndices(r.child("indices"), n, limit));
    } else {
        if (n % 3 != 0)
            return r.errorAt("indices", "missing, and the " + std::to_string(n) +
                                            " positions are not a multiple of 3 (without "
                                            "indices, each three positions are a triangle)");
        mesh.indices.resize(n);
        std::iota(mesh.indices.begin(), mesh.indices.end(), 0u);
    }
    mesh.groups = sharedVertexGroups(mesh.indices, n);
    if (!r.has("normals")) {
        // Flat normals, as glTF's implicit ones (§3.7.2): each triangle its face normal.
        mesh.normals.assign(n, glm::vec3(0, 0, 1));
        Mesh flat = flatSoup(mesh);
        flat.name = name;
        return flat;
    }
    const JsonReader normals = r.child("normals");
    TEXMAP_TRY(requireArrayOf(normals, limit, "normals"));
    TEXMAP_TRY(sameCount(normals, "normals"));
    for (size_t i = 0; i < n; ++i) {
        TEXMAP_TRY_ASSIGN(glm::dvec3 v, normals.element(i).asVec3());
        const double length = glm::length(v);
        if (!(length > 0.0) || !std::isfinite(length))
            return normals.element(i).error("a normal must have a length (got [0, 0, 0])");
        mesh.normals.push_back(glm::vec3(v / length));
    }
    return mesh;
}

Status SceneMeshes::spend(const JsonReader& at, const char* key, uint64_t triangles) {
    triangles_ += triangles;
    if (triangles_ > kMaxSceneTriangles)
        return at.errorAt(key, "the scene's meshes would have " + std::to_string(triangles_) +
                                   " triangles, more than " + std::to_string(kMaxSceneTriangles) +
                                   " (fewer rings, segments, divisions or models)");
    return Ok{};
}

Result<ObjectMeshes> SceneMeshes::builtin(const JsonReader& owner, const JsonReader& r) {
    std::string type;
    int rings = 32, segments = 64, divisions = 1;
    if (r.json().is_string()) {
        TEXMAP_TRY_ASSIGN(type, owner.choice("mesh", {"plane", "cube", "sphere"}));
    } else {
        TEXMAP_TRY(r.allowOnlyKeys({"type", "rings", "segments", "divisions", "faceNormals"}));
        TEXMAP_TRY_ASSIGN(type, r.choice("type", {"plane", "cube", "sphere"}));
        TEXMAP_TRY_ASSIGN(rings, r.integer("rings", rings, 2, 4096));
        TEXMAP_TRY_ASSIGN(segments, r.integer("segments", segments, 3, 8192));
        TEXMAP_TRY_ASSIGN(divisions, r.integer("divisions", divisions, 1, 4096));
    }
    const std::string key = type == "sphere"
                                ? "sphere/" + std::to_string(rings) + "/" + std::to_string(segments)
                            : type == "plane" ? "plane/" + std::to_string(divisions)
                                              : type;
    auto& slot = builtins_[key];
    if (!slot) {
        TEXMAP_TRY(spend(owner, "mesh", builtinTriangles(type, rings, segments, divisions)));
        if (type == "plane") slot = std::make_shared<Mesh>(makePlane(divisions));
        if (type == "cube") slot = std::make_shared<Mesh>(makeCube());
        if (type == "sphere") slot = std::make_shared<Mesh>(makeUvSphere(rings, segments));
    }
    ObjectMeshes out;
    out.parts.push_back({"", slot});
    return out;
}

Result<std::shared_ptr<const GltfModel>> SceneMeshes::loadModel(const JsonReader& at,
                                                                const char* key,
                                                                const std::string& node) {
    std::string file;
    TEXMAP_TRY_ASSIGN(file, at.string(key));
    const fs::path path = scenePath(at, file);
    if (auto why = unreadableFileReason(path)) return at.errorAt(key, *why + ": " + path.string());
    auto& slot = models_[{path.lexically_normal().string(), node}];
    if (slot) return slot;
    GltfLoadOptions options;
    options.node = node;
    options.maxTriangles = size_t(kMaxSceneTriangles - std::min(triangles_, kMaxSceneTriangles));
    auto model = loadGltfModel(path.string(), options);
    // The loader's message names the model file and what is wrong in it.
    if (!model) return at.errorAt(key, model.error().message);
    std::set<const Mesh*> distinct;
    uint64_t triangles = 0;
    for (const GltfPrimitive& p : model->primitives)
        if (distinct.insert(p.mesh.get()).second) triangles += p.mesh->triangleCount();
    TEXMAP_TRY(spend(at, key, triangles));
    for (const std::string& note : model->notes)
        notes_.push_back(at.errorAt(key, path.string() + ": " + note).message);
    slot = std::make_shared<const GltfModel>(std::move(model).value());
    return slot;
}

Result<ObjectMeshes> SceneMeshes::gltf(const JsonReader& r) {
    TEXMAP_TRY(r.allowOnlyKeys({"gltf", "node", "faceNormals"}));
    std::string node;
    TEXMAP_TRY_ASSIGN(node, r.string("node", ""));
    if (r.has("node") && node.empty()) return r.errorAt("node", "must not be empty");
    ObjectMeshes out;
    TEXMAP_TRY_ASSIGN(out.model, loadModel(r, "gltf", node));
    for (const GltfPrimitive& p : out.model->primitives) {
        MeshPart part;
        part.name = "nodes[" + std::to_string(p.node) + "] meshes[" + std::to_string(p.meshIndex) +
                    "].primitives[" + std::to_string(p.primitiveIndex) + "]";
        part.mesh = p.mesh;
        part.local = p.model;
        part.modelMaterial = int(p.material);
        out.parts.push_back(std::move(part));
    }
    return out;
}

Result<ObjectMeshes> SceneMeshes::triangles(const JsonReader& r) {
    TEXMAP_TRY(r.allowOnlyKeys({"triangles", "faceNormals"}));
    const uint64_t left = kMaxSceneTriangles - std::min(triangles_, kMaxSceneTriangles);
    TEXMAP_TRY_ASSIGN(Mesh mesh,
                      parseTriangleMesh(r.child("triangles"), "triangles of " + r.path(), left));
    TEXMAP_TRY(spend(r, "triangles", mesh.triangleCount()));
    ObjectMeshes out;
    out.parts.push_back({"", std::make_shared<const Mesh>(std::move(mesh))});
    return out;
}

std::shared_ptr<const Mesh> SceneMeshes::flat(const std::shared_ptr<const Mesh>& mesh) {
    auto& slot = flats_[mesh.get()];
    if (!slot) slot = std::make_shared<const Mesh>(flatSoup(*mesh));
    return slot;
}

Result<ObjectMeshes> SceneMeshes::parse(const JsonReader& owner) {
    if (!owner.has("mesh"))
        return owner.errorAt("mesh",
                             "missing (plane | cube | sphere, or an object: {\"type\": ...}, "
                             "{\"gltf\": \"file\"} or {\"triangles\": {...}})");
    const JsonReader r = owner.child("mesh");
    if (r.json().is_string()) return builtin(owner, r);
    TEXMAP_TRY(r.requireObject());
    ObjectMeshes out;
    if (r.has("gltf")) {
        TEXMAP_TRY_ASSIGN(out, gltf(r));
    } else if (r.has("triangles")) {
        TEXMAP_TRY_ASSIGN(out, triangles(r));
    } else {
        TEXMAP_TRY_ASSIGN(out, builtin(owner, r));
    }
    bool faceNormals = false;
    TEXMAP_TRY_ASSIGN(faceNormals, r.boolean("faceNormals", false));
    if (!faceNormals) return out;
    std::set<const Mesh*> counted;
    for (MeshPart& part : out.parts) {
        if (!flats_.count(part.mesh.get()) && counted.insert(part.mesh.get()).second)
            TEXMAP_TRY(spend(r, "faceNormals", part.mesh->triangleCount()));
        part.mesh = flat(part.mesh);
    }
    return out;
}

size_t SceneMeshes::modelMaterial(Scene& scene, const GltfModel& model, size_t material) {
    auto [found, inserted] = materials_.try_emplace({&model, material}, scene.materials.size());
    if (!inserted) return found->second;
    const GltfMaterial& g = model.materials.at(material);
    const std::string name = fs::path(model.path).filename().string() + " " +
                             (g.isDefault ? std::string("default material")
                                          : "materials[" + std::to_string(g.index) + "]" +
                                                (g.name.empty() ? "" : " \"" + g.name + "\""));
    scene.materials.push_back(gltfMaterialDesc(model, material, name));
    return found->second;
}

Result<Camera> SceneMeshes::camera(const JsonReader& r) {
    TEXMAP_TRY(r.allowOnlyKeys({"gltf", "index"}));
    TEXMAP_TRY_ASSIGN(std::shared_ptr<const GltfModel> model, loadModel(r, "gltf", ""));
    int index = 0;
    TEXMAP_TRY_ASSIGN(index, r.integer("index", 0, 0, std::numeric_limits<int>::max()));
    if (size_t(index) >= model->cameras.size())
        return r.errorAt("index", "the model places " + std::to_string(model->cameras.size()) +
                                      " perspective cameras, so there is no camera " +
                                      std::to_string(index));
    const GltfCamera& g = model->cameras[size_t(index)];
    const Camera c = texmapCamera(g, std::numeric_limits<double>::infinity());
    const std::string which =
        "cameras[" + std::to_string(g.camera) + "] on nodes[" + std::to_string(g.node) + "]";
    if (!(c.fovYDegrees > 0.0 && c.fovYDegrees < 180.0) || !(c.nearPlane > 0.0) ||
        !(c.farPlane > c.nearPlane))
        return r.errorAt("gltf", which + ": needs 0 < yfov < pi and 0 < znear < zfar");
    const glm::dvec3 forward = c.target - c.position;
    for (const glm::dvec3& v : {c.position, c.target, c.up})
        for (int i = 0; i < 3; ++i)
            if (!std::isfinite(v[i]) || !float32Problem(v[i]).empty())
                return r.errorAt("gltf", which + ": its node's transform is out of float32 range");
    if (!(glm::length(glm::cross(forward, c.up)) > 1e-9 * glm::length(forward)))
        return r.errorAt("gltf", which + ": its node's transform is singular");
    return c;
}

}  // namespace texmap
