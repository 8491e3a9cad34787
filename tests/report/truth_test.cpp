// The report's truth against the points it judges (issue 26): a truth finer than every point, on
// none of their sample positions, and points whose error the truth cannot resolve marked so and
// kept off the Pareto front. The positions are checked as the renderers place them: the
// reference's from the offsets render() traces, the GPU's from Vulkan's rule for the capture's
// k-times larger image (its pixel centres), written out here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/scene.h"
#include "reference/reference.h"
#include "report_error.h"
#include "report_output.h"
#include "report_plan.h"
#include "report_reference.h"

namespace texmap::report {
namespace {

namespace fs = std::filesystem;

// A capture at k samples per axis renders a (k w) x (k h) image and box-filters k x k blocks
// (gpu/capture.h); Vulkan samples each pixel of that image at its centre, (X + 0.5, Y + 0.5),
// so pixel x of the output is sampled at (k x + i + 0.5) / k = x + (i + 0.5) / k.
std::vector<glm::dvec2> capturePositions(int k) {
    std::vector<glm::dvec2> out;
    for (int Y = 0; Y < k; ++Y)
        for (int X = 0; X < k; ++X) out.push_back({(X + 0.5) / k, (Y + 0.5) / k});
    return out;
}

// The smallest distance (per axis, the larger of the two) between a position of `a` and one of
// `b`: 0 where they share one.
double closest(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b) {
    double best = std::numeric_limits<double>::infinity();
    for (const glm::dvec2& p : a)
        for (const glm::dvec2& q : b)
            best = std::min(best, std::max(std::abs(p.x - q.x), std::abs(p.y - q.y)));
    return best;
}

std::vector<std::string> exampleScenes() {
    std::vector<std::string> scenes;
    for (const auto& e : fs::directory_iterator(fs::path(TEXMAP_SOURCE_DIR) / "assets/scenes"))
        if (e.path().extension() == ".json") scenes.push_back(e.path().string());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

// Every point of the whole report (every example scene, every knob) against its truth and the
// truth's twin (whose difference from the truth is the truth's own error): more samples than the
// point, and no position in common. On the report before issue 26 the 64 spp point sat on its
// k = 8 truth's positions and the 16 spp point on the k = 4 twin's.
TEST(ReportTruth, SharesNoSamplePositionWithAnySweptPoint) {
    PlanOptions options;
    options.scenes = exampleScenes();
    ASSERT_FALSE(options.scenes.empty());
    auto plan = planReport(options);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    int judged = 0, finest = 0;
    for (const PlannedPoint& p : *plan) {
        if (p.knob->truth == Truth::SameSamples) continue;  // arithmetic at the GPU's samples
        const int k = p.point.samplesPerAxis;
        const std::vector<glm::dvec2> point = capturePositions(k);
        const std::string what = p.sceneName + ": " + p.knob->name + " = " + p.point.label;
        for (const ReferenceRequest& truth : {p.truth, convergenceTwin(p.truth)}) {
            const std::vector<glm::dvec2> traced = referenceSampleOffsets(truth);
            ASSERT_EQ(traced.size(), size_t(truth.samplesPerAxis * truth.samplesPerAxis));
            // Half the truth's spacing is the farthest a position can be from a finer grid.
            EXPECT_GE(closest(traced, point), 1.0 / (4.0 * kTruthSamplesPerAxis) - 1e-12)
                << what << " against " << samplePatternName(truth);
        }
        EXPECT_GT(p.truth.samplesPerAxis, k) << what;
        ++judged;
        finest = std::max(finest, k);
    }
    EXPECT_GT(judged, 100);
    EXPECT_EQ(finest, 8) << "the spp knob's 64-sample point is in the sweep";
    // The twin's positions are some of the truth's own (half the truth's samples per axis).
    const ReferenceRequest truth;
    const auto all = referenceSampleOffsets(truth),
               half = referenceSampleOffsets(convergenceTwin(truth));
    EXPECT_EQ(half.size() * 4, all.size());
    glm::dvec2 mean(0.0);
    for (const glm::dvec2& h : half) {
        EXPECT_EQ(closest({h}, all), 0.0) << h.x << ", " << h.y;
        mean += h / double(half.size());
    }
    // Centred as the truth is: a twin shifted within the pixel would measure the shift.
    EXPECT_NEAR(mean.x, 0.5, 1e-12);
    EXPECT_NEAR(mean.y, 0.5, 1e-12);
}

// The reference traces exactly those offsets: a frame of a scene whose colour changes across
// every pixel (stripes narrower than a pixel) is the average of the traces at
// pixelSampleOffsets, to float precision; a shifted phase is another picture.
TEST(ReportTruth, ReferenceAveragesItsSampleOffsets) {
    auto scene = parseScene(R"({
      "camera": {"position": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 60},
      "objects": [{"mesh": "plane", "transform": {"scale": 4.0},
                   "material": {"kind": "stripes", "axis": [1, 0, 0.3], "width": 0.013,
                                "blend": "hard", "colors": ["#102030", "#e0c080"]}}],
      "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": 0.9}]})",
                            "positions.json");
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    reference::Options options;
    options.width = 6;
    options.height = 4;
    options.samplesPerAxis = 4;
    options.samplePhase = 0.25;
    options.mirroredPhase = true;
    options.positionTolerance = 0.0;
    options.footprintBounds = false;
    auto frame = reference::render(*scene, options);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    auto tracer = reference::Tracer::create(*scene);
    ASSERT_TRUE(tracer.ok()) << tracer.error().message;
    const auto offsets = reference::pixelSampleOffsets(4, 0.25, true);
    ASSERT_EQ(offsets.size(), 16u);
    for (int i = 0; i < 4; ++i) {
        const double expected[4] = {0.25 / 4, 1.25 / 4, 2.75 / 4, 3.75 / 4};
        EXPECT_DOUBLE_EQ(offsets[size_t(i)].x, expected[i]) << i;
        EXPECT_DOUBLE_EQ(offsets[size_t(4 * i)].y, expected[i]) << i;
    }
    for (int y = 0; y < options.height; ++y)
        for (int x = 0; x < options.width; ++x) {
            glm::dvec3 sum(0.0);
            for (const glm::dvec2& o : offsets)
                sum += tracer->trace(x + o.x, y + o.y, options.width, options.height, 4).color;
            const glm::vec3 expected(sum / 16.0);
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(frame->at(x, y)[c], expected[c]) << x << ", " << y << " channel " << c;
        }
    options.mirroredPhase = false;
    options.samplePhase = 0.5;
    auto centred = reference::render(*scene, options);
    ASSERT_TRUE(centred.ok());
    EXPECT_NE(centred->rgba, frame->rgba) << "the phase moves the samples";
    options.samplePhase = 1.0;
    EXPECT_FALSE(reference::render(*scene, options).ok()) << "the phase is in [0, 1)";
}

