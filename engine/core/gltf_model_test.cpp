#include "core/gltf_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "reference/sampler.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kModels = std::string(TEXMAP_SOURCE_DIR) + "/assets/models/";
const std::string kBroken = std::string(TEXMAP_SOURCE_DIR) + "/tests/data/gltf-broken/";

std::vector<uint8_t> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t b = uint32_t(bytes[i]) << 16 |
                           (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
        out += chars[(b >> 18) & 63];
        out += chars[(b >> 12) & 63];
        out += i + 1 < bytes.size() ? chars[(b >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? chars[b & 63] : '=';
    }
    return out;
}

// A binary buffer assembled for a hand-written glTF; add() returns the byte offset.
struct Bin {
    std::vector<uint8_t> bytes;
    template <typename T>
    size_t add(std::initializer_list<T> values) {
        return add(std::vector<T>(values));
    }
    // Each call starts on a 4-byte boundary (glTF 2.0 §3.6.2, data alignment).
    template <typename T>
    size_t add(const std::vector<T>& values) {
        while (bytes.size() % 4) bytes.push_back(0);
        const size_t offset = bytes.size();
        for (T v : values) {
            uint8_t raw[sizeof(T)];
            std::memcpy(raw, &v, sizeof(T));
            bytes.insert(bytes.end(), raw, raw + sizeof(T));
        }
        return offset;
    }
    json buffer() const {
        return {{"byteLength", bytes.size()},
                {"uri", "data:application/octet-stream;base64," + base64(bytes)}};
    }
};

Result<GltfModel> parse(const json& doc, const GltfLoadOptions& options = {}) {
    const std::string text = doc.dump();
    return parseGltfModel(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()),
                          "inline.gltf", options);
}

::testing::AssertionResult failsWith(const Result<GltfModel>& r, const std::string& part) {
    if (r.ok()) return ::testing::AssertionFailure() << "loaded, expected an error with " << part;
    if (r.error().message.find(part) == std::string::npos)
        return ::testing::AssertionFailure()
               << "error \"" << r.error().message << "\" does not contain \"" << part << "\"";
    return ::testing::AssertionSuccess();
}

bool hasNote(const GltfModel& m, const std::string& part) {
    for (const std::string& n : m.notes)
        if (n.find(part) != std::string::npos) return true;
    return false;
}

void expectMatrixNear(const glm::dmat4& a, const glm::dmat4& b, double tol = 1e-12) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(a[c][r], b[c][r], tol) << "column " << c << " row " << r;
}

// ---------------------------------------------------------------------------------------------
// Valid models: counts read from each file's accessors.

TEST(GltfModel, BoxTexturedInAllThreeForms) {
    // accessors: indices count 36 (12 triangles), POSITION/NORMAL/TEXCOORD_0 count 24; one image,
    // CesiumLogoFlat.png, 211x211; sampler magFilter LINEAR, minFilter NEAREST_MIPMAP_LINEAR.
    struct Case {
        std::string path, wrapS, wrapT;
    };
    for (const Case& c : {Case{"BoxTextured-glTF-Embedded/BoxTextured.gltf", "repeat", "repeat"},
                          Case{"BoxTextured-glTF/BoxTextured.gltf", "mirror", "clamp"},
                          Case{"BoxTextured-glTF-Binary/BoxTextured.glb", "repeat", "repeat"}}) {
        SCOPED_TRACE(c.path);
        auto r = loadGltfModel(kModels + c.path);
        ASSERT_TRUE(r.ok()) << r.error().message;
        ASSERT_EQ(r->primitives.size(), 1u);
        const GltfPrimitive& p = r->primitives[0];
        EXPECT_EQ(p.mesh->positions.size(), 24u);
        EXPECT_EQ(p.mesh->triangleCount(), 12u);
        EXPECT_EQ(p.mesh->normals.size(), 24u);
        EXPECT_EQ(p.mesh->uvs.size(), 24u);
        EXPECT_TRUE(p.mesh->tangents.empty());
        EXPECT_EQ(p.mesh->groups.size(), 12u);
        EXPECT_FALSE(p.normalsComputed);
        EXPECT_FALSE(p.uvsMissing);
        EXPECT_EQ(p.degenerateTriangles, 0u);
        // nodes[0].matrix, column-major [1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1]: +y -> -z, +z -> +y.
        glm::dmat4 expected(1.0);
        expected[1] = glm::dvec4(0, 0, -1, 0);
        expected[2] = glm::dvec4(0, 1, 0, 0);
        expectMatrixNear(p.model, expected);
        ASSERT_EQ(r->materials.size(), 1u);
        const GltfMaterial& m = r->materials[p.material];
        ASSERT_TRUE(m.baseColorTexture);
        EXPECT_EQ(m.baseColorTexture->image.width, 211);
        EXPECT_EQ(m.baseColorTexture->image.height, 211);
        EXPECT_EQ(m.baseColorTexture->image.format, TexelFormat::Rgba8Srgb);
        EXPECT_EQ(m.baseColorTexture->image.texels.size(), 211u * 211 * 4);
        const GltfSampler& s = m.baseColorTexture->sampler;
        EXPECT_EQ(s.wrapS, c.wrapS);
        EXPECT_EQ(s.wrapT, c.wrapT);
        EXPECT_EQ(s.magFilter, "bilinear");
        EXPECT_EQ(s.minFilter, "trilinear");  // NEAREST_MIPMAP_LINEAR: approximated
        EXPECT_TRUE(s.mipmaps);
        EXPECT_FALSE(s.exact);
        EXPECT_EQ(s.gltfMinFilter, 9986);
        EXPECT_EQ(m.baseColorFactor, glm::dvec4(1.0));
        EXPECT_FALSE(m.normalTexture);
        // The three forms hold the same mesh: TEXCOORD_0 max is (6, 1) in the file.
        float maxU = 0;
        for (const glm::vec2& uv : p.mesh->uvs) maxU = std::max(maxU, uv.x);
        EXPECT_FLOAT_EQ(maxU, 6.0f);
    }
}

TEST(GltfModel, CubeWithTangentsAndTwoImages) {
    // Cube.gltf: 36 vertices (POSITION, NORMAL, TANGENT VEC4, TEXCOORD_0), indices 36; base colour
    // Cube_BaseColor.png 512x512 RGBA; sampler {} (no filters: trilinear with mipmaps, repeat).
    auto r = loadGltfModel(kModels + "Cube/Cube.gltf");
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->primitives.size(), 1u);
    const Mesh& mesh = *r->primitives[0].mesh;
    EXPECT_EQ(mesh.positions.size(), 36u);
    EXPECT_EQ(mesh.triangleCount(), 12u);
    ASSERT_EQ(mesh.tangents.size(), 36u);
    for (const glm::vec4& t : mesh.tangents) {
        EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
        EXPECT_EQ(std::abs(t.w), 1.0f);
    }
    // The file's 36 vertices are not shared even within a face (indices 0..35 in order), so
    // every triangle is its own group.
    EXPECT_EQ(*std::max_element(mesh.groups.begin(), mesh.groups.end()), 11u);
    const GltfMaterial& m = r->materials[r->primitives[0].material];
    EXPECT_EQ(m.name, "Cube");
    ASSERT_TRUE(m.baseColorTexture);
    EXPECT_EQ(m.baseColorTexture->image.width, 512);
    EXPECT_EQ(m.baseColorTexture->image.height, 512);
    const GltfSampler& s = m.baseColorTexture->sampler;
    EXPECT_EQ(s.wrapS, "repeat");
    EXPECT_EQ(s.minFilter, "trilinear");
    EXPECT_EQ(s.filter, "trilinear");
    EXPECT_TRUE(s.mipmaps);
    EXPECT_TRUE(s.exact);
    EXPECT_EQ(s.gltfMinFilter, 0);
}

