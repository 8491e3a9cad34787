// Displacement mapping on the GPU (validation on) beside the CPU reference, which ray-casts the
// refined, displaced mesh it builds itself in double precision (reference/displacement.h) from
// the pattern both share (core/displacement.h):
// - displacement.json (bump beside displacement of the same height map, and a noise
//   displacement by the compute refinement) matches the reference; so does the tessellated
//   sphere refined by compute instead;
// - the silhouette really moves: the displaced sphere covers pixels the bumped one does not;
// - levels 0, NaN and 1e9 are clamped (to 1, 1 and 64) and leave no hole;
// - the crack sabotage (shared vertices moved along their triangles' face normals) fails;
// - what a scene does not displace builds nothing of it, read from the object registry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cli_runner.h"
#include "core/displacement.h"
#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu_fixture.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

using test::countNan;
using test::scenePath;

size_t covered(const Frame& f) {
    return size_t(
        std::count_if(f.coverage.begin(), f.coverage.end(), [](uint8_t c) { return c != 0; }));
}

void printStats(const std::string& what, const CompareStats& stats) {
    std::printf("%s\n%s\n", what.c_str(), formatStats(stats, CompareOptions{}).c_str());
}

void expectWithin(const test::SceneComparison& result, const std::string& name, size_t budget) {
    if (result.stats.failing > budget) {
        auto dir = writeComparisonImages(test::testOutputDir("displacement/" + name), result.actual,
                                         result.expected, result.diff);
        ADD_FAILURE() << result.stats.failing << " pixels outside tolerance (budget " << budget
                      << "); images in " << (dir ? *dir : "(could not write)");
    }
}

class DisplacementGpu : public test::GpuTest {
  protected:
    Result<test::SceneComparison> compare(const Scene& scene, const RendererOptions& options = {},
                                          int width = 320, int height = 180) {
        return test::compareWithReference(ctx(), compiler(), scene, width, height, 1, options);
    }
};

// The spec leaves the triangles between the tessellator's rings to the implementation
// (core/displacement.h): where lavapipe's diagonals differ from the reference's, a thin sliver
// of the displaced surface is a little higher or lower. The budget for the tessellated sphere:
// 1% of its covered pixels (measured when written: see the README, "Displacement mapping").
size_t tessellationBudget(const Frame& f) {
    return covered(f) / 100;
}

