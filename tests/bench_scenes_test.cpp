// The scenes `texmap bench frames` times (tools/texmap/bench_rows.h: each row's scene with its
// overrides) match the CPU reference, so the fast paths the benchmark measures (the lighting
// loop over specialization constants, stripes of one colour left out, culled back faces) draw
// the right picture. The empty row has no objects: its frame is the background alone.
#include <gtest/gtest.h>

#include "../tools/texmap/bench_rows.h"
#include "core/scene.h"
#include "gpu_fixture.h"
#include "scene_comparison.h"

namespace texmap::cli {
// Found by argument-dependent lookup, so in Row's namespace: gtest then names the row.
void PrintTo(const Row& row, std::ostream* os) {
    *os << row.name;
}
}  // namespace texmap::cli

namespace texmap {
namespace {

class BenchScenes : public test::GpuTest, public ::testing::WithParamInterface<cli::Row> {};

// The row's name with every character but letters and digits as '_' (a test name, a folder).
std::string identifier(const cli::Row& row) {
    std::string name = row.name;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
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
        auto dir = writeComparisonImages(test::testOutputDir("bench_scenes/" + identifier(row)),
                                         result->actual, result->expected, result->diff);
        ADD_FAILURE() << result->stats.failing << " failing pixels; images in "
                      << (dir ? *dir : "(could not write)");
    }
}

// The texture rows light the cube per vertex, as glmark2's texture benchmark does
// (light-basic.vert): on a cube, whose faces are flat with one normal per face, under a directional
// light, that is the picture per-fragment lighting gives, which this checks.
class BenchScenesShading : public test::GpuTest {
  protected:
    const std::string file_ =
        std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/bench/cube_texture.json";

    // Pixels over the comparison's threshold between the cube lit per vertex (as in the file)
    // and per fragment, both with `overrides`.
    Result<size_t> gouraudAgainstPhong(const std::vector<std::string>& overrides) {
        std::vector<std::string> perFragment = overrides;
        perFragment.push_back("materials.crate.shading=phong");
        Frame frames[2];
        for (int i = 0; i < 2; ++i) {
            TEXMAP_TRY_ASSIGN(Scene scene, loadScene(file_, i == 0 ? overrides : perFragment));
            const ShadingRate expected = i == 0 ? ShadingRate::PerVertex : ShadingRate::PerFragment;
            if (scene.materials[0].surface.shading != expected)
                return makeError("the override did not set the shading rate");
            TEXMAP_TRY_ASSIGN(auto renderer, Renderer::create(ctx(), compiler(), scene));
            TEXMAP_TRY_ASSIGN(frames[i], captureFrame(*renderer, {320, 240, 1}));
        }
        TEXMAP_TRY_ASSIGN(CompareStats stats,
                          compareFrames(frames[0], frames[1], CompareOptions{}));
        return stats.failing;
    }
};

TEST_F(BenchScenesShading, GouraudCubeIsThePerFragmentCube) {
    auto differing = gouraudAgainstPhong({});
    ASSERT_TRUE(differing) << differing.error().message;
    EXPECT_EQ(*differing, 0u);
    // The check can fail: under a point light near the cube, n.L and the falloff vary across
    // each face, and interpolating them from the corners is another picture.
    auto nearLight = gouraudAgainstPhong(
        {"lights.0={\"type\": \"point\", \"position\": [0.5, 0.8, 2.2], \"intensity\": 3}"});
    ASSERT_TRUE(nearLight) << nearLight.error().message;
    std::printf("point light near the cube: %zu pixels differ\n", *nearLight);
    EXPECT_GT(*nearLight, 1000u);
}

INSTANTIATE_TEST_SUITE_P(Rows, BenchScenes, ::testing::ValuesIn(cli::benchRows()),
                         [](const auto& info) { return identifier(info.param); });

}  // namespace
}  // namespace texmap