TEST(GltfModel, SmallValidModels) {
    struct Case {
        std::string path;
        size_t primitives, vertices, triangles;
        int textureWidth;  // base colour of the first primitive's material, 0: none
    };
    const Case cases[] = {
        // boxTexcoords.gltf: POSITION count 24, indices 36; texture.png 256x256.
        {"BoxTexcoords-glTF/boxTexcoords.gltf", 1, 24, 12, 256},
        // box01.glb (data: URI inside a GLB): POSITION count 32, indices 36.
        {"box01/box01.glb", 1, 32, 12, 0},
        // CubeImageUriSpaces: image URIs with (percent-free) spaces, a 2x2 PNG.
        {"CubeImageUriSpaces/CubeImageUriSpaces.gltf", 1, 24, 12, 2},
        {"CubeImageUriSpaces/CubeImageUriMultipleSpaces.gltf", 1, 24, 12, 2},
        // AnimatedMorphCube: POSITION count 24, indices 36, two morph targets with weights 0.
        {"AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", 1, 24, 12, 0},
        // singleBlendshapeCube_sparse.glb: POSITION 24, indices 36, a sparse morph target.
        {"SparseMorphTargets/singleBlendshapeCube_sparse.glb", 1, 24, 12, 0},
        // simple_skin.gltf: POSITION count 10, indices 24 (8 triangles), no NORMAL: flat normals
        // unshare the vertices, 3 per triangle.
        {"simple_skin/simple_skin.gltf", 1, 24, 8, 0},
        // Cameras.gltf: a square, POSITION count 4, indices 6, no NORMAL: 6 vertices.
        {"cameras/Cameras.gltf", 1, 6, 2, 0},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.path);
        auto r = loadGltfModel(kModels + c.path);
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->primitives.size(), c.primitives);
        EXPECT_EQ(r->vertexCount(), c.vertices);
        EXPECT_EQ(r->triangleCount(), c.triangles);
        const GltfMaterial& m = r->materials[r->primitives[0].material];
        EXPECT_EQ(m.baseColorTexture ? m.baseColorTexture->image.width : 0, c.textureWidth);
    }
}

TEST(GltfModel, TwoCylinderEngineCountsAndCamera) {
    // 82 nodes, 29 meshes (55843 POSITION elements in all), drawn by nodes as 115 primitive
    // instances; 34 materials, no textures; one perspective camera: yfov 0.3143463730812073,
    // znear 0.04999999701976776, zfar 1000000, aspectRatio 1.
    auto r = loadGltfModel(kModels + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->primitives.size(), 115u);
    EXPECT_EQ(r->vertexCount(), 84657u);
    EXPECT_EQ(r->triangleCount(), 121496u);
    EXPECT_EQ(r->materials.size(), 34u);
    size_t distinctVertices = 0;
    std::set<const Mesh*> distinct;
    for (const GltfPrimitive& p : r->primitives)
        if (distinct.insert(p.mesh.get()).second) distinctVertices += p.mesh->positions.size();
    EXPECT_EQ(distinctVertices, 55843u);  // instanced meshes are converted once
    ASSERT_EQ(r->cameras.size(), 1u);
    EXPECT_DOUBLE_EQ(r->cameras[0].yfov, 0.3143463730812073);
    EXPECT_DOUBLE_EQ(r->cameras[0].znear, 0.04999999701976776);
    EXPECT_EQ(r->cameras[0].zfar, 1000000.0);
    EXPECT_EQ(r->cameras[0].aspectRatio, 1.0);
}

// Load time of the largest sample, printed for the report (not a pass/fail threshold).
TEST(GltfModel, TwoCylinderEngineLoadTime) {
    const std::string path = kModels + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    double best = 1e9;
    for (int i = 0; i < 5; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        auto r = loadGltfModel(path);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        ASSERT_TRUE(r.ok());
        best = std::min(best, ms);
    }
    std::printf("2CylinderEngine.glb (1.8 MB, 121496 triangles): best of 5 loads %.1f ms\n", best);
}

TEST(GltfModel, CamerasPerspectiveListedOrthographicNoted) {
    auto r = loadGltfModel(kModels + "cameras/Cameras.gltf");
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->cameras.size(), 1u);
    const GltfCamera& c = r->cameras[0];
    EXPECT_EQ(c.camera, 0u);
    EXPECT_EQ(c.node, 1u);
    EXPECT_DOUBLE_EQ(c.yfov, 0.7);
    EXPECT_EQ(c.aspectRatio, 1.0);
    EXPECT_DOUBLE_EQ(c.znear, 0.01);
    EXPECT_EQ(c.zfar, 100.0);
    expectMatrixNear(c.world, glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0.5, 3.0)));
    EXPECT_TRUE(hasNote(*r, "cameras[1] (on nodes[2]) is orthographic"));
    EXPECT_TRUE(hasNote(*r, "no default scene"));
    const Camera cam = texmapCamera(c);
    EXPECT_EQ(cam.position, glm::dvec3(0.5, 0.5, 3.0));
    EXPECT_EQ(cam.target, glm::dvec3(0.5, 0.5, 2.0));  // looks along -z
    EXPECT_EQ(cam.up, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_NEAR(cam.fovYDegrees, 0.7 * 180.0 / std::numbers::pi, 1e-12);
    EXPECT_DOUBLE_EQ(cam.nearPlane, 0.01);
    EXPECT_DOUBLE_EQ(cam.farPlane, 100.0);
}

TEST(GltfModel, NormalTexturesAreDataAndJpegDecodes) {
    // ClearCoatTest.gltf: 27 primitives; BaseNorm_Coated's normalTexture is textures[4] ->
    // images[4], PlasticWrap_normals.jpg (1024x1024 JPEG); RibsNormal.png is 256x256.
    auto r = loadGltfModel(kModels + "ClearCoat-glTF/ClearCoatTest.gltf");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->primitives.size(), 27u);
    bool jpeg = false, png = false;
    for (const GltfMaterial& m : r->materials) {
        if (!m.normalTexture) continue;
        EXPECT_EQ(m.normalTexture->image.format, TexelFormat::Rgba8Unorm);
        if (m.normalTexture->imageIndex == 4) {
            jpeg = true;
            EXPECT_EQ(m.normalTexture->image.width, 1024);
            EXPECT_EQ(m.normalTexture->image.height, 1024);
        }
        if (m.normalTexture->imageIndex == 3) png = true;
    }
    EXPECT_TRUE(jpeg);
    EXPECT_TRUE(png);
    EXPECT_TRUE(hasNote(*r, "KHR_materials_clearcoat is used by the file but not supported"));
}

// ---------------------------------------------------------------------------------------------
// Node transforms against hand-computed matrices.

