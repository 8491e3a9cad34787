// Scene meshes (engine/core/scene_meshes.h): inline triangles with their checks, glTF models
// expanded into objects with their materials and node transforms, glTF cameras, face normals.
#include "core/scene_meshes.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <set>
#include <string>

#include "core/flat_soup.h"
#include "core/gltf_model.h"
#include "core/scene.h"

namespace texmap {
namespace {

const std::string kModels = std::string(TEXMAP_SOURCE_DIR) + "/assets/models/";
const std::string kBox = kModels + "BoxTextured-glTF/BoxTextured.gltf";
const std::string kEngine = kModels + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";

const char* kStripes = R"({"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]]})";

// A scene with one object whose "mesh" is `mesh` and whose "material" is `material` (omitted
// when empty).
Result<Scene> sceneWith(const std::string& mesh, const std::string& material = kStripes,
                        const std::string& extra = "") {
    const std::string text = R"({"camera": {"position": [0, 1, 5]}, "objects": [{"mesh": )" + mesh +
                             (material.empty() ? "" : ", \"material\": " + material) + extra +
                             "}]}";
    return parseScene(text, "/scenes/s.json");
}

std::string errorOf(const Result<Scene>& r) {
    return r ? std::string("(no error)") : r.error().message;
}

TEST(SceneTriangles, PositionsUvsNormalsAndIndices) {
    auto scene = sceneWith(R"({"triangles": {
        "positions": [[0,0,0], [1,0,0], [0,1,0], [1,1,0]],
        "uvs": [[0,0], [3,0], [0,-2], [3,-2]],
        "normals": [[0,0,2], [0,0,1], [0,0,1], [0,0,1]],
        "indices": [0, 1, 2, 2, 1, 3]}})");
    ASSERT_TRUE(scene) << scene.error().message;
    ASSERT_EQ(scene->objects.size(), 1u);
    const Mesh& m = *scene->objects[0].mesh;
    EXPECT_EQ(m.name, "triangles of objects[0].mesh");
    EXPECT_EQ(m.positions[3], glm::vec3(1, 1, 0));
    EXPECT_EQ(m.uvs[1], glm::vec2(3, 0));  // taken as written, beyond [0, 1] too
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1)) << "normalised";
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
    EXPECT_EQ(m.groups, (std::vector<uint32_t>{0, 0})) << "they share vertices 1 and 2";
}

TEST(SceneTriangles, FlatNormalsWhenOmittedAndIndicesOptional) {
    auto scene = sceneWith(R"({"triangles": {
        "positions": [[0,0,0], [1,0,0], [0,1,0], [0,0,0], [0,0,1], [1,0,0]],
        "uvs": [[0,0], [1,0], [0,1], [0,0], [1,1], [1,0]]}})");
    ASSERT_TRUE(scene) << scene.error().message;
    const Mesh& m = *scene->objects[0].mesh;
    ASSERT_EQ(m.triangleCount(), 2u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[size_t(k)], glm::vec3(0, 0, 1));
    for (int k = 3; k < 6; ++k) EXPECT_EQ(m.normals[size_t(k)], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.groups, (std::vector<uint32_t>{0, 1}));
}

