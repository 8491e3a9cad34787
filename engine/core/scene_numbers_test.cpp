// Numbers that do not fit: beyond double (nlohmann reports "1e400" as out_of_range, not as a
// parse_error), beyond float32 (the GPU's precision), and the matrices they compose. Each is an
// error naming the file and the key path; none throws.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "core/scene.h"

namespace texmap {
namespace {

const char* kCamera = R"("camera": {"position": [0, 0, 5]})";
const char* kMaterial = R"({"kind": "stripes", "width": 0.3, "colors": [[1, 1, 1], [0, 0, 0]]})";

// A scene with one sphere whose transform object holds `transform`.
std::string withTransform(const std::string& transform) {
    return std::string("{") + kCamera + R"(, "objects": [{"mesh": "sphere", "transform": {)" +
           transform + R"(}, "material": )" + kMaterial + "}]}";
}

std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
    Result<Scene> scene = parseScene(text, "scene.json", overrides);
    return scene.ok() ? "(parsed)" : scene.error().message;
}

void expectError(const std::string& text, const std::string& expected,
                 const std::vector<std::string>& overrides = {}) {
    const std::string message = errorOf(text, overrides);
    EXPECT_NE(message.find(expected), std::string::npos) << "expected \"" << expected << "\" in:\n"
                                                         << message;
}

TEST(SceneNumbers, BeyondDoubleNamesTheKeyPath) {
    EXPECT_EQ(errorOf(withTransform(R"("scale": 1e400)")),
              "scene.json: objects[0].transform.scale: number out of range (1e400)");
    EXPECT_EQ(errorOf(withTransform(R"("translate": [0, -1e400, 0])")),
              "scene.json: objects[0].transform.translate[1]: number out of range (-1e400)");
    // A 400-digit integer is a float to nlohmann, and overflows the same way.
    expectError(withTransform(R"("scale": 1)" + std::string(400, '0')),
                "objects[0].transform.scale: number out of range (1000");
    expectError(std::string("{") + kCamera +
                    R"(, "materials": {"m": {"kind": "stripes", "width": 1e999}}, "objects": []})",
                "scene.json: materials.m.width: number out of range (1e999)");
    EXPECT_EQ(errorOf("1e400"), "scene.json: (top level): number out of range (1e400)");
}

TEST(SceneNumbers, SyntaxErrorsStillNameTheLine) {
    EXPECT_EQ(errorOf("{\n  \"camera\": {\"position\": [0, 0, 4]},\n  \"objects\": [,]\n}\n")
                  .substr(0, 25),
              "scene.json:3:15: invalid ");
}

TEST(SceneNumbers, BeyondFloat32IsRefused) {
    expectError(withTransform(R"("scale": 1e300)"),
                "scene.json: objects[0].transform.scale: number out of range for float32");
    expectError(withTransform(R"("scale": [1, 1, -4e38])"),
                "scene.json: objects[0].transform.scale[2]: number out of range for float32");
    expectError(withTransform(R"("translate": [1e39, 0, 0])"),
                "objects[0].transform.translate[0]: number out of range for float32");
    expectError(std::string("{") + kCamera + R"(, "objects": [], "ambient": [1e39, 0, 0]})",
                "scene.json: ambient[0]: number out of range for float32");
    // Non-zero but below float32's normal range: the GPU may see 0 (a width of 0 divides by 0).
    expectError(
        std::string("{") + kCamera +
            R"(, "materials": {"m": {"kind": "stripes", "width": 1e-300, "colors": [[1, 1, 1], [0, 0, 0]]}}, "objects": []})",
        "scene.json: materials.m.width: number out of range for float32");
}

TEST(SceneNumbers, LargeButFiniteValuesThatFitAreAccepted) {
    // Huge angles are fine: only their sine and cosine reach the matrix.
    EXPECT_EQ(errorOf(withTransform(R"("rotate": [1e30, -3e38, 7])")), "(parsed)");
    EXPECT_EQ(errorOf(withTransform(R"("scale": 1e12, "translate": [0, 0, -1e30])")), "(parsed)");
    EXPECT_EQ(errorOf(withTransform(R"("scale": 0)")).find("must not be zero") != std::string::npos,
              true);
}

TEST(SceneNumbers, TransformMustStayInvertibleInFloat32) {
    // 1.5e-38 is a normal float32, but cos 45 deg times it is a denormal: flushed to zero, the
    // x and y columns vanish.
    expectError(withTransform(R"("scale": 1.5e-38, "rotate": [0, 0, 45])"),
                "scene.json: objects[0].transform: the model matrix is not invertible in float32");
    // Each value fits float32, but the camera-relative matrix does not: 3e38 - (-3e38).
    expectError(std::string(R"({"camera": {"position": [3e38, 0, 0]}, "objects": [{"mesh": "cube",
                "transform": {"translate": [-3e38, 0, 0]}, "material": )") +
                    kMaterial + "}]}",
                "scene.json: objects[0].transform: the camera-relative matrix (view * model) is "
                "not finite in float32");
}

TEST(SceneNumbers, LightRadianceMustFitFloat32) {
    expectError(std::string("{") + kCamera + R"(, "objects": [],
        "lights": [{"type": "point", "position": [0, 0, 0], "color": [1e30, 0, 0], "intensity": 1e10}]})",
                "scene.json: lights[0].intensity: color * intensity is out of range for float32");
    expectError(std::string("{") + kCamera + R"(, "objects": [],
        "environment": {"color": [3e38, 0, 0], "intensity": 10}})",
                "scene.json: environment.intensity: color * intensity is out of range for float32");
}