json triangleModel(const Bin& bin, size_t positions) {
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({bin.buffer()});
    doc["bufferViews"] =
        json::array({{{"buffer", 0}, {"byteOffset", positions}, {"byteLength", 36}}});
    doc["accessors"] = json::array({{{"bufferView", 0},
                                     {"componentType", 5126},
                                     {"count", 3},
                                     {"type", "VEC3"},
                                     {"min", {0, 0, 0}},
                                     {"max", {1, 1, 0}}}});
    doc["meshes"] =
        json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}});
    return doc;
}

// A primitive without UVs gets zeros and a note, with or without a texture on its material
// (gltf_model.h); sets of an indexed attribute that start at 0 and are consecutive load.
TEST(GltfModel, MissingUvsAreNotedAndConsecutiveSetsLoad) {
    Bin bin;
    const size_t p = bin.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const size_t t = bin.add<float>({0, 0, 1, 0, 0, 1});
    json doc = triangleModel(bin, p);
    doc["nodes"] = json::array({{{"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    auto bare = parse(doc);
    ASSERT_TRUE(bare.ok()) << bare.error().message;
    EXPECT_TRUE(bare->primitives[0].uvsMissing);
    EXPECT_TRUE(hasNote(*bare,
                        "1 of 1 drawn primitives have no TEXCOORD_0 (the first: "
                        "meshes[0].primitives[0]): their UVs are 0"));

    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", t}, {"byteLength", 24}});
    doc["accessors"].push_back(
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
    doc["meshes"][0]["primitives"][0]["attributes"] = {
        {"POSITION", 0}, {"TEXCOORD_0", 1}, {"TEXCOORD_1", 1}, {"COLOR_0", 0}};
    auto sets = parse(doc);
    ASSERT_TRUE(sets.ok()) << sets.error().message;
    EXPECT_FALSE(sets->primitives[0].uvsMissing);
    EXPECT_FALSE(hasNote(*sets, "TEXCOORD"));
    EXPECT_EQ(sets->primitives[0].mesh->uvs[1], glm::vec2(1, 0));
    // The same file without its TEXCOORD_0 is refused (glTF 2.0 §3.7.2.1, a MUST).
    doc["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
    EXPECT_TRUE(failsWith(parse(doc),
                          "inline.gltf: meshes[0].primitives[0].attributes.TEXCOORD_1: there is no "
                          "TEXCOORD_0"));
}

TEST(GltfModel, NodeTransformsComposeInDouble) {
    Bin bin;
    const size_t p = bin.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    json doc = triangleModel(bin, p);
    const double h = std::sqrt(0.5);
    // root: T(1, 2, 3); child: R_y(90 deg) (quaternion (0, sin 45, 0, cos 45)) and S(2);
    // grandchild: a matrix, column-major, translating by (0, 0, 5).
    doc["nodes"] =
        json::array({{{"name", "root"}, {"translation", {1, 2, 3}}, {"children", {1}}, {"mesh", 0}},
                     {{"name", "child"},
                      {"rotation", {0, h, 0, h}},
                      {"scale", {2, 2, 2}},
                      {"children", {2}},
                      {"mesh", 0}},
                     {{"name", "grandchild"},
                      {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}},
                      {"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    doc["scene"] = 0;
    auto r = parse(doc);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->primitives.size(), 3u);
    // Hand-computed. R_y(90): x -> -z, z -> x. child = T(1,2,3) R S: columns
    // (0,0,-2), (0,2,0), (2,0,0), origin (1,2,3).
    glm::dmat4 root(1.0), child(0.0), grandchild(0.0);
    root[3] = glm::dvec4(1, 2, 3, 1);
    child[0] = glm::dvec4(0, 0, -2, 0);
    child[1] = glm::dvec4(0, 2, 0, 0);
    child[2] = glm::dvec4(2, 0, 0, 0);
    child[3] = glm::dvec4(1, 2, 3, 1);
    // grandchild = child * T(0,0,5): origin = (1,2,3) + 5 * (2,0,0) = (11, 2, 3).
    grandchild = child;
    grandchild[3] = glm::dvec4(11, 2, 3, 1);
    expectMatrixNear(r->primitives[0].model, root);
    expectMatrixNear(r->primitives[1].model, child, 1e-15);
    expectMatrixNear(r->primitives[2].model, grandchild, 1e-14);
    EXPECT_EQ(r->primitives[1].node, 1u);
    EXPECT_FALSE(r->primitives[1].mirrored);
    // Every node draws the same mesh: converted once.
    EXPECT_EQ(r->primitives[0].mesh, r->primitives[2].mesh);
    // No NORMAL: flat normals, (0,0,1) for this counter-clockwise triangle.
    EXPECT_TRUE(r->primitives[0].normalsComputed);
    EXPECT_EQ(r->primitives[0].mesh->normals[0], glm::vec3(0, 0, 1));
    EXPECT_TRUE(r->primitives[0].uvsMissing);
    EXPECT_EQ(r->primitives[0].mesh->uvs[2], glm::vec2(0.0f));

    // Only the child's subtree, placed by its parent.
    GltfLoadOptions only;
    only.node = "child";
    auto sub = parse(doc, only);
    ASSERT_TRUE(sub.ok()) << sub.error().message;
    ASSERT_EQ(sub->primitives.size(), 2u);
    expectMatrixNear(sub->primitives[0].model, child, 1e-15);
    expectMatrixNear(sub->primitives[1].model, grandchild, 1e-14);
    only.node = "nobody";
    EXPECT_TRUE(failsWith(parse(doc, only), "no node is named \"nobody\""));

    // A negative scale mirrors: front faces become clockwise in world space.
    doc["nodes"][0]["scale"] = {-1, 1, 1};
    auto mirrored = parse(doc);
    ASSERT_TRUE(mirrored.ok());
    EXPECT_TRUE(mirrored->primitives[0].mirrored);
}

TEST(GltfModel, CyclicAndSharedNodesAreRefused) {
    Bin bin;
    const size_t p = bin.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    json doc = triangleModel(bin, p);
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    doc["nodes"] = json::array({{{"children", {1}}, {"mesh", 0}}, {{"children", {0}}}});
    EXPECT_TRUE(failsWith(parse(doc), "the node hierarchy has a cycle"));
    doc["nodes"] = json::array({{{"children", {0}}, {"mesh", 0}}});
    EXPECT_TRUE(failsWith(parse(doc), "nodes[0].children: the node is its own child"));
    doc["nodes"] = json::array({{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
    EXPECT_TRUE(failsWith(parse(doc), "nodes[2]: has two parents, nodes[0] and nodes[1]"));
    doc["nodes"] = json::array({{{"children", {1}}}, {{"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {1}}}});
    EXPECT_TRUE(failsWith(parse(doc), "scenes[0].nodes: nodes[1] is not a root node"));
}

TEST(GltfModel, DeepHierarchyNeedsNoRecursion) {
    Bin bin;
    const size_t p = bin.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    json doc = triangleModel(bin, p);
    const size_t depth = 50000;
    json nodes = json::array();
    for (size_t i = 0; i < depth; ++i) {
        json n = {{"translation", {0.001, 0, 0}}};
        if (i + 1 < depth)
            n["children"] = {i + 1};
        else
            n["mesh"] = 0;
        nodes.push_back(n);
    }
    doc["nodes"] = nodes;
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    auto r = parse(doc);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->primitives.size(), 1u);
    EXPECT_NEAR(r->primitives[0].model[3].x, 0.001 * depth, 1e-9);
}

TEST(GltfModel, NoScenesDrawsAllRootNodes) {
    Bin bin;
    const size_t p = bin.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    json doc = triangleModel(bin, p);
    doc["nodes"] = json::array({{{"mesh", 0}}, {{"mesh", 0}, {"children", {2}}}, {{"mesh", 0}}});
    auto r = parse(doc);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->scene, -1);
    EXPECT_EQ(r->primitives.size(), 3u);
    EXPECT_TRUE(hasNote(*r, "the file has no scenes: all 2 root nodes are drawn"));
}

// ---------------------------------------------------------------------------------------------
// Topology: strips and fans with the spec's winding (§3.7.2).

json fivePointModel(int mode, bool withNormals, const std::vector<uint32_t>& indices = {}) {
    Bin bin;
    // A convex pentagon-ish row: a strip over 5 vertices alternates up and down.
    const size_t pos = bin.add<float>({0, 0, 0, 1, 1, 0, 2, 0, 0, 3, 1, 0, 4, 0, 0});
    const size_t nrm = bin.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    size_t ind = 0;
    if (!indices.empty()) {
        ind = bin.add(std::vector<uint16_t>(indices.begin(), indices.end()));
    }
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({bin.buffer()});
    doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", pos}, {"byteLength", 60}},
                                      {{"buffer", 0}, {"byteOffset", nrm}, {"byteLength", 60}}});
    doc["accessors"] =
        json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 5}, {"type", "VEC3"}},
                     {{"bufferView", 1}, {"componentType", 5126}, {"count", 5}, {"type", "VEC3"}}});
    json prim = {{"attributes", {{"POSITION", 0}}}, {"mode", mode}};
    if (withNormals) prim["attributes"]["NORMAL"] = 1;
    if (!indices.empty()) {
        doc["bufferViews"].push_back(
            {{"buffer", 0}, {"byteOffset", ind}, {"byteLength", 2 * indices.size()}});
        doc["accessors"].push_back({{"bufferView", 2},
                                    {"componentType", 5123},
                                    {"count", indices.size()},
                                    {"type", "SCALAR"}});
        prim["indices"] = 2;
    }
    doc["meshes"] = json::array({{{"primitives", json::array({prim})}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    doc["scene"] = 0;
    return doc;
}

TEST(GltfModel, TriangleStripAlternatesWinding) {
    // p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}: i=0 (0,1,2), i=1 (1,3,2), i=2 (2,3,4).
    auto r = parse(fivePointModel(5, true));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->primitives[0].mesh->indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    // Indexed: the same rule on the index list [4, 3, 2, 1, 0]: (4,3,2), (3,1,2), (2,1,0).
    auto ri = parse(fivePointModel(5, true, {4, 3, 2, 1, 0}));
    ASSERT_TRUE(ri.ok()) << ri.error().message;
    EXPECT_EQ(ri->primitives[0].mesh->indices, (std::vector<uint32_t>{4, 3, 2, 3, 1, 2, 2, 1, 0}));
}

TEST(GltfModel, TriangleFanAroundTheFirstVertex) {
    // p_i = {v_{i+1}, v_{i+2}, v_0}: (1,2,0), (2,3,0), (3,4,0).
    auto r = parse(fivePointModel(6, true));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->primitives[0].mesh->indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    EXPECT_EQ(r->primitives[0].mesh->groups, (std::vector<uint32_t>{0, 0, 0}));
    auto ri = parse(fivePointModel(6, true, {2, 0, 1, 3, 4}));
    ASSERT_TRUE(ri.ok()) << ri.error().message;
    EXPECT_EQ(ri->primitives[0].mesh->indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 3, 4, 2}));
}

TEST(GltfModel, TooFewVerticesForTheMode) {
    EXPECT_TRUE(failsWith(parse(fivePointModel(4, true)),
                          "inline.gltf: meshes[0].primitives[0]: TRIANGLES need a multiple of 3 "
                          "vertices (got 5)"));
    EXPECT_TRUE(failsWith(parse(fivePointModel(5, true, {0, 1})),
                          "TRIANGLE_STRIP needs at least 3 vertices (got 2)"));
}

// The Asset Generator's strips and fans have no normals: the flat normals come out +z for every
// triangle only if the strip's winding alternates as the spec says.
TEST(GltfModel, AssetGeneratorStripsAndFans) {
    const glm::vec3 p0(0.5f, -0.5f, 0), p1(-0.5f, -0.5f, 0), p2(-0.5f, 0.5f, 0), p3(0.5f, 0.5f, 0);
    struct Case {
        std::string file;
        std::vector<glm::vec3> corners;  // unshared, in triangle order
    };
    const Case cases[] = {
        // _11: strip, indices [0, 3, 1, 2] over p0..p3: triangles (0,3,1), (3,2,1).
        {"Mesh_PrimitiveMode_11.gltf", {p0, p3, p1, p3, p2, p1}},
        // _12: fan, indices [0, 3, 2, 1]: (3,2,0), (2,1,0).
        {"Mesh_PrimitiveMode_12.gltf", {p3, p2, p0, p2, p1, p0}},
        // _04: strip without indices over q0..q3 = (0.5,-0.5), (0.5,0.5), (-0.5,-0.5), (-0.5,0.5):
        // (0,1,2), (1,3,2).
        {"Mesh_PrimitiveMode_04.gltf", {p0, p3, p1, p3, p2, p1}},
        // _05: fan without indices over (0.5,-0.5), (0.5,0.5), (-0.5,0.5), (-0.5,-0.5):
        // (1,2,0), (2,3,0).
        {"Mesh_PrimitiveMode_05.gltf", {p3, p2, p0, p2, p1, p0}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        auto r = loadGltfModel(kModels + "Mesh_PrimitiveMode/" + c.file);
        ASSERT_TRUE(r.ok()) << r.error().message;
        const Mesh& m = *r->primitives[0].mesh;
        EXPECT_TRUE(r->primitives[0].normalsComputed);
        EXPECT_EQ(m.positions, c.corners);
        for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
        EXPECT_EQ(m.groups, (std::vector<uint32_t>{0, 1}));  // flat: every triangle its own
    }
}

TEST(GltfModel, PointsAndLinesAreRefusedOrSkipped) {
    const char* expected[] = {"mode POINTS (0)", "mode LINES (1)", "mode LINE_LOOP (2)",
                              "mode LINE_STRIP (3)"};
    // _00.._03 without indices, _07.._10 with: POINTS, LINES, LINE_LOOP, LINE_STRIP.
    for (int i : {0, 1, 2, 3, 7, 8, 9, 10}) {
        char file[64];
        std::snprintf(file, sizeof file, "Mesh_PrimitiveMode_%02d.gltf", i);
        SCOPED_TRACE(file);
        const std::string path = kModels + "Mesh_PrimitiveMode/" + file;
        EXPECT_TRUE(failsWith(loadGltfModel(path),
                              std::string(file) + ": meshes[0].primitives[0]: " + expected[i % 7] +
                                  " is not supported: texmap draws triangles only"));
        GltfLoadOptions skip;
        skip.skipNonTriangles = true;
        EXPECT_TRUE(failsWith(loadGltfModel(path, skip), "nothing to draw"));
    }
}

TEST(GltfModel, DegenerateAndSliverTrianglesAreKept) {
    Bin bin;
    // A sliver (height 1e-6) and a triangle that repeats vertex 0.
    const size_t pos = bin.add<float>({0, 0, 0, 1, 0, 0, 0.5f, 1e-6f, 0, 0, 1, 0});
    const size_t nrm = bin.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    const size_t ind = bin.add<uint8_t>({0, 1, 2, 0, 0, 3});
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({bin.buffer()});
    doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", pos}, {"byteLength", 48}},
                                      {{"buffer", 0}, {"byteOffset", ind}, {"byteLength", 6}},
                                      {{"buffer", 0}, {"byteOffset", nrm}, {"byteLength", 48}}});
    doc["accessors"] =
        json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                     {{"bufferView", 1}, {"componentType", 5121}, {"count", 6}, {"type", "SCALAR"}},
                     {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}});
    doc["meshes"] = json::array(
        {{{"primitives",
           json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 2}}}, {"indices", 1}}})}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    // With normals the triangles are kept exactly as the file has them.
    auto given = parse(doc);
    ASSERT_TRUE(given.ok()) << given.error().message;
    EXPECT_EQ(given->primitives[0].mesh->indices, (std::vector<uint32_t>{0, 1, 2, 0, 0, 3}));
    EXPECT_EQ(given->primitives[0].mesh->positions[2], glm::vec3(0.5f, 1e-6f, 0));
    EXPECT_EQ(given->primitives[0].degenerateTriangles, 1u);
    // Without: flat normals.
    doc["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
    auto r = parse(doc);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const GltfPrimitive& p = r->primitives[0];
    EXPECT_EQ(p.degenerateTriangles, 1u);
    EXPECT_EQ(p.mesh->triangleCount(), 2u);
    // Flat normals: the sliver's comes out exactly +z (computed in double); the degenerate one
    // has zero area and gets the fallback (0, 0, 1).
    EXPECT_EQ(p.mesh->positions[2], glm::vec3(0.5f, 1e-6f, 0));
    EXPECT_EQ(p.mesh->normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(p.mesh->positions[4], glm::vec3(0, 0, 0));  // (0, 0, 3) kept as it is
    EXPECT_EQ(p.mesh->positions[5], glm::vec3(0, 1, 0));
}

// ---------------------------------------------------------------------------------------------
// The UV origin: glTF (0,0) is the image's top-left texel, texmap's too.

std::vector<uint8_t> pngBytes(int w, int h, const std::vector<uint8_t>& rgba) {
    const fs::path path =
        fs::temp_directory_path() / ("texmap_gltf_uv_" + std::to_string(::getpid()) + ".png");
    auto out = OIIO::ImageOutput::create(path.string());
    EXPECT_TRUE(out);
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    EXPECT_TRUE(out->open(path.string(), spec));
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgba.data()));  // first row = top row
    out->close();
    std::vector<uint8_t> bytes = readBytes(path.string());
    fs::remove(path);
    return bytes;
}

TEST(GltfModel, UvOriginIsTheTopLeftTexelUnchanged) {
    // The PNG's rows as written (top row first): red, green / blue, white.
    const std::vector<uint8_t> rgba = {255, 0, 0,   255, 0,   255, 0,   255,   // row 0 (top)
                                       0,   0, 255, 255, 255, 255, 255, 255};  // row 1
    const std::vector<uint8_t> png = pngBytes(2, 2, rgba);
    Bin bin;
    // A quad in the z = 0 plane seen from +z (x right, y up): top-left, top-right,
    // bottom-right, bottom-left, with uvs at the centres of the four texels.
    const size_t pos = bin.add<float>({-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0});
    const size_t uv = bin.add<float>({0.25f, 0.25f, 0.75f, 0.25f, 0.75f, 0.75f, 0.25f, 0.75f});
    const size_t ind = bin.add<uint16_t>({0, 3, 2, 0, 2, 1});  // counter-clockwise from +z
    const size_t nrm = bin.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({bin.buffer()});
    doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", pos}, {"byteLength", 48}},
                                      {{"buffer", 0}, {"byteOffset", uv}, {"byteLength", 32}},
                                      {{"buffer", 0}, {"byteOffset", ind}, {"byteLength", 12}},
                                      {{"buffer", 0}, {"byteOffset", nrm}, {"byteLength", 48}}});
    doc["accessors"] =
        json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                     {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                     {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}},
                     {{"bufferView", 3}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}});
    doc["images"] = json::array({{{"uri", "data:image/png;base64," + base64(png)}}});
    doc["samplers"] = json::array({{{"magFilter", 9728}, {"minFilter", 9728}}});
    doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
    doc["materials"] =
        json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    doc["meshes"] = json::array(
        {{{"primitives",
           json::array({{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}, {"NORMAL", 3}}},
                         {"indices", 2},
                         {"material", 0}}})}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    auto r = parse(doc);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Mesh& mesh = *r->primitives[0].mesh;
    const TextureImage& image = r->materials[0].baseColorTexture->image;
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.texels, rgba);  // stored top row first, as the PNG has it
    const GltfSampler& s = r->materials[0].baseColorTexture->sampler;
    EXPECT_EQ(s.filter, "nearest");
    EXPECT_FALSE(s.mipmaps);

    // texmap's CPU reference sampler (Vulkan's rule: i = floor(u * w), j = floor(v * h), row j of
    // the stored image) over the loaded image.
    reference::TextureLevel level;
    level.width = 2, level.height = 2;
    for (size_t t = 0; t < 4; ++t)
        level.texels.push_back(glm::dvec4(image.texels[4 * t], image.texels[4 * t + 1],
                                          image.texels[4 * t + 2], image.texels[4 * t + 3]) /
                               255.0);
    reference::Texture texture;
    texture.levels.push_back(level);
    reference::SamplerState nearest;
    nearest.magFilter = nearest.minFilter = reference::Filter::Nearest;

    struct Corner {
        glm::vec3 position;
        glm::vec2 uv;
        int i, j;  // texel column and row, row 0 = top
        glm::dvec4 color;
    };
    // Each corner's uv unchanged from the file, and the texel it addresses:
    //   top-left     (0.25, 0.25): i = floor(0.25 * 2) = 0, j = floor(0.25 * 2) = 0 -> red
    //   top-right    (0.75, 0.25): i = floor(1.5) = 1,     j = 0                 -> green
    //   bottom-right (0.75, 0.75): i = 1,                  j = floor(1.5) = 1    -> white
    //   bottom-left  (0.25, 0.75): i = 0,                  j = 1                 -> blue
    // so the image appears upright on the quad seen from +z: glTF's (0,0) is the top-left of the
    // image and texmap needs no flip.
    const Corner corners[] = {{{-1, 1, 0}, {0.25f, 0.25f}, 0, 0, {1, 0, 0, 1}},
                              {{1, 1, 0}, {0.75f, 0.25f}, 1, 0, {0, 1, 0, 1}},
                              {{1, -1, 0}, {0.75f, 0.75f}, 1, 1, {1, 1, 1, 1}},
                              {{-1, -1, 0}, {0.25f, 0.75f}, 0, 1, {0, 0, 1, 1}}};
    for (size_t k = 0; k < 4; ++k) {
        SCOPED_TRACE("corner " + std::to_string(k));
        EXPECT_EQ(mesh.positions[k], corners[k].position);
        EXPECT_EQ(mesh.uvs[k], corners[k].uv);
        const int i = int(std::floor(mesh.uvs[k].x * image.width));
        const int j = int(std::floor(mesh.uvs[k].y * image.height));
        EXPECT_EQ(i, corners[k].i);
        EXPECT_EQ(j, corners[k].j);
        const uint8_t* texel = &image.texels[size_t(4 * (j * image.width + i))];
        EXPECT_EQ(glm::dvec4(texel[0], texel[1], texel[2], texel[3]) / 255.0, corners[k].color);
        EXPECT_EQ(reference::sampleLevel(texture, nearest, 0, reference::Filter::Nearest,
                                         glm::dvec3(mesh.uvs[k], 0.0)),
                  corners[k].color);
    }
}

