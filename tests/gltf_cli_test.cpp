// glTF models through the command line: every broken model of tests/data/gltf-broken (README
// there) placed in a scene gives one clear error naming the scene key, the model file and what is
// wrong in it, exit status 1, no output file and no crash; the valid ones of that folder and the
// sample models render. Also the mesh storage lines of `texmap explain` and `--soup`.
#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

const std::string kBroken = std::string(TEXMAP_SOURCE_DIR) + "/tests/data/gltf-broken/";
const std::string kModels = std::string(TEXMAP_SOURCE_DIR) + "/assets/models/";

// A scene that draws `model` (an absolute path) with its own materials.
std::string sceneFor(const std::string& model) {
    return R"({"camera": {"position": [0, 1, 4]}, "objects": [{"mesh": {"gltf": ")" + model +
           R"("}}], "lights": [{"type": "directional", "direction": [0, -1, -1]}]})";
}

struct BrokenModel {
    const char* file;
    const char* what;  // the loader's message after "<model path>: "
};

// The table of tests/data/gltf-broken/README.md.
const BrokenModel kBrokenModels[] = {
    {"IndexOutOfRange/IndexOutOfRange.gltf",
     "meshes[0] (\"Mesh\").primitives[0].indices (accessors[0]): element 0: index 255 out of range "
     "(vertex count 24)"},
    {"IndexOutOfRange/AllIndicesOutOfRange.gltf",
     "meshes[0] (\"Mesh\").primitives[0].indices (accessors[0]): element 0: index 65535 out of "
     "range (vertex count 24)"},
    {"IncorrectVertexArrays/Cube.gltf",
     "bufferViews[2]: bytes 504..936 lie outside buffers[0] (514 bytes)"},
    {"MissingBin/BoxTextured.gltf",
     "buffers[0].uri: \"BoxTextured0.bin\": file not found (next to the model: "},
    {"SchemaFailures/sceneWrongType.gltf", "scene: must be an index into scenes, got string"},
    {"TestNoRootNode/NoScene.gltf", "scene: 0 is not a valid index (the file has 0 scenes)"},
    {"TestNoRootNode/SceneWithoutNodes.gltf", "scenes[0]: nothing to draw"},
    {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
     "meshes[0] (\"Mesh\").primitives[0].attributes.NORMAL: vertex 0 has a zero-length normal"},
    {"draco/2CylinderEngine.gltf",
     "extensionsRequired[0]: the file requires extension KHR_draco_mesh_compression"},
    {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf",
     "extensionsRequired[0]: the file requires extension KHR_technique_webgl"},
    {"BoundsChecking/integer-out-of-bounds.gltf",
     "bufferViews[0].byteLength: must be an integer, got 1e+300"},
    {"BoundsChecking/invalid-buffer-index.gltf",
     "bufferViews[1].buffer: 1 is not a valid index (the file has 1 buffers)"},
    {"BoundsChecking/invalid-buffer-view-index.gltf",
     "bufferViews[0].buffer: 0 is not a valid index (the file has 0 buffers)"},
    {"BoundsChecking/invalid-primitive-indices.gltf",
     "bufferViews[0].buffer: 0 is not a valid index"},
    {"tinygltf-tests/issue-416.gltf", "asset.version: \"\" is not a glTF 2.x version"},
    {"tinygltf-tests/issue-492.glb", "scenes[0]: nothing to draw"},
    {"AttributeSets/TexcoordOneWithoutZero.gltf",
     "meshes[0].primitives[0].attributes.TEXCOORD_1: there is no TEXCOORD_0: the sets of an "
     "indexed attribute MUST start at 0 and be consecutive (glTF 2.0 §3.7.2.1)"},
    {"AttributeSets/ColorGap.gltf",
     "meshes[0].primitives[0].attributes.COLOR_2: there is no COLOR_1"},
    {"AttributeSets/TexcoordLeadingZero.gltf",
     "meshes[0].primitives[0].attributes.TEXCOORD_01: the set index must be a decimal number "
     "without leading zeroes"},
    {"AttributeSets/TexcoordWithoutSet.gltf",
     "meshes[0].primitives[0].attributes.TEXCOORD: must be TEXCOORD_<set index>"},
    {"AttributeSets/WeightsWithoutZero.gltf",
     "meshes[0].primitives[0].attributes.WEIGHTS_1: there is no WEIGHTS_0"},
};

// Valid glTF that once crashed TinyGLTF (the folder's README): they must render.
const char* const kValidInCorpus[] = {
    "regression/unassigned-skeleton.gltf",
    "regression/zero-sized-bin-chunk-issue-440.glb",
    "Extensions-issue97/test.gltf",
    "Extensions-overwrite-issue261/issue-261.gltf",
};

class GltfCli : public test::CliTest {};

TEST_F(GltfCli, EveryBrokenModelIsAClearErrorWithNoOutput) {
    for (const BrokenModel& m : kBrokenModels) {
        SCOPED_TRACE(m.file);
        const std::string model = kBroken + m.file;
        const std::string scene = write("broken.json", sceneFor(model)), out = path("x.png");
        const test::CommandResult run =
            test::runTexmap("render '" + scene + "' --size 32x24 --out '" + out + "'");
        EXPECT_EQ(run.exitCode, 1) << run.output;
        expectCleanFailure(run, out, {scene + ": objects[0].mesh.gltf: ", model + ": " + m.what});
    }
}

