// Every example scene rendered on the GPU (validation on) and by the CPU reference, compared with
// the stated tolerance (README, "Tolerances"). On failure the actual, expected and diff images are
// written to build/test-output/scene/<name>/ and the message says where.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/compare.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "gpu/capture.h"
#include "gpu_fixture.h"
#include "reference/reference.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

// The default budget on bound widths: at most this share of the pixels may be judged by an
// interval wider than 10/255 (sRGB-encoded). Such pixels are almost all silhouettes and hard
// texture edges, where the interval spans both sides by design; a scene that needs more states
// its budget and why.
constexpr double kDefaultWideBudgetPercent = 0.5;

struct SceneCase {
    const char* file;
    int width, height, samplesPerAxis;
    std::vector<std::string> overrides = {};  // --set values, e.g. a filter mode
    const char* label = "";
    double wideBudgetPercent = kDefaultWideBudgetPercent;
    const char* budgetReason = "";
    // The scene shows values above 1 (an HDR environment): they are judged unclamped, and a
    // gain on the channels above 1 alone must fail inside them.
    bool bright = false;
    // The colour gain (core/defects.h, color-gain-<n>pct) the point-value layer's mean must
    // catch: 1% where the mean's derived bound is below a 1% gain's shift of the mean; more
    // where the covered pixels' intervals are wide, with the reason.
    int gainPercent = 1;
    const char* gainReason = "";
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

    auto reference = test::renderReference(ctx(), *scene, c.width, c.height, c.samplesPerAxis,
                                           RenderPath::Raster);
    ASSERT_TRUE(reference) << reference.error().message;
    auto result = test::compareGpuFrame(ctx(), compiler(), *scene, *reference, c.samplesPerAxis);
    ASSERT_TRUE(result) << result.error().message;
    const Frame &actual = result->actual, &expected = result->expected, &diff = result->diff;
    const CompareStats* stats = &result->stats;
    const CompareOptions& compare = reference->compare;
    std::printf("%s %s %dx%d k=%d\n%s\n", c.file, c.label, c.width, c.height, c.samplesPerAxis,
                formatStats(*stats, compare).c_str());
    if (stats->failing > 0) {
        const std::string name = std::filesystem::path(c.file).stem().string() +
                                 (*c.label ? std::string("_") + c.label : std::string()) + "_" +
                                 std::to_string(c.width) + "x" + std::to_string(c.height) + "_k" +
                                 std::to_string(c.samplesPerAxis);
        auto dir =
            writeComparisonImages(test::testOutputDir("scene/" + name), actual, expected, diff);
        ADD_FAILURE() << stats->failing << " pixels outside tolerance; images in "
                      << (dir ? *dir : "(could not write: " + dir.error().message + ")");
    }
    // The frame itself drew what the reference sees: the GPU's covered pixels (alpha, not the
    // background) match the reference's within the pixels a silhouette may cross.
    ASSERT_TRUE(stats->coverageCompared);
    EXPECT_GT(stats->coveredExpected, 0u) << "the scene shows no surface";
    const double coveredDifference =
        std::abs(double(stats->coveredActual) - double(stats->coveredExpected));
    EXPECT_LE(coveredDifference, double(stats->silhouettePixels))
        << stats->coveredActual << " covered on the GPU, " << stats->coveredExpected
        << " in the reference";
    // The budget on bound widths (see kDefaultWideBudgetPercent).
    const double widePercent =
        100.0 * double(stats->intervalsWiderThan[2]) / double(c.width * c.height);
    EXPECT_LE(widePercent, c.wideBudgetPercent)
        << "pixels judged by an interval wider than 10/255; budget " << c.wideBudgetPercent << "%"
        << (*c.budgetReason ? std::string(": ") + c.budgetReason : "");
    // The point-value layer: the mean signed error and the RMSE against the reference's own
    // value within their derived bounds...
    EXPECT_TRUE(stats->point.withinBounds()) << formatPointValues(stats->point);
    // ... and a gain on the GPU's final colour (core/defects.h) outside the mean's bound,
    // against the same reference.
    RendererOptions gain;
    const std::string gainDefect = "color-gain-" + std::to_string(c.gainPercent) + "pct";
    gain.defects = {gainDefect};
    auto gained =
        test::compareGpuFrame(ctx(), compiler(), *scene, *reference, c.samplesPerAxis, gain);
    ASSERT_TRUE(gained) << gained.error().message;
    std::printf("with %s: %s; %zu failing pixels\n", gainDefect.c_str(),
                formatPointValues(gained->stats.point).c_str(), gained->stats.failing);
    EXPECT_FALSE(gained->stats.point.meanWithinBound())
        << gainDefect << " went unnoticed: " << formatPointValues(gained->stats.point)
        << (*c.gainReason ? std::string("\n(a gain above 1%: ") + c.gainReason + ")" : "");
    if (!c.bright) return;
    // HDR judged unclamped: the scene's pixels above 1 are judged, and a 5% gain on the
    // channels above 1 alone (core/defects.h) fails inside them.
    EXPECT_GT(stats->brightPixels, 0u) << "the scene shows no value above 1";
    RendererOptions hdr;
    hdr.defects = {"hdr-gain-5pct"};
    auto brighter =
        test::compareGpuFrame(ctx(), compiler(), *scene, *reference, c.samplesPerAxis, hdr);
    ASSERT_TRUE(brighter) << brighter.error().message;
    std::printf("with hdr-gain-5pct: %zu failing pixels, %zu of them above 1 (of %zu)\n",
                brighter->stats.failing, brighter->stats.brightFailing,
                brighter->stats.brightPixels);
    EXPECT_GT(brighter->stats.brightFailing, 0u) << "a 5% gain above 1 went unnoticed";
}