// ---------------------------------------------------------------------------------------------
// KHR_texture_transform.

TEST(GltfModel, TextureTransformMatrixFollowsTheExtensionsExample) {
    // The extension's example "utilizes only the lower left quadrant of the source image, rotated
    // clockwise 90 degrees": offset (0, 1), rotation pi/2, scale (0.5, 0.5).
    GltfTextureTransform x;
    x.offset = {0, 1};
    x.rotation = std::numbers::pi / 2;
    x.scale = {0.5, 0.5};
    const glm::dmat3 m = x.matrix();
    auto at = [&](double u, double v) { return glm::dvec2(m * glm::dvec3(u, v, 1.0)); };
    const double e = 1e-12;
    EXPECT_NEAR(glm::distance(at(0, 0), glm::dvec2(0, 1)), 0, e);
    EXPECT_NEAR(glm::distance(at(1, 0), glm::dvec2(0, 0.5)), 0, e);
    EXPECT_NEAR(glm::distance(at(0, 1), glm::dvec2(0.5, 1)), 0, e);
    EXPECT_NEAR(glm::distance(at(1, 1), glm::dvec2(0.5, 0.5)), 0, e);
}

TEST(GltfModel, TextureTransformSampleModelPointsAtTheCorrectMarker) {
    auto r = loadGltfModel(kModels + "TextureTransformTest/TextureTransformTest.gltf");
    ASSERT_TRUE(r.ok()) << r.error().message;
    // nodes[3] "Rotation" draws meshes[3] (uv = (x + 0.5, 0.5 - y) over [-0.5, 0.5]^2) with
    // materials[3]: rotation 0.39269908169872414; its children 4, 5, 6 are the markers
    // "Correct", "Not Supported" and "Error". Without the transform the arrow's tip is at the
    // "Not Supported" marker; with it, the texel shown at the "Correct" marker must be that one.
    std::map<size_t, const GltfPrimitive*> byNode;
    for (const GltfPrimitive& p : r->primitives) byNode[p.node] = &p;
    ASSERT_TRUE(byNode.count(3) && byNode.count(4) && byNode.count(5) && byNode.count(6));
    const glm::dmat4 quad = byNode[3]->model;
    auto uvOfMarker = [&](size_t node) {
        const glm::dvec3 local = glm::dvec3(glm::inverse(quad) * byNode[node]->model[3]);
        return glm::dvec2(local.x + 0.5, 0.5 - local.y);
    };
    const GltfMaterial& rotation = r->materials[byNode[3]->material];
    ASSERT_EQ(rotation.name, "Rotation");
    ASSERT_TRUE(rotation.baseColorTexture && rotation.baseColorTexture->transform);
    const glm::dmat3 m = rotation.baseColorTexture->transform->matrix();
    const glm::dvec2 tip = uvOfMarker(5);
    EXPECT_NEAR(glm::distance(glm::dvec2(m * glm::dvec3(uvOfMarker(4), 1.0)), tip), 0.0, 1e-9);
    EXPECT_GT(glm::distance(glm::dvec2(m * glm::dvec3(uvOfMarker(6), 1.0)), tip), 0.1);
    // The transform is baked into the mesh UVs: the corner (0.5, 0.5) has uv (1, 0) in the file
    // (the mesh has no normals, so its corners are unshared: check every copy).
    const Mesh& mesh = *byNode[3]->mesh;
    const double c = std::cos(0.39269908169872414), s = std::sin(0.39269908169872414);
    int found = 0;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        if (mesh.positions[v] != glm::vec3(0.5f, 0.5f, 0.0f)) continue;
        ++found;
        EXPECT_NEAR(mesh.uvs[v].x, c, 1e-6);
        EXPECT_NEAR(mesh.uvs[v].y, -s, 1e-6);
    }
    EXPECT_GT(found, 0);
    EXPECT_EQ(rotation.baseColorTexture->uvTransform, glm::dmat3(1.0));
    EXPECT_TRUE(hasNote(*r, "KHR_texture_transform: materials[3] base colour"));
    // Kept apart instead when asked.
    GltfLoadOptions keep;
    keep.applyBaseColorTransform = false;
    auto k = loadGltfModel(kModels + "TextureTransformTest/TextureTransformTest.gltf", keep);
    ASSERT_TRUE(k.ok());
    for (const GltfPrimitive& p : k->primitives) {
        if (p.node != 3) continue;
        for (size_t v = 0; v < p.mesh->positions.size(); ++v) {
            if (p.mesh->positions[v] == glm::vec3(0.5f, 0.5f, 0.0f)) {
                EXPECT_EQ(p.mesh->uvs[v], glm::vec2(1, 0));
            }
        }
        EXPECT_EQ(k->materials[p.material].baseColorTexture->uvTransform, m);
    }
}