// The cache key holds the sample pattern: the same scene at the same k with another phase is
// another reference.
TEST(ReportTruth, CacheKeyHoldsTheSamplePattern) {
    ReferenceCache cache("");
    ReferenceRequest a;
    a.scenePath = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/stripes_hard.json";
    a.width = 32;
    a.height = 18;
    ReferenceRequest b = a;
    b.samplePhase = 0.25;
    ReferenceRequest c = b;
    c.mirroredPhase = true;
    auto ka = cache.key(a), kb = cache.key(b), kc = cache.key(c);
    ASSERT_TRUE(ka.ok() && kb.ok() && kc.ok());
    EXPECT_NE(*ka, *kb);
    EXPECT_NE(*kb, *kc);
    EXPECT_NE(requestId(a), requestId(b));
    EXPECT_NE(requestId(b), requestId(c));
    EXPECT_EQ(samplePatternName(convergenceTwin(a)), "8x8 phase 0.25 mirrored");
    EXPECT_EQ(samplePatternName(a), "16x16 phase 0.5");
}

Row point(const std::string& knob, const std::string& setting, double gpuMs, double rmse,
          const std::string& truth = "fixed", const std::string& conv = "0.3") {
    return Row{{"scene", "s"},
               {"knob", knob},
               {"setting", setting},
               {"truth", truth},
               {"width", "320"},
               {"height", "180"},
               {"gpu_ms", std::to_string(gpuMs)},
               {"rmse_255", std::to_string(rmse)},
               {"truth_k", "16"},
               {"truth_phase", "0.5"},
               {"conv_rmse_255", truth == "fixed" ? conv : ""},
               {"conv_max_255", truth == "fixed" ? "9" : ""}};
}

