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

INSTANTIATE_TEST_SUITE_P(Rows, BenchScenes, ::testing::ValuesIn(cli::benchRows()),
                         [](const auto& info) {
                             std::string name = info.param.name;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

}  // namespace
}  // namespace texmap