// ---------------------------------------------------------------------------------------------
// Accessors: sparse, strides, normalized types, bounds.

TEST(GltfModel, SparseAccessorsAndMorphWeights) {
    Bin bin;
    const size_t pos = bin.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    const size_t sIdx = bin.add<uint8_t>({2});  // replaces element 2
    const size_t sVal = bin.add<float>({0, 2, 0});
    const size_t tIdx = bin.add<uint16_t>({1, 3});  // a morph target: deltas for 1 and 3 only
    const size_t tVal = bin.add<float>({0, 0, 1, 0, 0, 2});
    const size_t ind = bin.add<uint16_t>({0, 1, 2, 2, 1, 3});
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({bin.buffer()});
    doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", pos}, {"byteLength", 48}},
                                      {{"buffer", 0}, {"byteOffset", sIdx}, {"byteLength", 1}},
                                      {{"buffer", 0}, {"byteOffset", sVal}, {"byteLength", 12}},
                                      {{"buffer", 0}, {"byteOffset", tIdx}, {"byteLength", 4}},
                                      {{"buffer", 0}, {"byteOffset", tVal}, {"byteLength", 24}},
                                      {{"buffer", 0}, {"byteOffset", ind}, {"byteLength", 12}}});
    doc["accessors"] = json::array(
        {{{"bufferView", 0},
          {"componentType", 5126},
          {"count", 4},
          {"type", "VEC3"},
          {"sparse",
           {{"count", 1},
            {"indices", {{"bufferView", 1}, {"componentType", 5121}}},
            {"values", {{"bufferView", 2}}}}}},
         // No bufferView: zeros, then the sparse deltas (§3.6.2, Sparse Accessors).
         {{"componentType", 5126},
          {"count", 4},
          {"type", "VEC3"},
          {"sparse",
           {{"count", 2},
            {"indices", {{"bufferView", 3}, {"componentType", 5123}}},
            {"values", {{"bufferView", 4}}}}}},
         {{"bufferView", 5}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}});
    doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}},
                                                               {"indices", 2},
                                                               {"targets", {{{"POSITION", 1}}}}}})},
                                  {"weights", {0.0}}}});
    doc["nodes"] = json::array({{{"mesh", 0}}, {{"mesh", 0}, {"weights", {0.5}}}});
    auto r = parse(doc);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->primitives.size(), 2u);
    // Flat normals unshare the vertices: corners in index order 0,1,2, 2,1,3.
    const Mesh& base = *r->primitives[0].mesh;
    EXPECT_EQ(base.positions[2], glm::vec3(0, 2, 0));  // the sparse value
    EXPECT_EQ(base.positions[5], glm::vec3(1, 1, 0));
    const Mesh& morphed = *r->primitives[1].mesh;  // weight 0.5 on node 1
    EXPECT_EQ(morphed.positions[1], glm::vec3(1, 0, 0.5f));
    EXPECT_EQ(morphed.positions[5], glm::vec3(1, 1, 1));
    EXPECT_EQ(morphed.positions[0], glm::vec3(0, 0, 0));
    EXPECT_NE(r->primitives[0].mesh, r->primitives[1].mesh);

    // Sparse indices must increase.
    json bad = doc;
    bad["accessors"][1]["sparse"]["count"] = 2;
    bin.bytes[tIdx] = 3;  // indices (3, 3)
    bad["buffers"][0] = bin.buffer();
    bad["nodes"] = json::array({{{"mesh", 0}, {"weights", {1.0}}}});
    EXPECT_TRUE(failsWith(parse(bad), "sparse.indices element 1 is 3: indices must increase"));
}