const Row& find(const Table& t, const std::string& setting) {
    for (const Row& r : t.rows)
        if (r.at("setting") == setting) return r;
    static const Row none;
    ADD_FAILURE() << "no row " << setting;
    return none;
}

// An spp sweep whose finest point measures under 2x the truth's own error: that point is
// unresolved, on no Pareto front, and listed apart in the Markdown; the one just above the limit
// stays on the front. (Before issue 26 the front took every point: 64 spp was its last.)
TEST(ReportResolution, UnresolvedFinestSppPointIsOffTheFrontAndListedApart) {
    Table t;
    t.rows = {point("spp", "1 spp", 1, 5.0),
              point("spp", "4 spp", 4, 2.0),
              point("spp", "16 spp", 16, 0.6),
              point("spp", "64 spp", 64, 0.59),
              point("sphere mesh", "8 x 16", 0.5, 7.0, "finest"),
              point("sphere mesh", "128 x 256", 9, 0.1, "finest")};
    markPareto(t);
    EXPECT_EQ(find(t, "16 spp").at("resolved"), "1") << "0.6 >= 2 x 0.3";
    EXPECT_EQ(find(t, "16 spp").at("pareto"), "1");
    EXPECT_EQ(find(t, "64 spp").at("resolved"), "0") << "0.59 < 2 x 0.3";
    EXPECT_EQ(find(t, "64 spp").at("pareto"), "0");
    EXPECT_EQ(find(t, "64 spp").at("truth_rmse_255"), "0.3");
    // A finest-setting truth has no twin: the scene's fixed truth's estimate stands for it.
    EXPECT_EQ(find(t, "128 x 256").at("truth_rmse_255"), "0.3");
    EXPECT_EQ(find(t, "128 x 256").at("resolved"), "0");
    EXPECT_EQ(find(t, "128 x 256").at("pareto"), "0");
    EXPECT_EQ(find(t, "8 x 16").at("pareto"), "1");
    const std::string md = markdownReport(t);
    const size_t front = md.find("Pareto front (s");
    const size_t apart = md.find("Unresolved (s");
    ASSERT_NE(front, std::string::npos) << md;
    ASSERT_NE(apart, std::string::npos) << md;
    const std::string frontLine = md.substr(front, md.find('\n', front) - front);
    const std::string apartLine = md.substr(apart, md.find('\n', apart) - apart);
    EXPECT_EQ(frontLine.find("64 spp"), std::string::npos) << frontLine;
    EXPECT_NE(frontLine.find("16 spp"), std::string::npos) << frontLine;
    EXPECT_NE(apartLine.find("spp = 64 spp"), std::string::npos) << apartLine;
    EXPECT_NE(apartLine.find("sphere mesh = 128 x 256"), std::string::npos) << apartLine;
    EXPECT_NE(md.find("| 64 spp | 320x180"), std::string::npos) << md;
    EXPECT_NE(md.find("Truth: 16 x 16 samples per pixel"), std::string::npos) << md;
}

// The rule's edge, and the same-samples truth (exact but for its float32 storage): a frame equal
// to it to four decimals is unresolved, the rebased far point's 0.04/255 is not.
TEST(ReportResolution, TwiceTheTruthsOwnErrorAndTheSameSamplesBound) {
    EXPECT_TRUE(resolvedAgainst(0.6, 0.3));
    EXPECT_FALSE(resolvedAgainst(0.5999, 0.3));
    EXPECT_FALSE(resolvedAgainst(std::nan(""), 0.3));
    EXPECT_NEAR(sameSamplesTruthError(), 6.68e-6, 0.01e-6);
    Table t;
    t.rows = {point("noise distance", "rebased 1e0", 3, 0.0, "same-samples"),
              point("noise distance", "rebased 1e7", 3, 0.04, "same-samples")};
    markPareto(t);
    EXPECT_EQ(find(t, "rebased 1e0").at("resolved"), "0");
    EXPECT_EQ(find(t, "rebased 1e7").at("resolved"), "1");
    EXPECT_EQ(find(t, "rebased 1e7").at("pareto"), "0") << "same-samples points are on no front";
}

}  // namespace
}  // namespace texmap::report
