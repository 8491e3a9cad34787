#include "shaders.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace texmap {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
    std::random_device rd;
    fs::path dir = fs::temp_directory_path() / ("texmap-" + name + "-" + std::to_string(rd()));
    fs::create_directories(dir);
    return dir;
}

void writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

TEST(Shaders, TheProjectShadersCompileForEveryMaterial) {
    ShaderCompiler compiler(TEXMAP_SOURCE_DIR "/shaders", "");
    for (const char* material : {"materials/stripes.glsl", "materials/tiles.glsl"}) {
        auto frag = compiler.compile(
            {"surface.frag.glsl", ShaderStage::Fragment, {}, {{"texmap/material.glsl", material}}});
        ASSERT_TRUE(frag) << frag.error().message;
        EXPECT_EQ(frag->spirv.at(0), 0x07230203u);  // the SPIR-V magic number
    }
    for (const char* file : {"surface.vert.glsl", "background.vert.glsl"}) {
        auto vert = compiler.compile({file, ShaderStage::Vertex, {}, {}});
        ASSERT_TRUE(vert) << vert.error().message;
    }
    auto background = compiler.compile({"background.frag.glsl", ShaderStage::Fragment, {}, {}});
    ASSERT_TRUE(background) << background.error().message;
}

TEST(Shaders, SpirvIsCachedByContent) {
    const fs::path src = tempDir("src"), cache = tempDir("cache");
    writeFile(src / "lib/colour.glsl", "vec3 colour() { return vec3(0.25); }\n");
    writeFile(src / "main.frag.glsl",
              "#version 460\n#include \"lib/colour.glsl\"\nlayout(location = 0) out vec4 o;\n"
              "void main() { o = vec4(colour(), 1.0); }\n");
    ShaderCompiler compiler(src.string(), cache.string());
    const ShaderSource source{"main.frag.glsl", ShaderStage::Fragment, {}, {}};
    auto first = compiler.compile(source);
    ASSERT_TRUE(first) << first.error().message;
    EXPECT_FALSE(first->fromCache);
    EXPECT_TRUE(fs::exists(cache / (first->key + ".spv")));
    auto second = compiler.compile(source);
    ASSERT_TRUE(second);
    EXPECT_TRUE(second->fromCache);
    EXPECT_EQ(second->spirv, first->spirv);
    // Changing an included file changes the key, so the stale SPIR-V is not used.
    writeFile(src / "lib/colour.glsl", "vec3 colour() { return vec3(0.5); }\n");
    auto third = compiler.compile(source);
    ASSERT_TRUE(third);
    EXPECT_FALSE(third->fromCache);
    EXPECT_NE(third->key, first->key);
    EXPECT_NE(third->spirv, first->spirv);
    // So does a define.
    auto defined =
        compiler.compile({"main.frag.glsl", ShaderStage::Fragment, {{"EXTRA", "1"}}, {}});
    ASSERT_TRUE(defined);
    EXPECT_NE(defined->key, third->key);
    fs::remove_all(src);
    fs::remove_all(cache);
}

TEST(Shaders, ErrorsNameTheFileAndLineTheUserWrote) {
    const fs::path src = tempDir("broken");
    writeFile(src / "lib.glsl", "// line 1\n// line 2\nvec3 broken() { return undefinedThing; }\n");
    writeFile(src / "main.frag.glsl",
              "#version 460\n#include \"lib.glsl\"\nlayout(location = 0) out vec4 o;\n"
              "void main() { o = vec4(broken(), 1.0); }\n");
    ShaderCompiler compiler(src.string(), "");
    auto result = compiler.compile({"main.frag.glsl", ShaderStage::Fragment, {}, {}});
    ASSERT_FALSE(result);
    const std::string& message = result.error().message;
    EXPECT_NE(message.find((src / "lib.glsl").string() + ":3"), std::string::npos) << message;
    EXPECT_NE(message.find("undefinedThing"), std::string::npos) << message;
    fs::remove_all(src);
}

TEST(Shaders, MissingSourceOrIncludeIsAnError) {
    const fs::path src = tempDir("missing");
    ShaderCompiler compiler(src.string(), "");
    auto missing = compiler.compile({"nope.frag.glsl", ShaderStage::Fragment, {}, {}});
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("nope.frag.glsl"), std::string::npos);
    writeFile(src / "main.frag.glsl", "#version 460\n#include \"absent.glsl\"\nvoid main() {}\n");
    auto absent = compiler.compile({"main.frag.glsl", ShaderStage::Fragment, {}, {}});
    ASSERT_FALSE(absent);
    EXPECT_NE(absent.error().message.find("absent.glsl"), std::string::npos)
        << absent.error().message;
    fs::remove_all(src);
}

}  // namespace
}  // namespace texmap