TEST(GltfModel, StridesAndNormalizedTexcoords) {
    Bin bin;
    // Interleaved: position (12 bytes) + 4 bytes padding per vertex, stride 16.
    const size_t pos = bin.add<float>({0, 0, 0, -1, 1, 0, 0, -1, 0, 1, 0, -1});
    // TEXCOORD_0 as normalized unsigned bytes, stride 4 (2 bytes used): (255, 0), (0, 255), (51,
    // 102).
    const size_t uv = bin.add<uint8_t>({255, 0, 9, 9, 0, 255, 9, 9, 51, 102, 9, 9});
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({bin.buffer()});
    doc["bufferViews"] =
        json::array({{{"buffer", 0}, {"byteOffset", pos}, {"byteLength", 48}, {"byteStride", 16}},
                     {{"buffer", 0}, {"byteOffset", uv}, {"byteLength", 12}, {"byteStride", 4}}});
    doc["accessors"] =
        json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                     {{"bufferView", 1},
                      {"componentType", 5121},
                      {"normalized", true},
                      {"count", 3},
                      {"type", "VEC2"}}});
    doc["meshes"] = json::array(
        {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}}})}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    auto r = parse(doc);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Mesh& m = *r->primitives[0].mesh;
    EXPECT_EQ(m.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.uvs[0], glm::vec2(1, 0));
    EXPECT_FLOAT_EQ(m.uvs[2].x, 0.2f);  // 51 / 255
    EXPECT_FLOAT_EQ(m.uvs[2].y, 0.4f);  // 102 / 255

    // A stride too short for the element, and a view that the elements overrun.
    json bad = doc;
    bad["bufferViews"][0]["byteStride"] = 8;
    EXPECT_TRUE(failsWith(parse(bad), "byteStride 8 is smaller than an element (12 bytes)"));
    bad = doc;
    bad["accessors"][0]["count"] = 4;
    bad["accessors"][1]["count"] = 4;
    EXPECT_TRUE(failsWith(parse(bad),
                          "meshes[0].primitives[0].attributes.POSITION (accessors[0]): "
                          "4 elements of 12 bytes every 16 bytes from byte 0 do not fit "
                          "in bufferViews[0] (48 bytes)"));
    // Unsigned short positions need KHR_mesh_quantization.
    bad = doc;
    bad["accessors"][1]["componentType"] = 5123;
    bad["accessors"][1]["normalized"] = false;
    EXPECT_TRUE(failsWith(parse(bad), "component type UNSIGNED_SHORT is not allowed for TEXCOORD"));
    bad["extensionsUsed"] = {"KHR_mesh_quantization"};
    bad["bufferViews"][1]["byteLength"] = 12;
    EXPECT_TRUE(parse(bad).ok());
}