TEST_F(DisplacementGpu, SceneMatchesReference) {
    auto scene = loadScene(scenePath("displacement.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = compare(*scene);
    ASSERT_TRUE(result) << result.error().message;
    printStats("displacement.json 320x180", result->stats);
    EXPECT_EQ(countNan(result->actual.rgba), 0u);
    expectWithin(*result, "scene", tessellationBudget(result->actual));
    // The scene tests' other two checks (scene_test.cpp): the GPU covers what the reference sees
    // within the silhouette allowance, and at most 0.5% of the pixels have an interval wider
    // than 10/255.
    const CompareStats& s = result->stats;
    EXPECT_LE(std::abs(double(s.coveredActual) - double(s.coveredExpected)),
              double(s.silhouettePixels));
    EXPECT_LE(100.0 * double(s.intervalsWiderThan[2]) / (320.0 * 180.0), 0.5);
}

// The same scene with every displacement refined by the compute pass: the refined mesh is the
// reference's topology exactly, so no budget.
TEST_F(DisplacementGpu, ComputeRefinementMatchesReferenceExactly) {
    auto scene = loadScene(scenePath("displacement.json"),
                           {"materials.displaced.displacement.method=compute"});
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = compare(*scene);
    ASSERT_TRUE(result) << result.error().message;
    printStats("displacement.json, all by compute, 320x180", result->stats);
    expectWithin(*result, "compute", 0);
}

// The displaced sphere's silhouette is not the bumped sphere's: with amount 0 the refined sphere
// covers what the base does; with the scene's amount it covers more (the domes stand out).
TEST_F(DisplacementGpu, SilhouetteMovesWithTheAmount) {
    const std::vector<std::string> alone = {"objects.0.transform.translate=[-20, 0, 0]",
                                            "objects.2.transform.translate=[20, 0, 0]"};
    std::vector<std::string> flat = alone;
    flat.push_back("materials.displaced.displacement.amount=0");
    auto displaced = loadScene(scenePath("displacement.json"), alone);
    auto undisplaced = loadScene(scenePath("displacement.json"), flat);
    ASSERT_TRUE(displaced && undisplaced);
    auto a = compare(*displaced, {}, 160, 90);
    auto b = compare(*undisplaced, {}, 160, 90);
    ASSERT_TRUE(a && b);
    const size_t moved = covered(a->actual), base = covered(b->actual);
    std::printf("covered pixels: displaced %zu, amount 0 %zu\n", moved, base);
    // 0.18 of dome height on a unit sphere: the outline grows by several pixels all round.
    EXPECT_GT(moved, base + base / 20);
    expectWithin(*a, "silhouette", tessellationBudget(a->actual));
    expectWithin(*b, "silhouette-flat", tessellationBudget(b->actual));
}

// Levels the spec would discard (0, NaN) or clamp (1e9): drawn at 1, 1 and 64, each like the
// reference at that level, with no hole; 0 and NaN give the frame level 1 gives.
TEST_F(DisplacementGpu, LevelsZeroNanAndHugeAreClampedWithoutHoles) {
    const std::string json = R"({
      "camera": {"position": [0, 0.3, 3.4]},
      "objects": [{"mesh": {"type": "sphere", "rings": 4, "segments": 8},
                   "material": {"kind": "stripes", "width": 1, "colors": [[0.8,0.7,0.6],[0.8,0.7,0.6]],
                                "bump": {"source": "noise", "scale": 2, "strength": 0.2},
                                "displacement": {"amount": 0.3, "level": 1}}}],
      "lights": [{"type": "directional", "direction": [-0.5, -0.7, -1]}],
      "ambient": [0.1, 0.1, 0.1]})";
    auto scene = parseScene(json, test::testOutputDir("displacement") + "/levels.json");
    ASSERT_TRUE(scene) << scene.error().message;
    std::vector<Frame> frames;
    for (double level : {1.0, 0.0, std::numeric_limits<double>::quiet_NaN(), 1e9}) {
        SCOPED_TRACE("level " + std::to_string(level));
        scene->materials[0].surface.displacement.level = level;
        auto result = compare(*scene, {}, 160, 120);
        ASSERT_TRUE(result) << result.error().message;
        printStats("level " + std::to_string(level) + " (drawn at " +
                       std::to_string(displacementLevel(level)) + ")",
                   result->stats);
        EXPECT_GT(covered(result->actual), 3000u);
        EXPECT_EQ(countNan(result->actual.rgba), 0u);
        expectWithin(*result, "level", tessellationBudget(result->actual));
        frames.push_back(result->actual);
    }
    EXPECT_EQ(frames[0].rgba, frames[1].rgba) << "level 0 is not drawn as level 1";
    EXPECT_EQ(frames[0].rgba, frames[2].rgba) << "level NaN is not drawn as level 1";
    EXPECT_NE(frames[0].rgba, frames[3].rgba);
}

// The crack sabotage: each triangle moves its copies of shared vertices along its own face
// normal, so neighbouring patches part and the background shows through the cracks.
TEST_F(DisplacementGpu, FaceNormalDisplacementCracksAndFails) {
    auto scene = loadScene(
        scenePath("displacement.json"),
        {"objects.0.transform.translate=[-20, 0, 0]", "objects.2.transform.translate=[20, 0, 0]"});
    ASSERT_TRUE(scene) << scene.error().message;
    RendererOptions sabotage;
    sabotage.defects = {"displace-face-normal"};
    auto good = compare(*scene, {}, 160, 90);
    auto bad = compare(*scene, sabotage, 160, 90);
    ASSERT_TRUE(good && bad);
    std::printf(
        "defect displace-face-normal: %zu failing pixels (%zu without it), covered %zu "
        "vs %zu\n",
        bad->stats.failing, good->stats.failing, covered(bad->actual), covered(good->actual));
    // About half of what was measured when written (291 failing, 0 without the defect).
    EXPECT_EQ(good->stats.failing, 0u);
    EXPECT_GE(bad->stats.failing, 145u) << "the defect went unnoticed";
}

std::vector<std::string> labels(Context& ctx, ShaderCompiler& compiler, const Scene& scene) {
    const uint64_t mark = ctx.objects().mark();
    std::vector<std::string> out;
    auto renderer = Renderer::create(ctx, compiler, scene);
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return out;
    for (const RegisteredObject& o : ctx.objects().since(mark))
        if (o.alive) out.push_back(std::string(objectTypeName(o.type)) + ": " + o.label);
    return out;
}