TEST(SceneTriangles, ErrorsNameTheKeyPath) {
    const std::string base = R"("positions": [[0,0,0], [1,0,0], [0,1,0], [1,1,0]],
                                "uvs": [[0,0], [1,0], [0,1], [1,1]])";
    const std::pair<std::string, std::string> cases[] = {
        {base + R"(, "indices": [0, 1, 2, 0, 1, 7])",
         "objects[0].mesh.triangles.indices[5]: index 7 out of range (4 positions: 0 to 3)"},
        {base + R"(, "indices": [0, 1, -1])",
         "objects[0].mesh.triangles.indices[2]: index -1 out of range"},
        {base + R"(, "indices": [0, 1, 2.5])",
         "objects[0].mesh.triangles.indices[2]: expected an integer index, got number"},
        {base + R"(, "indices": [0, 1, 2, 3])",
         "objects[0].mesh.triangles.indices: needs a positive multiple of 3 indices"},
        {base + R"(, "indices": [])",
         "objects[0].mesh.triangles.indices: needs a positive multiple of 3 indices"},
        {base,
         "objects[0].mesh.triangles.indices: missing, and the 4 positions are not a multiple of 3"},
        {R"("positions": [[0,0,0], [1,0,0], [0,1,0]], "uvs": [[0,0], [1,0]])",
         "objects[0].mesh.triangles.uvs: has 2 entries, uvs needs one per position (3)"},
        {R"("positions": [[0,0,0], [1,0,0], [0,1,0]], "uvs": [[0,0], [1,0], [0,1]],
            "normals": [[0,0,1], [0,0,1]])",
         "objects[0].mesh.triangles.normals: has 2 entries, normals needs one per position (3)"},
        {R"("positions": [[0,0,0], [1,0,0], [0,1,0]], "uvs": [[0,0], [1,0], [0,1]],
            "normals": [[0,0,1], [0,0,0], [0,0,1]])",
         "objects[0].mesh.triangles.normals[1]: a normal must have a length"},
        {R"("positions": [[0,0,0], [1,0,1e39], [0,1,0]], "uvs": [[0,0], [1,0], [0,1]])",
         "objects[0].mesh.triangles.positions[1][2]: number out of range for float32"},
        {R"("positions": [[0,0,0], [1,0,0], [0,1,0]], "uvs": [[0,0], [1,-1e39], [0,1]])",
         "objects[0].mesh.triangles.uvs[1][1]: number out of range for float32"},
        {R"("positions": [[0,0,0], [1,0], [0,1,0]], "uvs": [[0,0], [1,0], [0,1]])",
         "objects[0].mesh.triangles.positions[1]: expected an array of 3 numbers"},
        {R"("positions": [[0,0,0], [1,0,0], [0,1,0]], "uvs": [[0,0], [1,"a"], [0,1]])",
         "objects[0].mesh.triangles.uvs[1]: expected [u, v], two numbers"},
        {R"("positions": [[0,0,0], [1,0,0]], "uvs": [[0,0], [1,0]])",
         "objects[0].mesh.triangles.positions: needs at least 3 positions"},
        {R"("positions": [[0,0,0], [1,0,0], [0,1,0]])", "objects[0].mesh.triangles.uvs: missing"},
        {R"("positions": [[0,0,0], [1,0,0], [0,1,0]], "uvs": [[0,0], [1,0], [0,1]], "colors": 1)",
         "objects[0].mesh.triangles.colors: unknown key"},
    };
    for (const auto& [body, message] : cases) {
        const std::string error = errorOf(sceneWith(R"({"triangles": {)" + body + "}}"));
        EXPECT_NE(error.find("/scenes/s.json: " + message), std::string::npos)
            << body << "\n  gave: " << error;
    }
}

TEST(SceneMeshes, FaceNormalsMakeTheFlatSoupOfAnyMesh) {
    auto scene = sceneWith(R"({"type": "sphere", "rings": 6, "segments": 8, "faceNormals": true})");
    ASSERT_TRUE(scene) << scene.error().message;
    const Mesh expected = flatSoup(makeUvSphere(6, 8));
    const Mesh& m = *scene->objects[0].mesh;
    EXPECT_EQ(m.name, expected.name);
    EXPECT_EQ(m.positions, expected.positions);
    EXPECT_EQ(m.normals, expected.normals);
    EXPECT_EQ(m.groups, expected.groups);
    auto box = sceneWith(R"({"gltf": ")" + kBox + R"(", "faceNormals": true})", "");
    ASSERT_TRUE(box) << box.error().message;
    EXPECT_EQ(box->objects[0].mesh->positions.size(), 36u);  // 12 triangles, nothing shared
    EXPECT_NE(errorOf(sceneWith(R"({"type": "cube", "faceNormals": 1})"))
                  .find("objects[0].mesh.faceNormals: expected true or false"),
              std::string::npos);
}

