// Sensitivity (docs/sensitivity.md): each bound rule catches the graded defect of the size stated
// beside it (core/defects.h, GPU side only), with failing pixels inside the pixels the rule widens,
// or, for the gain, the point-value layer. The sizes are the smallest that `texmap bench
// sensitivity` found caught at 160x90 (the table in docs/sensitivity.md); each minimum is about
// half of the count measured there.
#include <gtest/gtest.h>

#include "gpu_fixture.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

constexpr int kWidth = 160, kHeight = 90;
constexpr int kTextureRule = 2;  // BoundRule index of kRuleTexture (frame.h)

struct SensitivityCase {
    const char* defect;
    const char* file;
    int minInRule;  // failing pixels inside the texture rule's pixels, at least (0: not asserted)
    bool pointCaught;   // the point-value layer fails (mean or RMSE)
    const char* label;  // names the test
};

void PrintTo(const SensitivityCase& c, std::ostream* os) {
    *os << c.defect << " on " << c.file;
}

class Sensitivity : public test::GpuTest, public ::testing::WithParamInterface<SensitivityCase> {};

TEST_P(Sensitivity, TheStatedSizeIsCaught) {
    const SensitivityCase& c = GetParam();
    auto scene = loadScene(test::scenePath(c.file));
    ASSERT_TRUE(scene) << scene.error().message;
    auto ref = test::renderReference(ctx(), *scene, kWidth, kHeight, 1, RenderPath::Raster);
    ASSERT_TRUE(ref) << ref.error().message;
    auto clean = test::compareGpuFrame(ctx(), compiler(), *scene, *ref, 1);
    ASSERT_TRUE(clean) << clean.error().message;
    ASSERT_EQ(clean->stats.failing, 0u) << "the clean frame must pass for the defect to mean much";
    RendererOptions options;
    options.defects = {c.defect};
    auto result = test::compareGpuFrame(ctx(), compiler(), *scene, *ref, 1, options);
    ASSERT_TRUE(result) << result.error().message;
    const CompareStats& s = result->stats;
    std::printf("%s on %s: %zu failing, %zu inside the texture rule; %s\n", c.defect, c.file,
                s.failing, s.ruleFailing[kTextureRule], formatPointValues(s.point).c_str());
    if (c.minInRule > 0) EXPECT_GE(s.ruleFailing[kTextureRule], size_t(c.minInRule));
    if (c.pointCaught) EXPECT_FALSE(s.point.withinBounds()) << formatPointValues(s.point);
}

INSTANTIATE_TEST_SUITE_P(
    GradedDefects, Sensitivity,
    ::testing::Values(
        // Texture rule, uv shift (measured in-rule failing pixels at 160x90 in the comments).
        SensitivityCase{"uv-shift-0.125-texel", "boxtextured.json", 5, false,
                        "UvShiftEighthTexelBoxTextured"},  // 11
        SensitivityCase{"uv-shift-0.25-texel", "filtering.json", 24, false,
                        "UvShiftQuarterTexelFiltering"},  // 48
        SensitivityCase{"uv-shift-1-texel", "filtering.json", 500, false,
                        "UvShiftOneTexelFiltering"},  // 1005
        SensitivityCase{"uv-shift-1-texel", "globe.json", 30, false, "UvShiftOneTexelGlobe"},  // 63
        // Texture rule, LOD bias: the spec's scale factor allows up to sqrt(2) times the sum of
        // the derivatives, half a level and more above the exact LOD, so the rule sees a bias of
        // half a level at the earliest (docs/sensitivity.md).
        SensitivityCase{"lod-bias-0.5", "globe.json", 1, false, "LodBiasHalfGlobe"},  // 2
        SensitivityCase{"lod-bias-1", "filtering.json", 88, true,
                        "LodBiasOneFiltering"},  // 176, PV
        SensitivityCase{"lod-bias-1", "boxtextured.json", 130, true,
                        "LodBiasOneBoxTextured"},  // 269, PV
        // Point-value layer, gain (no pixel fails at these sizes).
        SensitivityCase{"color-gain-0.5pct", "filtering.json", 0, true, "GainHalfPercentFiltering"},
        SensitivityCase{"color-gain-1pct", "phong.json", 0, true, "GainOnePercentPhong"},
        SensitivityCase{"color-gain-4pct", "boxtextured.json", 0, true,
                        "GainFourPercentBoxTextured"}),
    [](const ::testing::TestParamInfo<SensitivityCase>& info) { return info.param.label; });

}  // namespace
}  // namespace texmap
