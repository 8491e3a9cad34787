// Every example scene rendered on the GPU (validation on) and by the CPU reference, compared with
// the stated tolerance (README, "Tolerances"). On failure the actual, expected and diff images are
// written to build/test-output/scene/<name>/ and the message says where.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/compare.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "gpu/renderer.h"
#include "gpu_fixture.h"
#include "reference/reference.h"

namespace texmap {
namespace {

struct SceneCase {
    const char* file;
    int width, height, samplesPerAxis;
    std::vector<std::string> overrides = {};  // --set values, e.g. a filter mode
    const char* label = "";
};

void PrintTo(const SceneCase& c, std::ostream* os) {
    *os << c.file << " " << c.width << "x" << c.height << " k=" << c.samplesPerAxis << " "
        << c.label;
}

class SceneMatchesReference : public test::GpuTest,
                              public ::testing::WithParamInterface<SceneCase> {};

TEST_P(SceneMatchesReference, WithinTolerance) {
    const SceneCase& c = GetParam();
    const std::string path = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + c.file;
    auto scene = loadScene(path, c.overrides);
    ASSERT_TRUE(scene) << scene.error().message;

    auto renderer = Renderer::create(ctx(), compiler(), *scene);
    ASSERT_TRUE(renderer) << renderer.error().message;
    auto actual = (*renderer)->render({c.width, c.height, c.samplesPerAxis});
    ASSERT_TRUE(actual) << actual.error().message;

    Frame environment;
    reference::Options options;
    options.width = c.width;
    options.height = c.height;
    options.samplesPerAxis = c.samplesPerAxis;
    // The rasterizer snaps vertices to 2^-subPixelPrecisionBits of a pixel; allow 4 times that.
    options.positionTolerance = 4.0 / double(1u << ctx().limits().subPixelPrecisionBits);
    options.subTexelPrecisionBits = int(ctx().limits().subTexelPrecisionBits);
    options.mipmapPrecisionBits = int(ctx().limits().mipmapPrecisionBits);
    if (!scene->environment.image.empty()) {
        auto image = loadTextureImage(scene->environment.image, ColorRole::Color);
        ASSERT_TRUE(image) << image.error().message;
        environment = textureToLinearFrame(*image);
        options.environment = &environment;
    }
    auto expected = reference::render(*scene, options);
    ASSERT_TRUE(expected) << expected.error().message;

    CompareOptions compare;  // 2/255 on the sRGB-encoded value; either side at discontinuities
    Frame diff;
    auto stats = compareFrames(*actual, *expected, compare, &diff);
    ASSERT_TRUE(stats) << stats.error().message;
    std::printf("%s %s %dx%d k=%d\n%s\n", c.file, c.label, c.width, c.height, c.samplesPerAxis,
                formatStats(*stats, compare).c_str());
    if (stats->failing > 0) {
        const std::string name = std::filesystem::path(c.file).stem().string() +
                                 (*c.label ? std::string("_") + c.label : std::string()) + "_" +
                                 std::to_string(c.width) + "x" + std::to_string(c.height) + "_k" +
                                 std::to_string(c.samplesPerAxis);
        auto dir =
            writeComparisonImages(test::testOutputDir("scene/" + name), *actual, *expected, diff);
        ADD_FAILURE() << stats->failing << " pixels outside tolerance; images in "
                      << (dir ? *dir : "(could not write: " + dir.error().message + ")");
    }
    // A frame that came out empty would match an empty reference: make sure something was drawn.
    EXPECT_LT(stats->discontinuityPixels, size_t(c.width) * c.height / 2);
}

INSTANTIATE_TEST_SUITE_P(
    ExampleScenes, SceneMatchesReference,
    ::testing::Values(
        SceneCase{"default.json", 320, 180, 1}, SceneCase{"stripes_hard.json", 320, 180, 1},
        SceneCase{"stripes_smooth.json", 320, 180, 1}, SceneCase{"tiles.json", 320, 180, 1},
        SceneCase{"stripes_hard.json", 160, 90, 2}, SceneCase{"default.json", 640, 360, 1},
        SceneCase{"noise.json", 320, 180, 1}, SceneCase{"marble_wood.json", 320, 180, 1},
        SceneCase{"noise_far.json", 320, 180, 1}, SceneCase{"environment.json", 320, 180, 1},
        SceneCase{"filtering.json", 320, 180, 1, {}, "trilinear"},
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.filter=nearest", "materials.carved.filter=nearest"},
                  "nearest"},
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.filter=bilinear", "materials.floor.wrap=mirror"},
                  "bilinear_mirror"},
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.lookup=lecture", "materials.floor.mipmaps=false",
                   "materials.floor.filter=bilinear"},
                  "lecture_level0"},
        // The lecture's lookup with a mip chain in a scene: see texture_materials.cpp.
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.lookup=lecture", "materials.floor.mipmaps=false",
                   "materials.floor.filter=nearest"},
                  "lecture_nearest_level0"}),
    [](const auto& param) {
        const std::string label = param.param.label;
        std::string name =
            std::filesystem::path(param.param.file).stem().string() +
            (label.empty() ? "" : "_" + label) + "_" + std::to_string(param.param.width) + "x" +
            std::to_string(param.param.height) + "_k" + std::to_string(param.param.samplesPerAxis);
        return name;
    });

}  // namespace
}  // namespace texmap
