// A path given as an input file names why it cannot be read (core/file_access.h), at every place
// that opens a file by name: a folder is "is a directory", never "file not found".
#include "core/file_access.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/frame.h"
#include "core/gltf_model.h"
#include "core/scene.h"
#include "core/texture_image.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

// A fresh folder with a sub-folder "folder.png" (a directory named like an input file).
class FileAccess : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("texmap-file-access-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "folder.png");
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name), std::ios::binary) << text;
        return path(name);
    }
    // The error of a scene (written to the folder) that uses `folder` where a file belongs.
    std::string sceneError(const std::string& text) const {
        auto scene = loadScene(write("s.json", text));
        return scene ? std::string("(loaded)") : scene.error().message;
    }
    fs::path dir_;
};

TEST_F(FileAccess, NamesTheReason) {
    EXPECT_EQ(unreadableFileReason(path("absent.png")), "file not found");
    EXPECT_EQ(unreadableFileReason(path("folder.png")), "is a directory");
    ASSERT_EQ(::mkfifo(path("fifo.png").c_str(), 0600), 0);
    EXPECT_EQ(unreadableFileReason(path("fifo.png")), "is not a regular file");
    const std::string file = write("file.png", "x");
    EXPECT_EQ(unreadableFileReason(file), std::nullopt);
    // A link to the folder is the folder; a dangling link is nothing.
    fs::create_symlink(path("folder.png"), path("link.png"));
    EXPECT_EQ(unreadableFileReason(path("link.png")), "is a directory");
    fs::create_symlink(path("absent.png"), path("dangling.png"));
    EXPECT_EQ(unreadableFileReason(path("dangling.png")), "file not found");
}

TEST_F(FileAccess, AFileWithoutReadPermissionIsNotReadable) {
    const std::string file = write("locked.png", "x");
    ASSERT_EQ(::chmod(file.c_str(), 0), 0);
    // root opens it anyway (CAP_DAC_OVERRIDE): then there is nothing to see here.
    if (std::ifstream(file).good())
        GTEST_SKIP() << "running as root (CAP_DAC_OVERRIDE): a file without read permission is "
                        "still readable, so the refusal cannot be provoked";
    const auto why = unreadableFileReason(file);
    ASSERT_TRUE(why.has_value());
    EXPECT_EQ(why->rfind("is not readable: ", 0), 0u) << *why;
}

TEST_F(FileAccess, EveryInputFileSaysADirectoryIsADirectory) {
    const std::string folder = path("folder.png");
    const std::string camera = R"("camera": {"position": [0, 0, 3]})";
    // The scene file itself.
    {
        auto scene = loadScene(folder);
        ASSERT_FALSE(scene);
        EXPECT_EQ(scene.error().message, folder + ": cannot open scene file: is a directory");
    }
    // An image material's file.
    EXPECT_NE(
        sceneError(
            "{" + camera +
            R"(, "objects": [{"mesh": "plane", "material": {"kind": "image", "file": "folder.png"}}]})")
            .find("objects[0].material.file: is a directory: " + folder),
        std::string::npos);
    // A bump map.
    EXPECT_NE(
        sceneError(
            "{" + camera +
            R"(, "objects": [{"mesh": "plane", "material": {"kind": "stripes", "lighting": "blinn-phong", "bump": {"source": "map", "file": "folder.png"}}}]})")
            .find("bump.file: is a directory: " + folder),
        std::string::npos);
    // The environment panorama (an HDR or EXR image).
    EXPECT_NE(
        sceneError("{" + camera + R"(, "objects": [], "environment": {"image": "folder.png"}})")
            .find("environment.image: is a directory: " + folder),
        std::string::npos);
    // A glTF model named by the scene, and the model loader itself.
    EXPECT_NE(sceneError("{" + camera + R"(, "objects": [{"mesh": {"gltf": "folder.png"}}]})")
                  .find("objects[0].mesh.gltf: is a directory: " + folder),
              std::string::npos);
    {
        auto model = loadGltfModel(folder);
        ASSERT_FALSE(model);
        EXPECT_EQ(model.error().message, folder + ": is a directory");
    }
    // A glTF buffer's file next to the model.
    fs::create_directories(path("model.bin"));
    const std::string model = write(
        "model.gltf",
        R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4, "uri": "model.bin"}]})");
    {
        auto loaded = loadGltfModel(model);
        ASSERT_FALSE(loaded);
        EXPECT_NE(loaded.error().message.find("buffers[0].uri: \"model.bin\": is a directory (next "
                                              "to the model: " +
                                              path("model.bin") + ")"),
                  std::string::npos)
            << loaded.error().message;
    }
    // A glTF image's file next to the model (the triangle's positions in a data: URI).
    {
        const std::string positions =
            "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";  // (0,0,0) (1,0,0) (0,1,0)
        const std::string textured = write("textured.gltf",
                                           R"({"asset": {"version": "2.0"},
                "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,)" +
                                               positions + R"("}],
                "bufferViews": [{"buffer": 0, "byteLength": 36}],
                "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                               "min": [0, 0, 0], "max": [1, 1, 0]}],
                "images": [{"uri": "folder.png"}], "textures": [{"source": 0}],
                "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
                "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
        auto loaded = loadGltfModel(textured);
        ASSERT_FALSE(loaded);
        EXPECT_NE(loaded.error().message.find("images[0] \"folder.png\": is a directory (next to "
                                              "the model: " +
                                              folder + ")"),
                  std::string::npos)
            << loaded.error().message;
    }
    // An image read as a frame (texmap compare) or as a texture.
    {
        auto frame = readFrame(folder);
        ASSERT_FALSE(frame);
        EXPECT_EQ(frame.error().message, folder + ": cannot open image: is a directory");
        auto texture = loadTextureImage(folder, ColorRole::Color);
        ASSERT_FALSE(texture);
        EXPECT_EQ(texture.error().message, folder + ": cannot open image: is a directory");
    }
}

}  // namespace
}  // namespace texmap