// Budgets above the default, with their reasons (measured at 320x180 when written: stripes_hard
// k=2 0.72%, noise_far 0.55%, environment 26.6%, filtering trilinear 18.1%, nearest 15.9%,
// bilinear+mirror 17.5%, lecture bilinear 1.23%, lecture nearest 2.38%).
constexpr const char* kHalfResolution =
    "at 160x90 a silhouette is a larger share of the pixels (k=2 averages both sides over more "
    "of each pixel)";
constexpr const char* kGrazingFootprint =
    "the far marble plane is seen at grazing angles, where one finite difference of the footprint "
    "is unbounded and the octave-clamp interval spans several octaves";
constexpr const char* kLatLongPrecision =
    "the spec's atan/acos error (2^-11 in u and v) is half a texel of the 1024-wide HDR "
    "panorama, whose neighbouring texels often differ by more than 10/255";
constexpr const char* kGlobe =
    "the spherical mapping's atan and acos may be off by 2^-11 in u and v (the spec's bound), one "
    "texel of the 2048-wide world map, across coastlines and cloud edges";
constexpr const char* kTexturedMesh =
    "a magnified, mipmapped high-contrast image (the Cesium logo, the fine checker): the LOD "
    "interval over the 3x3 neighbourhood and bilinear sub-texel precision span texels that "
    "differ strongly (measured 7.8% boxtextured, 6.0% degenerate, 8.5% triangles)";
constexpr const char* kEnvironmentCube =
    "the skybox and the reflections look up the cube, whose texels may each hold any legal "
    "lookup of the HDR panorama within the spec's atan/acos error (the background's rule), and "
    "the reflections' directions have the CTS's 10 bits for cubes";
// Gains above 1% for the point-value layer's mean (measured at 320x180 when written: the mean's
// bound against the shift of a 1% gain, per channel R G B, in 1/255).
constexpr const char* kWideCovered =
    "most covered pixels are judged by wide intervals (tile edges and the lat-long background's "
    "atan/acos reach in environment: bound 1.22 1.16 1.11 against 0.50 0.51 0.54; the globe's "
    "coastlines: 1.25 1.13 0.84 against 0.31 0.30 0.29; the degenerate mesh's magnified "
    "texture: 2.34 1.66 1.69 against 0.69 0.68 0.59; envmap's reflections of the cube: 1.60 "
    "1.51 1.40 against 0.66 0.60 0.55), so the Hoeffding bound of their mean is wider than a "
    "1% shift";