TEST(SceneGltf, BoxTexturedTakesItsMaterialAndNodeTransform) {
    for (const std::string& material : {std::string(""), std::string("\"model\"")}) {
        auto scene = sceneWith(R"({"gltf": ")" + kBox + R"("})", material,
                               R"(, "transform": {"translate": [1, 2, 3]})");
        ASSERT_TRUE(scene) << scene.error().message;
        ASSERT_EQ(scene->objects.size(), 1u);
        const SceneObject& o = scene->objects[0];
        EXPECT_EQ(o.name, "object0 nodes[1] meshes[0].primitives[0]");
        // The file's node 0 turns y to -z and z to y (a column-major matrix), node 1 draws.
        glm::dmat4 node(1.0);
        node[1] = glm::dvec4(0, 0, -1, 0);
        node[2] = glm::dvec4(0, 1, 0, 0);
        EXPECT_EQ(o.model, glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) * node);
        const MaterialDesc& m = scene->materials.at(o.material);
        EXPECT_EQ(m.kind, "gltf");
        EXPECT_EQ(m.name, "BoxTextured.gltf materials[0] \"Texture\"");
        EXPECT_EQ(m.vector("baseColorFactor"), glm::dvec3(1.0));
        EXPECT_EQ(m.option("baseColorTexture"), "true");
        // Its sampler: magFilter LINEAR, minFilter NEAREST_MIPMAP_LINEAR, wrapS
        // MIRRORED_REPEAT, wrapT CLAMP_TO_EDGE.
        EXPECT_EQ(m.option("filter"), "trilinear");
        EXPECT_EQ(m.option("mipmaps"), "true");
        EXPECT_EQ(m.option("wrapU"), "mirror");
        EXPECT_EQ(m.option("wrapV"), "clamp");
        ASSERT_TRUE(m.images.count("baseColor"));
        EXPECT_EQ(m.images.at("baseColor")->width, 211);  // CesiumLogoFlat.png is 211x211 RGB
        EXPECT_EQ(m.images.at("baseColor")->format, TexelFormat::Rgba8Srgb);
        EXPECT_EQ(m.option("normalTexture"), "false");
        // What the material declares: the model's image, sampled with that sampler.
        const MaterialNeeds needs = findMaterialKind("gltf")->needs(*scene, o.material);
        ASSERT_EQ(needs.textures.size(), 1u);
        EXPECT_EQ(needs.textures[0].sampler.wrap[0], TextureWrap::Mirror);
        EXPECT_EQ(needs.textures[0].sampler.wrap[1], TextureWrap::Clamp);
        auto texels = needs.textures[0].texels();
        ASSERT_TRUE(texels) << texels.error().message;
        EXPECT_EQ(texels->texels, m.images.at("baseColor")->texels);
    }
}

TEST(SceneGltf, ASceneMaterialReplacesTheModels) {
    auto scene = sceneWith(R"({"gltf": ")" + kBox + R"("})");
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_EQ(scene->materials.at(scene->objects[0].material).kind, "stripes");
    EXPECT_EQ(scene->materials.size(), 1u) << "the model's material is not added";
}