TEST(GltfModel, IndexOutOfRangeAndNonFiniteValues) {
    Bin bin;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const size_t pos = bin.add<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const size_t ind = bin.add<uint32_t>({0, 1, 812});
    const size_t bad = bin.add<float>({0, 0, 0, nan, 0, 0, 0, 1, 0});
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({bin.buffer()});
    doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", pos}, {"byteLength", 36}},
                                      {{"buffer", 0}, {"byteOffset", ind}, {"byteLength", 12}},
                                      {{"buffer", 0}, {"byteOffset", bad}, {"byteLength", 36}}});
    doc["accessors"] =
        json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                     {{"bufferView", 1}, {"componentType", 5125}, {"count", 3}, {"type", "SCALAR"}},
                     {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}});
    doc["meshes"] = json::array(
        {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}})}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    EXPECT_TRUE(failsWith(parse(doc),
                          "inline.gltf: meshes[0].primitives[0].indices (accessors[1]): "
                          "element 2: index 812 out of range (vertex count 3)"));
    doc["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 2}}}};
    EXPECT_TRUE(failsWith(parse(doc),
                          "attributes.POSITION (accessors[2]): element 1 is not "
                          "finite (nan)"));
    doc["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 0}, {"NORMAL", 2}}}};
    EXPECT_TRUE(failsWith(parse(doc), "attributes.NORMAL (accessors[2]): element 1 is not finite"));
}

// ---------------------------------------------------------------------------------------------
// Broken files: an error naming the file and what is wrong, never a crash. Some of TinyGLTF's
// regression inputs are valid files (they once crashed TinyGLTF): those must load.

TEST(GltfModel, BrokenCorpus) {
    struct Case {
        std::string path, error;  // empty error: the file is valid and must load
    };
    const Case cases[] = {
        {"IndexOutOfRange/IndexOutOfRange.gltf",
         "IndexOutOfRange.gltf: meshes[0] (\"Mesh\").primitives[0].indices (accessors[0]): "
         "element 0: index 255 out of range (vertex count 24)"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf",
         "AllIndicesOutOfRange.gltf: meshes[0] (\"Mesh\").primitives[0].indices (accessors[0]): "
         "element 0: index 65535 out of range (vertex count 24)"},
        {"IncorrectVertexArrays/Cube.gltf",
         "Cube.gltf: bufferViews[2]: bytes 504..936 lie outside buffers[0] (514 bytes)"},
        {"MissingBin/BoxTextured.gltf",
         "BoxTextured.gltf: buffers[0].uri: \"BoxTextured0.bin\": file not found (next to the "
         "model: "},
        {"SchemaFailures/sceneWrongType.gltf",
         "sceneWrongType.gltf: scene: must be an index into scenes, got string"},
        {"TestNoRootNode/NoScene.gltf",
         "NoScene.gltf: scene: 0 is not a valid index (the file has 0 scenes)"},
        {"TestNoRootNode/SceneWithoutNodes.gltf",
         "SceneWithoutNodes.gltf: scenes[0]: nothing to draw"},
        {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
         "BoxBadNormals.glb: meshes[0] (\"Mesh\").primitives[0].attributes.NORMAL: vertex 0 has a "
         "zero-length normal"},
        {"draco/2CylinderEngine.gltf",
         "2CylinderEngine.gltf: extensionsRequired[0]: the file requires extension "
         "KHR_draco_mesh_compression"},
        {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf",
         "BoxTextured.gltf: extensionsRequired[0]: the file requires extension "
         "KHR_technique_webgl"},
        {"BoundsChecking/integer-out-of-bounds.gltf",
         "integer-out-of-bounds.gltf: bufferViews[0].byteLength: must be an integer, got 1e+300"},
        {"BoundsChecking/invalid-buffer-index.gltf",
         "invalid-buffer-index.gltf: bufferViews[1].buffer: 1 is not a valid index (the file has "
         "1 buffers)"},
        {"BoundsChecking/invalid-buffer-view-index.gltf",
         "invalid-buffer-view-index.gltf: bufferViews[0].buffer: 0 is not a valid index (the file "
         "has 0 buffers)"},
        {"BoundsChecking/invalid-primitive-indices.gltf",
         "invalid-primitive-indices.gltf: bufferViews[0].buffer: 0 is not a valid index"},
        {"tinygltf-tests/issue-416.gltf",
         "issue-416.gltf: asset.version: \"\" is not a glTF 2.x version"},
        {"tinygltf-tests/issue-492.glb", "issue-492.glb: scenes[0]: nothing to draw"},
        {"AttributeSets/TexcoordOneWithoutZero.gltf",
         "TexcoordOneWithoutZero.gltf: meshes[0].primitives[0].attributes.TEXCOORD_1: there is no "
         "TEXCOORD_0: the sets of an indexed attribute MUST start at 0 and be consecutive (glTF "
         "2.0 §3.7.2.1)"},
        {"AttributeSets/ColorGap.gltf",
         "ColorGap.gltf: meshes[0].primitives[0].attributes.COLOR_2: there is no COLOR_1"},
        {"AttributeSets/TexcoordLeadingZero.gltf",
         "TexcoordLeadingZero.gltf: meshes[0].primitives[0].attributes.TEXCOORD_01: the set index "
         "must be a decimal number without leading zeroes"},
        {"AttributeSets/TexcoordWithoutSet.gltf",
         "TexcoordWithoutSet.gltf: meshes[0].primitives[0].attributes.TEXCOORD: must be "
         "TEXCOORD_<set index>"},
        {"AttributeSets/WeightsWithoutZero.gltf",
         "WeightsWithoutZero.gltf: meshes[0].primitives[0].attributes.WEIGHTS_1: there is no "
         "WEIGHTS_0"},
        {"regression/unassigned-skeleton.gltf", ""},
        {"regression/zero-sized-bin-chunk-issue-440.glb", ""},
        {"Extensions-issue97/test.gltf", ""},
        {"Extensions-overwrite-issue261/issue-261.gltf", ""},
    };
    size_t checked = 0;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.path);
        auto r = loadGltfModel(kBroken + c.path);
        if (c.error.empty()) {
            EXPECT_TRUE(r.ok()) << r.error().message;
        } else {
            EXPECT_TRUE(failsWith(r, c.error));
            // The message starts with the path as given.
            if (!r.ok()) {
                EXPECT_EQ(r.error().message.rfind(kBroken + c.path + ": ", 0), 0u);
            }
        }
        ++checked;
    }
    // Every model in the folder is in the table.
    size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(kBroken))
        if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") ++files;
    EXPECT_EQ(files, checked);
}