// The table covers the folder: a model added there must be added here (or to the valid list).
TEST_F(GltfCli, TheTableCoversTheCorpus) {
    size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(kBroken))
        if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") ++files;
    EXPECT_EQ(files, std::size(kBrokenModels) + std::size(kValidInCorpus));
}

// A broken model as the scene's camera source fails the same way.
TEST_F(GltfCli, BrokenModelAsCameraSource) {
    const std::string model = kBroken + "IndexOutOfRange/IndexOutOfRange.gltf";
    const std::string scene =
        write("camera.json", R"({"camera": {"gltf": ")" + model + R"("}, "objects": []})");
    const std::string out = path("x.png");
    const test::CommandResult run =
        test::runTexmap("render '" + scene + "' --size 32x24 --out '" + out + "'");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    expectCleanFailure(run, out, {scene + ": camera.gltf: ", model + ": meshes[0]"});
}

// The loader's notes reach the user: a model without UVs says so on stderr (the CPU reference,
// so no device is needed).
TEST_F(GltfCli, TheModelsNotesArePrinted) {
    const std::string model = kModels + "cameras/Cameras.gltf";
    const std::string scene = write("notes.json", sceneFor(model)), out = path("notes.exr");
    const test::CommandResult run =
        test::runTexmap("reference '" + scene + "' --size 8x6 --out '" + out + "'");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("texmap: note: " + scene + ": objects[0].mesh.gltf: " + model +
                              ": 1 of 1 drawn primitives have no TEXCOORD_0"),
              std::string::npos)
        << run.output;
}

TEST_F(GltfCli, MissingModelFileNamesTheKeyAndPath) {
    const std::string scene = write("missing.json", sceneFor(path("nowhere.glb")));
    const std::string out = path("x.png");
    const test::CommandResult run = test::runTexmap("render '" + scene + "' --out '" + out + "'");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    expectCleanFailure(run, out,
                       {scene + ": objects[0].mesh.gltf: file not found: " + path("nowhere.glb")});
}

TEST_F(GltfCli, ValidModelsOfTheCorpusAndTheSamplesRender) {
    std::vector<std::string> models;
    for (const char* file : kValidInCorpus) models.push_back(kBroken + file);
    for (const char* file :
         {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Binary/BoxTextured.glb",
          "BoxTextured-glTF-Embedded/BoxTextured.gltf", "Cube/Cube.gltf"})
        models.push_back(kModels + file);
    for (const std::string& model : models) {
        SCOPED_TRACE(model);
        const std::string scene = write("valid.json", sceneFor(model)), out = path("valid.png");
        fs::remove(out);
        const test::CommandResult run =
            test::runTexmap("render '" + scene + "' --size 32x24 --out '" + out + "'");
        EXPECT_EQ(run.exitCode, 0) << run.output;
        EXPECT_TRUE(fs::exists(out));
    }
}

// explain prints each mesh's storage both ways: the lecture's two triangles (a quad) are 4
// vertices and 6 indices (4*48 + 6*4 = 216 bytes) against a soup of 6 vertices (288 bytes);
// a vertex is position, normal, UV and tangent (gpu::Vertex, 48 bytes).
TEST_F(GltfCli, ExplainPrintsIndexedAndSoupStorage) {
    const std::string scene = write("quad.json", R"({"camera": {"position": [0, 3, 0.1]},
      "objects": [{"mesh": "plane", "material": {"kind": "tiles", "size": 0.5,
                                                 "colors": [[1,1,1],[0,0,0]]}}]})");
    const test::CommandResult indexed = test::runTexmap("explain '" + scene + "' --size 32x24");
    ASSERT_EQ(indexed.exitCode, 0) << indexed.output;
    EXPECT_NE(indexed.output.find("meshes: (48-byte vertices, 4-byte indices; drawn indexed)"),
              std::string::npos)
        << indexed.output;
    // triangles, vertices, indices, bytes, soup vertices, soup bytes, ratio, name (objects)
    EXPECT_NE(indexed.output.find("2           4          6          216           6          "
                                  "288    1.33  plane(divisions=1) (1)"),
              std::string::npos)
        << indexed.output;
    EXPECT_NE(indexed.output.find("indices of plane(divisions=1)"), std::string::npos)
        << indexed.output;
    const test::CommandResult soup = test::runTexmap("explain '" + scene + "' --size 32x24 --soup");
    ASSERT_EQ(soup.exitCode, 0) << soup.output;
    EXPECT_NE(soup.output.find("drawn as triangle soups (--soup)"), std::string::npos);
    EXPECT_NE(soup.output.find("soup vertices of plane(divisions=1)"), std::string::npos)
        << soup.output;
    EXPECT_EQ(soup.output.find("indices of plane"), std::string::npos) << soup.output;
}

TEST_F(GltfCli, SoupRenderWritesItsFile) {
    const std::string scene =
        write("box.json", sceneFor(kModels + "BoxTextured-glTF/BoxTextured.gltf"));
    const std::string out = path("soup.png");
    const test::CommandResult run =
        test::runTexmap("render '" + scene + "' --size 32x24 --soup --out '" + out + "'");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(fs::exists(out));
}

}  // namespace
}  // namespace texmap