TEST(SceneGltf, EngineExpandsIntoItsPrimitivesSharingMeshesAndMaterials) {
    const std::string text = R"({"camera": {"gltf": ")" + kEngine + R"("},
        "objects": [{"name": "a", "mesh": {"gltf": ")" +
                             kEngine + R"("}},
                    {"name": "b", "mesh": {"gltf": ")" +
                             kEngine + R"("},
                     "transform": {"translate": [500, 0, 0]}}]})";
    auto scene = parseScene(text, "/scenes/engine.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto model = loadGltfModel(kEngine);
    ASSERT_TRUE(model) << model.error().message;
    const size_t n = model->primitives.size();  // 115
    ASSERT_EQ(scene->objects.size(), 2 * n);
    std::set<size_t> materials;
    std::set<const Mesh*> meshes;
    for (size_t i = 0; i < n; ++i) {
        const SceneObject &a = scene->objects[i], &b = scene->objects[n + i];
        EXPECT_EQ(a.mesh.get(), model->primitives[i].mesh.get() ? a.mesh.get() : nullptr);
        EXPECT_EQ(a.mesh, b.mesh) << "one model load for both objects";
        EXPECT_EQ(a.material, b.material);
        EXPECT_EQ(a.model, model->primitives[i].model);
        EXPECT_EQ(b.model, glm::translate(glm::dmat4(1.0), glm::dvec3(500, 0, 0)) *
                               model->primitives[i].model);
        materials.insert(a.material);
        meshes.insert(a.mesh.get());
        EXPECT_EQ(scene->materials[a.material].kind, "gltf");
        EXPECT_EQ(scene->materials[a.material].option("baseColorTexture"), "false");
    }
    EXPECT_EQ(scene->materials.size(), materials.size()) << "each used glTF material once";
    EXPECT_EQ(materials.size(), model->materials.size());
    // The camera is the model's (cameras[0] on nodes[81]), with its far plane of 1e6.
    const Camera expected = texmapCamera(model->cameras[0]);
    EXPECT_EQ(scene->camera.position, expected.position);
    EXPECT_EQ(scene->camera.target, expected.target);
    EXPECT_EQ(scene->camera.up, expected.up);
    EXPECT_DOUBLE_EQ(scene->camera.fovYDegrees, glm::degrees(0.3143463730812073));
    EXPECT_DOUBLE_EQ(scene->camera.nearPlane, 0.04999999701976776);
    EXPECT_EQ(scene->camera.farPlane, 1e6);
}

TEST(SceneGltf, NodeSelectsASubtree) {
    // ClearCoatTest's node 3 "R0_SimpleCoatTest" groups nodes 0, 1 and 2, one sphere each.
    const std::string model = kModels + "ClearCoat-glTF/ClearCoatTest.gltf";
    GltfLoadOptions options;
    options.node = "R0_SimpleCoatTest";
    auto part = loadGltfModel(model, options);
    ASSERT_TRUE(part) << part.error().message;
    auto whole = loadGltfModel(model);
    ASSERT_TRUE(whole) << whole.error().message;
    auto scene = sceneWith(R"({"gltf": ")" + model + R"(", "node": "R0_SimpleCoatTest"})", "");
    ASSERT_TRUE(scene) << scene.error().message;
    ASSERT_EQ(scene->objects.size(), part->primitives.size());
    EXPECT_LT(scene->objects.size(), whole->primitives.size());
    for (size_t i = 0; i < part->primitives.size(); ++i)
        EXPECT_EQ(scene->objects[i].model, part->primitives[i].model);
    EXPECT_NE(errorOf(sceneWith(R"({"gltf": ")" + model + R"(", "node": ""})", ""))
                  .find("objects[0].mesh.node: must not be empty"),
              std::string::npos);
}

// The model's notes reach the scene, named by the scene key and the model (the commands print
// them): Cameras.gltf has no TEXCOORD_0.
TEST(SceneGltf, TheModelsNotesReachTheScene) {
    const std::string model = kModels + "cameras/Cameras.gltf";
    auto scene = sceneWith(R"({"gltf": ")" + model + R"("})");
    ASSERT_TRUE(scene) << scene.error().message;
    bool noted = false;
    for (const std::string& note : scene->notes)
        noted |= note.rfind("/scenes/s.json: objects[0].mesh.gltf: " + model + ": ", 0) == 0 &&
                 note.find("have no TEXCOORD_0") != std::string::npos;
    EXPECT_TRUE(noted) << scene->notes.size() << " notes";
}