TEST(SceneNumbers, IntegersBeyondInt64AreNotWrapped) {
    const std::string scene =
        std::string("{") + kCamera +
        R"(, "objects": [{"mesh": {"type": "sphere", "rings": 18446744073709551615},
                                  "material": )" +
        kMaterial + "}]}";
    EXPECT_EQ(errorOf(scene),
              "scene.json: objects[0].mesh.rings: must be in [2, 4096], got 18446744073709551615");
    expectError(std::string("{") + kCamera +
                    R"(, "objects": [{"mesh": {"type": "sphere", "segments": -9223372036854775808},
                                      "material": )" +
                    kMaterial + "}]}",
                "objects[0].mesh.segments: must be in [3, 8192], got -9223372036854775808");
}

TEST(SceneNumbers, MeshesHaveATriangleBudget) {
    // 2 * 4096 * 4096 triangles would take about 1 GB to build before anything checked them.
    expectError(std::string("{") + kCamera +
                    R"(, "objects": [{"mesh": {"type": "plane", "divisions": 4096}, "material": )" +
                    kMaterial + "}]}",
                "scene.json: objects[0].mesh: the scene's meshes would have 33554432 triangles");
}

TEST(SceneNumbers, DuplicateKeysAndDeepNestingAreRefused) {
    EXPECT_EQ(errorOf(std::string("{") + kCamera + ", " + kCamera + R"(, "objects": []})"),
              "scene.json: camera: duplicate key (the earlier value would be silently replaced)");
    std::string deep = std::string("{") + kCamera + R"(, "objects": [], "ambient": )";
    deep += std::string(100, '[') + std::string(100, ']') + "}";
    expectError(deep, "scene.json: ambient");
    expectError(deep, "nested deeper than 64 levels");
}

TEST(SceneNumbers, ParsedDocumentEqualsNlohmannsOwn) {
    // parseJsonText builds the document from SAX events itself: it must build the same one.
    std::vector<std::string> texts = {
        R"({"a": [1, -2, 3.5, [], {}, [[0], {"b": null}]], "c": {"d": true, "e": "\u00e9"},
            "f": 18446744073709551615, "g": -9223372036854775808, "h": 1e308, "i": [{"j": [1]}]})",
        "[]", "0", "\"x\"", "[[[[1], 2], 3], 4]"};
    // Every scene file, those of assets/scenes/bench/ (texmap bench frames) included.
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(TEXMAP_SOURCE_DIR "/assets/scenes")) {
        if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
        std::ifstream in(entry.path());
        texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    for (const std::string& text : texts) {
        nlohmann::json ours;
        JsonParseFailure failure;
        ASSERT_TRUE(parseJsonText(text, ours, failure)) << failure.message << "\n" << text;
        EXPECT_EQ(ours, nlohmann::json::parse(text)) << text;
        EXPECT_EQ(ours.dump(), nlohmann::json::parse(text).dump()) << text;
    }
}