bool anyContains(const std::vector<std::string>& list, const std::string& text) {
    return std::any_of(list.begin(), list.end(),
                       [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

TEST_F(DisplacementGpu, WhatIsNotDisplacedBuildsNothingOfIt) {
    auto bump = loadScene(scenePath("bump.json"));
    auto both = loadScene(scenePath("displacement.json"));
    auto tessellatedOnly =
        loadScene(scenePath("displacement.json"), {"objects.2.material=bump-only"});
    auto computeOnly = loadScene(scenePath("displacement.json"), {"objects.1.material=bump-only"});
    ASSERT_TRUE(bump && both && tessellatedOnly && computeOnly);
    const auto none = labels(ctx(), compiler(), *bump);
    EXPECT_FALSE(anyContains(none, "(tessellated)"));
    EXPECT_FALSE(anyContains(none, "refined"));
    EXPECT_FALSE(anyContains(none, "displacement"));
    const auto all = labels(ctx(), compiler(), *both);
    EXPECT_TRUE(anyContains(all, "pipeline: surface/stripes (tessellated)"));
    EXPECT_TRUE(anyContains(all, "buffer: refined vertices of noise-displaced"));
    EXPECT_TRUE(anyContains(all, "pipeline: displacement refinement"));
    const auto tessellated = labels(ctx(), compiler(), *tessellatedOnly);
    EXPECT_TRUE(anyContains(tessellated, "(tessellated)"));
    EXPECT_FALSE(anyContains(tessellated, "refined"));
    EXPECT_FALSE(anyContains(tessellated, "displacement refinement"));
    const auto computed = labels(ctx(), compiler(), *computeOnly);
    EXPECT_FALSE(anyContains(computed, "(tessellated)"));
    EXPECT_TRUE(anyContains(computed, "refined vertices"));
}

// A reload that starts or stops tessellating changes every pass's stage mask (push constants and
// the shared set-0 bindings, render_feature.h's passStagesFor): nothing is kept, and the frames
// are those of fresh renderers, with no validation message either way.
TEST_F(DisplacementGpu, ReloadIntoAndOutOfTessellationMatchesFreshRenderers) {
    auto bump = loadScene(scenePath("bump.json"));
    auto displaced = loadScene(scenePath("displacement.json"));
    ASSERT_TRUE(bump && displaced);
    auto fresh = [&](const Scene& scene) -> Result<Frame> {
        TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> r, Renderer::create(ctx(), compiler(), scene));
        return captureFrame(*r, {96, 54, 1});
    };
    auto renderer = Renderer::create(ctx(), compiler(), *bump);
    ASSERT_TRUE(renderer) << renderer.error().message;
    auto into = (*renderer)->reload(*displaced);
    ASSERT_TRUE(into) << into.error().message;
    EXPECT_TRUE(into->kept.empty());
    auto a = captureFrame(**renderer, {96, 54, 1});
    auto b = fresh(*displaced);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->rgba, b->rgba);
    auto outOf = (*renderer)->reload(*bump);
    ASSERT_TRUE(outOf) << outOf.error().message;
    EXPECT_TRUE(outOf->kept.empty());
    auto c = captureFrame(**renderer, {96, 54, 1});
    auto d = fresh(*bump);
    ASSERT_TRUE(c && d);
    EXPECT_EQ(c->rgba, d->rgba);
}

// One device, the scenes one after another (as `texmap bench report` sweeps them): the
// tessellated pipeline of displacement.json after degenerate.json's, then every example scene.
TEST_F(DisplacementGpu, TessellatedPipelineAfterOtherScenesOnOneDevice) {
    for (const char* file :
         {"degenerate.json", "displacement.json", "boxtextured.json", "displacement.json"}) {
        SCOPED_TRACE(file);
        auto scene = loadScene(scenePath(file));
        ASSERT_TRUE(scene) << scene.error().message;
        auto renderer = Renderer::create(ctx(), compiler(), *scene);
        ASSERT_TRUE(renderer) << renderer.error().message;
        auto frame = captureFrame(**renderer, {64, 36, 1});
        ASSERT_TRUE(frame) << frame.error().message;
    }
}

// `texmap explain` reports the refined surface: per displaced material and mesh, its vertices and
// triangles, and the memory the compute refinement keeps (the tessellator's are never stored).
TEST(DisplacementCli, ExplainReportsRefinedCountsAndMemory) {
    const test::CommandResult run =
        test::runTexmap("explain '" + scenePath("displacement.json") + "'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    // The 16 x 32 sphere's 960 triangles, each refined into the level-8 pattern's
    // 6 (7 + 5 + 3 + 1) = 96.
    const size_t vertices = refineTopology(makeUvSphere(16, 32), 8).vertices.size();
    const std::string counts = "8 " + std::string(10 - std::to_string(vertices).size(), ' ') +
                               std::to_string(vertices) + "      92160";
    EXPECT_NE(run.output.find("tessellation     " + counts + "            0"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("(generated each frame, not stored)"), std::string::npos);
    // Compute: 48-byte vertices, 4-byte indices, 32-byte source records and the base copy.
    const size_t stored = 48 * vertices + 12 * 92160 + 32 * vertices + 48 * 561;
    EXPECT_NE(run.output.find("compute          " + counts + " " +
                              std::string(12 - std::to_string(stored).size(), ' ') +
                              std::to_string(stored)),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("pass: displacement refinement (compute"), std::string::npos);
}

}  // namespace
}  // namespace texmap