constexpr const char* kWideTextured =
    "the magnified Cesium-logo texture's intervals: bound 1.02 0.66 1.07 against a 1% gain's "
    "0.62 0.73 0.72";
constexpr const char* kLodHull =
    "a receding high-frequency checker: the LOD interval over the 3x3 neighbourhood (the CTS's "
    "rule) spans mip levels whose texels differ strongly";

INSTANTIATE_TEST_SUITE_P(
    ExampleScenes, SceneMatchesReference,
    ::testing::Values(
        SceneCase{"default.json", 320, 180, 1}, SceneCase{"stripes_hard.json", 320, 180, 1},
        SceneCase{"bump.json", 320, 180, 1}, SceneCase{"phong.json", 320, 180, 1},
        SceneCase{"stripes_smooth.json", 320, 180, 1}, SceneCase{"tiles.json", 320, 180, 1},
        SceneCase{"stripes_hard.json", 160, 90, 2, {}, "", 1.0, kHalfResolution},
        SceneCase{"default.json", 640, 360, 1}, SceneCase{"noise.json", 320, 180, 1},
        SceneCase{"marble_wood.json", 320, 180, 1},
        SceneCase{"noise_far.json", 320, 180, 1, {}, "", 0.7, kGrazingFootprint},
        SceneCase{"environment.json",
                  320,
                  180,
                  1,
                  {},
                  "",
                  30.0,
                  kLatLongPrecision,
                  true,
                  4,
                  kWideCovered},
        SceneCase{"globe.json", 320, 180, 1, {}, "", 15.0, kGlobe, false, 4, kWideCovered},
        SceneCase{
            "boxtextured.json", 320, 180, 1, {}, "", 12.0, kTexturedMesh, false, 2, kWideTextured},
        SceneCase{"boxtextured_factor.json",
                  320,
                  180,
                  1,
                  {},
                  "",
                  12.0,
                  kTexturedMesh,
                  false,
                  2,
                  kWideTextured},
        SceneCase{"engine.json", 320, 180, 1},
        SceneCase{"triangles.json", 320, 180, 1, {}, "", 12.0, kTexturedMesh},
        SceneCase{
            "degenerate.json", 320, 180, 1, {}, "", 12.0, kTexturedMesh, false, 4, kWideCovered},
        SceneCase{"soup_flat.json", 320, 180, 1},
        SceneCase{"filtering.json", 320, 180, 1, {}, "trilinear", 20.0, kLodHull},
        SceneCase{
            "envmap.json", 320, 180, 1, {}, "", 40.0, kEnvironmentCube, true, 4, kWideCovered},
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.filter=nearest", "materials.carved.filter=nearest"},
                  "nearest",
                  18.0,
                  kLodHull},
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.filter=bilinear", "materials.floor.wrap=mirror"},
                  "bilinear_mirror",
                  20.0,
                  kLodHull},
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.lookup=lecture", "materials.floor.mipmaps=false",
                   "materials.floor.filter=bilinear"},
                  "lecture_level0",
                  1.5,
                  "level 0 only: the minified checker aliases, and bilinear sub-texel precision "
                  "spans neighbouring texels"},
        // The lecture's lookup with a mip chain in a scene: see texture_materials.cpp.
        SceneCase{"filtering.json",
                  320,
                  180,
                  1,
                  {"materials.floor.lookup=lecture", "materials.floor.mipmaps=false",
                   "materials.floor.filter=nearest"},
                  "lecture_nearest_level0",
                  3.0,
                  "level 0 nearest: either texel of a boundary is legal, and the minified "
                  "checker has boundaries in many pixels"}),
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