TEST(GltfModel, MalformedGlbContainers) {
    const std::vector<uint8_t> good =
        readBytes(kModels + "BoxTextured-glTF-Binary/BoxTextured.glb");
    ASSERT_GT(good.size(), 40u);
    auto load = [](std::vector<uint8_t> b) { return parseGltfModel(b, "box.glb"); };
    std::vector<uint8_t> b = good;
    b[4] = 1;  // version 1
    EXPECT_TRUE(failsWith(load(b), "box.glb: GLB: container version 1 is not supported"));
    b = good;
    b.resize(good.size() - 8);  // the header's length is now too long
    EXPECT_TRUE(failsWith(load(b), "the header gives a length of"));
    b = good;
    uint32_t jsonLength;
    std::memcpy(&jsonLength, &b[12], 4);
    const size_t bin = 20 + jsonLength;
    const uint32_t tooLong = uint32_t(good.size() - bin - 8 + 4);  // 4 bytes past the end
    std::memcpy(&b[bin], &tooLong, 4);
    EXPECT_TRUE(failsWith(load(b), "the BIN chunk (" + std::to_string(tooLong) +
                                       " bytes) runs past the end of the file"));
    b = good;
    b[21] = '!';  // the JSON's first key is now broken
    EXPECT_TRUE(failsWith(load(b), "box.glb (JSON chunk):1:2: invalid JSON"));
}

TEST(GltfModel, ExternalFilesCanBeForbidden) {
    GltfLoadOptions sealed;
    sealed.allowExternalFiles = false;
    EXPECT_TRUE(failsWith(loadGltfModel(kModels + "BoxTextured-glTF/BoxTextured.gltf", sealed),
                          "buffers[0].uri: external files are not allowed here"));
    // Embedded data loads as before.
    EXPECT_TRUE(loadGltfModel(kModels + "BoxTextured-glTF-Embedded/BoxTextured.gltf", sealed).ok());
}

// Deterministic mutations of every small model (truncations, byte flips): each gives a model or
// an error, never a crash (the libFuzzer target explores further; this runs in every ctest).
TEST(GltfModel, MutatedInputsNeverCrash) {
    const char* models[] = {"BoxTextured-glTF-Binary/BoxTextured.glb", "box01/box01.glb",
                            "BoxTextured-glTF-Embedded/BoxTextured.gltf",
                            "SparseMorphTargets/singleBlendshapeCube_sparse.glb"};
    GltfLoadOptions options;
    options.allowExternalFiles = false;
    options.maxElements = 1 << 16;
    options.maxTriangles = 1 << 16;
    options.maxImagePixels = 1 << 16;
    uint64_t state = 0x9E3779B97F4A7C15ull;
    auto next = [&] {
        state ^= state << 13, state ^= state >> 7, state ^= state << 17;
        return state;
    };
    size_t loaded = 0, refused = 0;
    for (const char* model : models) {
        const std::vector<uint8_t> good = readBytes(kModels + model);
        for (int k = 0; k < 150; ++k) {
            std::vector<uint8_t> b = good;
            if (k % 3 == 0) {
                b.resize(next() % b.size());
            } else {
                for (int f = 0; f < 1 + k % 4; ++f)
                    b[next() % b.size()] ^= uint8_t(1 + next() % 255);
            }
            auto r = parseGltfModel(b, "mutated.glb", options);
            (r.ok() ? loaded : refused)++;
        }
    }
    EXPECT_GT(refused, 0u);
    EXPECT_EQ(loaded + refused, 600u);
}

}  // namespace
}  // namespace texmap
