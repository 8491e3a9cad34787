// Sensitivity (docs/sensitivity.md): each bound rule catches the graded defect of the size stated
// beside it (core/defects.h, GPU side only), with failing pixels inside the pixels the rule widens
// (the texture rule for the shift and the LOD bias; any pixel for the normal tilt, which no rule
// widens for), or the point-value layer (the gain; the tilt on filtering.json). The sizes are the
// smallest that `texmap bench sensitivity` found caught at 160x90 (the table in
// docs/sensitivity.md); each minimum is about half of the count measured there.
#include <gtest/gtest.h>

#include "cli_runner.h"
#include "gpu_fixture.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

constexpr int kWidth = 160, kHeight = 90;
constexpr int kTextureRule = 2;  // BoundRule index of kRuleTexture (frame.h)

struct SensitivityCase {
    const char* defect;
    const char* file;
    int rule;           // the BoundRule index the pixels must fail in, or -1: any pixel
    int minInRule;      // failing pixels inside that rule's pixels, at least (0: not asserted)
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
    const size_t inRule = c.rule < 0 ? s.failing : s.ruleFailing[c.rule];
    std::printf("%s on %s: %zu failing, %zu inside the rule; %s\n", c.defect, c.file, s.failing,
                inRule, formatPointValues(s.point).c_str());
    if (c.minInRule > 0) {
        EXPECT_GE(inRule, size_t(c.minInRule));
    }
    if (c.pointCaught) {
        EXPECT_FALSE(s.point.withinBounds()) << formatPointValues(s.point);
    }
}

INSTANTIATE_TEST_SUITE_P(
    GradedDefects, Sensitivity,
    ::testing::Values(
        // Texture rule, uv shift (measured in-rule failing pixels at 160x90 in the comments).
        SensitivityCase{"uv-shift-0.125-texel", "boxtextured.json", kTextureRule, 5, false,
                        "UvShiftEighthTexelBoxTextured"},  // 11
        SensitivityCase{"uv-shift-0.25-texel", "filtering.json", kTextureRule, 24, false,
                        "UvShiftQuarterTexelFiltering"},  // 48
        SensitivityCase{"uv-shift-1-texel", "filtering.json", kTextureRule, 500, false,
                        "UvShiftOneTexelFiltering"},  // 1005
        SensitivityCase{"uv-shift-1-texel", "globe.json", kTextureRule, 30, false,
                        "UvShiftOneTexelGlobe"},  // 63
        // Texture rule, LOD bias: the spec's scale factor allows up to sqrt(2) times the sum of
        // the derivatives, half a level and more above the exact LOD, so the rule sees a bias of
        // half a level at the earliest (docs/sensitivity.md).
        SensitivityCase{"lod-bias-0.5", "globe.json", kTextureRule, 1, false,
                        "LodBiasHalfGlobe"},  // 2
        SensitivityCase{"lod-bias-1", "filtering.json", kTextureRule, 88, true,
                        "LodBiasOneFiltering"},  // 176, PV
        SensitivityCase{"lod-bias-1", "boxtextured.json", kTextureRule, 130, true,
                        "LodBiasOneBoxTextured"},  // 269, PV
        // Lighting, normal tilt: no bound rule widens for it, so any failing pixel counts.
        SensitivityCase{"normal-tilt-0.5deg", "phong.json", -1, 85, false,
                        "NormalTiltHalfDegreePhong"},  // 171
        SensitivityCase{"normal-tilt-1deg", "globe.json", -1, 28, false,
                        "NormalTiltOneDegreeGlobe"},  // 57
        SensitivityCase{"normal-tilt-1deg", "boxtextured.json", -1, 7, false,
                        "NormalTiltOneDegreeBoxTextured"},  // 14
        SensitivityCase{"normal-tilt-1deg", "filtering.json", -1, 0, true,
                        "NormalTiltOneDegreeFiltering"},  // 0 failing, PV
        // Point-value layer, gain (no pixel fails at these sizes).
        SensitivityCase{"color-gain-0.5pct", "filtering.json", -1, 0, true,
                        "GainHalfPercentFiltering"},
        SensitivityCase{"color-gain-1pct", "phong.json", -1, 0, true, "GainOnePercentPhong"},
        SensitivityCase{"color-gain-4pct", "boxtextured.json", -1, 0, true,
                        "GainFourPercentBoxTextured"}),
    [](const auto& param) { return std::string(param.param.label); });

// The command end to end: its usage, a bad option, and one small scene's tables (a row per
// family; phong.json samples no 2D texture, so the shift and LOD bias rows say n/a).
TEST(SensitivityCommand, PrintsItsUsageAndTheTables) {
    const test::CommandResult help = test::runTexmap("bench sensitivity --help");
    EXPECT_EQ(help.exitCode, 0) << help.output;
    EXPECT_NE(help.output.find("usage: texmap bench sensitivity"), std::string::npos);
    EXPECT_EQ(test::runTexmap("bench sensitivity --size 10").exitCode, 2);
    const test::CommandResult run = test::runTexmap("bench sensitivity phong.json --size 64x36");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    for (const char* family : {"uv shift", "LOD bias", "normal tilt", "colour gain"})
        EXPECT_NE(run.output.find(family), std::string::npos) << family << "\n" << run.output;
    EXPECT_NE(run.output.find("| phong.json | n/a (no 2D texture) |"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("| phong.json | 0 / 0,"), std::string::npos)
        << "the clean frame passes\n"
        << run.output;
}

}  // namespace
}  // namespace texmap
