// The scenes `texmap bench frames` times (tools/texmap/bench_rows.h: each row's scene with its
// overrides) match the CPU reference, so the fast paths the benchmark measures (the lighting
// loop over specialization constants, stripes of one colour left out, culled back faces) draw
// the right picture. The empty row has no objects: its frame is the background alone.
#include <gtest/gtest.h>

#include "../tools/texmap/bench_rows.h"
#include "core/scene.h"
#include "gpu_fixture.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

class BenchScenes : public test::GpuTest, public ::testing::WithParamInterface<cli::Row> {};

void PrintTo(const cli::Row& row, std::ostream* os) {
    *os << row.name;
}

TEST_P(BenchScenes, MatchReference) {
    const cli::Row& row = GetParam();
    auto scene = loadScene(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/bench/" + row.file,
                           row.overrides);
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 240, 1);
    ASSERT_TRUE(result) << result.error().message;
    std::printf("%s: %s\n", row.name, formatStats(result->stats, CompareOptions{}).c_str());
    if (result->stats.failing > 0) {
        std::string name = row.name;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        auto dir = writeComparisonImages(test::testOutputDir("bench_scenes/" + name),
                                         result->actual, result->expected, result->diff);
        ADD_FAILURE() << result->stats.failing << " failing pixels; images in "
                      << (dir ? *dir : "(could not write)");
    }
}

// The texture rows light the cube per vertex, as glmark2's texture benchmark does
// (light-basic.vert): on a cube, whose faces are flat with one normal per face, under a directional
// light, that is the picture per-fragment lighting gives, which this checks.
class BenchScenesShading : public test::GpuTest {};

TEST_F(BenchScenesShading, GouraudCubeIsThePerFragmentCube) {
    const std::string file =
        std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/bench/cube_texture.json";
    auto gouraud = loadScene(file, {});
    auto phong = loadScene(file, {"materials.crate.shading=phong"});
    ASSERT_TRUE(gouraud && phong);
    ASSERT_EQ(gouraud->materials[0].surface.shading, ShadingRate::PerVertex);
    ASSERT_EQ(phong->materials[0].surface.shading, ShadingRate::PerFragment);
    auto a = Renderer::create(ctx(), compiler(), *gouraud);
    auto b = Renderer::create(ctx(), compiler(), *phong);
    ASSERT_TRUE(a && b);
    auto fa = captureFrame(**a, {320, 240, 1});
    auto fb = captureFrame(**b, {320, 240, 1});
    ASSERT_TRUE(fa && fb);
    auto stats = compareFrames(*fa, *fb, CompareOptions{});
    ASSERT_TRUE(stats) << stats.error().message;
    EXPECT_EQ(stats->failing, 0u) << formatStats(*stats, CompareOptions{});

    // The check can fail: under a point light near the cube, n.L and the falloff vary across
    // each face, and interpolating them from the corners is another picture.
    const std::string nearLight =
        "lights.0={\"type\": \"point\", \"position\": [0.5, 0.8, 2.2], \"intensity\": 3}";
    auto gouraudNear = loadScene(file, {nearLight});
    auto phongNear = loadScene(file, {nearLight, "materials.crate.shading=phong"});
    ASSERT_TRUE(gouraudNear && phongNear);
    auto c = Renderer::create(ctx(), compiler(), *gouraudNear);
    auto d = Renderer::create(ctx(), compiler(), *phongNear);
    ASSERT_TRUE(c && d);
    auto fc = captureFrame(**c, {320, 240, 1});
    auto fd = captureFrame(**d, {320, 240, 1});
    ASSERT_TRUE(fc && fd);
    auto near = compareFrames(*fc, *fd, CompareOptions{});
    ASSERT_TRUE(near) << near.error().message;
    std::printf("point light near the cube: %zu pixels differ\n", near->failing);
    EXPECT_GT(near->failing, 1000u);
}

INSTANTIATE_TEST_SUITE_P(Rows, BenchScenes, ::testing::ValuesIn(cli::benchRows()),
                         [](const auto& info) {
                             std::string name = info.param.name;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

}  // namespace
}  // namespace texmap