TEST(SceneGltf, ErrorsNameTheSceneKeyAndTheModel) {
    EXPECT_NE(errorOf(sceneWith(R"({"gltf": "missing.glb"})", ""))
                  .find("/scenes/s.json: objects[0].mesh.gltf: file not found: "
                        "/scenes/missing.glb"),
              std::string::npos);
    const std::string broken = std::string(TEXMAP_SOURCE_DIR) +
                               "/tests/data/gltf-broken/IndexOutOfRange/IndexOutOfRange.gltf";
    EXPECT_NE(errorOf(sceneWith(R"({"gltf": ")" + broken + R"("})", ""))
                  .find("/scenes/s.json: objects[0].mesh.gltf: " + broken +
                        ": meshes[0] (\"Mesh\").primitives[0].indices"),
              std::string::npos);
    EXPECT_NE(errorOf(sceneWith(R"({"gltf": ")" + kBox + R"(", "node": "nope"})", "")),
              "(no error)");
    EXPECT_NE(errorOf(sceneWith(R"({"gltf": ")" + kBox + R"(", "rings": 3})", ""))
                  .find("objects[0].mesh.rings: unknown key"),
              std::string::npos);
    // "model" names a glTF mesh's own materials only.
    EXPECT_NE(errorOf(sceneWith("\"cube\"", "\"model\""))
                  .find("objects[0].material: no material named \"model\" in \"materials\" "
                        "(\"model\" means a glTF mesh's own materials"),
              std::string::npos);
    EXPECT_NE(errorOf(sceneWith("\"cube\"", "")).find("objects[0].material: missing"),
              std::string::npos);
    // The kind is not written in scenes.
    EXPECT_NE(errorOf(sceneWith("\"cube\"", R"({"kind": "gltf"})"))
                  .find("objects[0].material.kind: \"gltf\" materials come from a model"),
              std::string::npos);
}

TEST(SceneGltf, CameraIndexAndModelsWithoutCameras) {
    const std::string cameras = kModels + "cameras/Cameras.gltf";
    auto scene = parseScene(R"({"camera": {"gltf": ")" + cameras + R"(", "index": 0},
                                "objects": []})",
                            "/scenes/c.json");
    ASSERT_TRUE(scene) << scene.error().message;
    // nodes[1]: translation (0.5, 0.5, 3), yfov 0.7, znear 0.01, zfar 100; looks along -z.
    EXPECT_EQ(scene->camera.position, glm::dvec3(0.5, 0.5, 3.0));
    EXPECT_EQ(scene->camera.target, glm::dvec3(0.5, 0.5, 2.0));
    EXPECT_DOUBLE_EQ(scene->camera.fovYDegrees, glm::degrees(0.7));
    EXPECT_DOUBLE_EQ(scene->camera.farPlane, 100.0);
    // The orthographic cameras[1] is not listed, so index 1 does not exist.
    auto second = parseScene(R"({"camera": {"gltf": ")" + cameras + R"(", "index": 1},
                                 "objects": []})",
                             "/scenes/c.json");
    EXPECT_NE(errorOf(second).find("/scenes/c.json: camera.index: the model places 1 "
                                   "perspective cameras, so there is no camera 1"),
              std::string::npos)
        << errorOf(second);
    auto none =
        parseScene(R"({"camera": {"gltf": ")" + kBox + R"("}, "objects": []})", "/scenes/c.json");
    EXPECT_NE(errorOf(none).find("camera.index: the model places 0 perspective cameras"),
              std::string::npos);
    auto extra = parseScene(R"({"camera": {"gltf": ")" + kBox + R"(", "fov": 3}, "objects": []})",
                            "/scenes/c.json");
    EXPECT_NE(errorOf(extra).find("camera.fov: unknown key"), std::string::npos);
}

TEST(SharedVertexGroups, TrianglesThatShareAVertexAreOneGroup) {
    EXPECT_EQ(sharedVertexGroups({0, 1, 2, 3, 4, 5, 2, 6, 7, 8, 9, 10}, 11),
              (std::vector<uint32_t>{0, 1, 0, 2}));
    EXPECT_EQ(sharedVertexGroups({0, 1, 2, 3, 4, 5, 5, 6, 0}, 7), (std::vector<uint32_t>{0, 0, 0}));
}

}  // namespace
}  // namespace texmap