TEST(SceneNumbers, OverlongImageNameIsAnErrorNotAnException) {
    // std::filesystem's throwing overloads fail with ENAMETOOLONG for a 300-byte file name; the
    // message names that reason (core/file_access.h).
    EXPECT_EQ(
        errorOf(std::string("{") + kCamera + R"(, "objects": [], "environment": {"image": ")" +
                std::string(300, 'b') + "\"}}")
            .rfind("scene.json: environment.image: is not readable: File name too long: ", 0),
        0u);
}

// --- --set overrides -------------------------------------------------------------------------

const std::string kOneObject = withTransform(R"("scale": 1)");

TEST(SceneOverrides, BeyondDoubleIsAnErrorNotAString) {
    EXPECT_EQ(errorOf(kOneObject, {"objects.0.transform.scale=1e400"}),
              "scene.json: --set \"objects.0.transform.scale=1e400\": objects[0].transform.scale: "
              "number out of range (1e400)");
    expectError(kOneObject, "objects[0].transform.translate[1]: number out of range (1e400)",
                {"objects.0.transform.translate=[0, 1e400, 0]"});
    expectError(kOneObject,
                "scene.json: objects[0].transform.scale: number out of range for float32",
                {"objects.0.transform.scale=1e300"});
}

TEST(SceneOverrides, PathsThatDoNotFitTheDocument) {
    // An index beyond the end would have filled the array with nulls (or allocated terabytes).
    expectError(kOneObject,
                "--set \"objects.5.name=x\": objects[5]: index out of range (the array has 1 "
                "elements",
                {"objects.5.name=x"});
    expectError(kOneObject, "objects[100000000000]: index out of range",
                {"objects.100000000000.name=x"});
    expectError(kOneObject, "objects: is an array; \"0~2\" is not an index", {"objects.0~2.x=1"});
    expectError(kOneObject, "objects: is an array; \"01\" is not an index", {"objects.01.name=x"});
    expectError(kOneObject, "camera.position: is an array; \"x\" is not an index",
                {"camera.position.x=1"});
    expectError(kOneObject, "objects[0].mesh: is a string, so it has no key \"type\"",
                {"objects.0.mesh.type=cube"});
    expectError(kOneObject, "--set \"objects..name=x\": empty key", {"objects..name=x"});
    expectError(kOneObject, "--set \"=1\": expected key.path=value", {"=1"});
}

TEST(SceneOverrides, OrdinaryOverridesStillWork) {
    Result<Scene> scene = parseScene(
        kOneObject, "scene.json",
        {"objects.0.material.blend=hard", "objects.0.transform.scale=[1, 2, 3]", "noise.seed=7",
         R"(lights.0={"type": "point", "position": [1, 2, 3]})",
         R"(lights.-={"type": "directional", "direction": [0, -1, 0]})", "materials.a/b.kind=tiles",
         "materials.a/b.size=2", R"(materials.a/b.colors=[[0, 0, 0], [1, 1, 1]])",
         "objects.1.mesh=cube", "objects.1.material=a/b"});
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    EXPECT_EQ(scene->materials[scene->objects[0].material].option("blend"), "hard");
    EXPECT_EQ(scene->objects[0].model[1][1], 2.0);
    EXPECT_EQ(scene->noiseSeed, 7u);
    ASSERT_EQ(scene->lights.size(), 2u);
    EXPECT_EQ(scene->lights[0].kind, LightKind::Point);
    EXPECT_EQ(scene->lights[1].kind, LightKind::Directional);
    ASSERT_EQ(scene->objects.size(), 2u);
    EXPECT_EQ(scene->materials[scene->objects[1].material].name, "a/b");
}

}  // namespace
}  // namespace texmap
