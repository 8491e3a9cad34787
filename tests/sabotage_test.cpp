// Sabotage: each deliberate GPU-side defect (engine/core/defects.h; the reference never sees it)
// must make the comparison with the reference FAIL, with at least the stated number of failing
// pixels, and inside the pixels that the bound rule it targets widens: a bound that hides a defect
// landing in its own pixels would be too wide; a defect whose pixels no rule widens (lighting,
// geometry) fails on the objects it breaks and nowhere else (tests/sabotage_regions.h). Every bound
// rule (frame.h, BoundRule) is hit by at least one defect here. Later features add their defects to
// this list.
#include <gtest/gtest.h>

#include "gpu_fixture.h"
#include "sabotage_regions.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

struct SabotageCase {
    const char* defect;
    const char* file;
    std::vector<std::string> overrides;
    int minFailing;     // failing pixels at least (about half of what was measured)
    int rule;           // the BoundRule index (0 position, 1 footprint, 2 texture, 3 background),
                        // or -1: the defect targets no widened pixels in particular
    int minInRule;      // failing pixels inside the pixels that rule widened, at least
    const char* label;  // names the test
    // For a defect whose pixels no rule widens (lighting, geometry, a material's precision): the
    // objects it breaks (indices into the scene's objects; empty: not checked), the failing
    // pixels on them at least and elsewhere at most (tests/sabotage_regions.h).
    std::set<uint32_t> objects = {};
    int minOnObjects = 0;
    int maxElsewhere = 0;
    bool soup = false;  // draw the meshes as triangle soups (RendererOptions::soup)
};

void PrintTo(const SabotageCase& c, std::ostream* os) {
    *os << c.defect << " on " << c.file;
}

class Sabotage : public test::GpuTest, public ::testing::WithParamInterface<SabotageCase> {};

TEST_P(Sabotage, ComparisonFails) {
    const SabotageCase& c = GetParam();
    auto scene =
        loadScene(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + c.file, c.overrides);
    ASSERT_TRUE(scene) << scene.error().message;
    RendererOptions options;
    options.defects = {c.defect};
    options.soup = c.soup;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1, options);
    ASSERT_TRUE(result) << result.error().message;
    const CompareStats& s = result->stats;
    std::printf("defect %s on %s: %zu failing pixels (%.2f%%)", c.defect, c.file, s.failing,
                100.0 * double(s.failing) / (320.0 * 180.0));
    for (int r = 0; r < kBoundRuleCount; ++r)
        std::printf(", %zu in %s", s.ruleFailing[r], boundRuleName(r));
    std::printf("\n");
    EXPECT_GE(s.failing, size_t(c.minFailing)) << "the defect went unnoticed";
    if (c.rule >= 0) {
        EXPECT_GE(s.ruleFailing[c.rule], size_t(c.minInRule))
            << "the defect is not caught inside the pixels the " << boundRuleName(c.rule)
            << " rule widens";
    }
    if (!c.objects.empty()) {
        const test::RegionFailures on = test::failuresOnObjects(*scene, result->diff, c.objects);
        std::printf("  %zu failing on the objects it breaks, %zu elsewhere\n", on.inside,
                    on.outside);
        EXPECT_GE(on.inside, size_t(c.minOnObjects))
            << "the defect is not caught on the objects it breaks";
        if (on.outside > size_t(c.maxElsewhere)) {
            auto dir =
                writeComparisonImages(test::testOutputDir(std::string("sabotage/") + c.label),
                                      result->actual, result->expected, result->diff);
            ADD_FAILURE() << on.outside << " failing pixels where the defect changes nothing; "
                          << "images in " << (dir ? *dir : "(could not write)");
        }
    }
}

// bump.json's vector-map sphere with a map of (0, 0, -1) as raw vectors at strength 1: n' = N - N =
// 0.
constexpr const char* kCancellingBump =
    "materials.vector-map.bump={\"source\": \"map\", \"file\": "
    "\"../textures/bump_cancel_raw.exr\", \"encoding\": \"raw\", \"strength\": 1}";

const std::vector<std::string> kLectureBilinear = {"materials.floor.lookup=lecture",
                                                   "materials.floor.mipmaps=false",
                                                   "materials.floor.filter=bilinear"};

INSTANTIATE_TEST_SUITE_P(
    Defects, Sabotage,
    ::testing::Values(
        // Thresholds are about half of what was measured at 320x180 when they were written
        // (in brackets: failing pixels, and those inside the targeted rule's pixels).
        SabotageCase{
            "octave-clamp-off", "noise_far.json", {}, 350, 1, 200, "OctaveClampOff"},  // [707, 429]
        SabotageCase{"background-u-shift",
                     "environment.json",
                     {},
                     8000,
                     3,
                     8000,
                     "BackgroundUShift"},  // [17598, 17596]
        SabotageCase{
            "wrong-wrap", "filtering.json", {}, 4500, 2, 4500, "WrongWrap"},  // [9082, 9082]
        SabotageCase{"nearest-for-trilinear",
                     "filtering.json",
                     {},
                     7000,
                     2,
                     7000,
                     "NearestForTrilinear"},  // [13995, 13995]
        SabotageCase{
            "lod-bias-plus-one", "filtering.json", {}, 1300, 2, 1300, "LodBiasPlusOne"},  // [2662,
                                                                                          // 2662]
        SabotageCase{"lecture-no-half-texel", "filtering.json", kLectureBilinear, 11000, 2, 11000,
                     "LectureNoHalfTexel"},  // [22652, 22607]
        SabotageCase{
            "stripes-width-101", "stripes_hard.json", {}, 300, 0, 45, "StripesWidth101"},  // [633,
                                                                                           // 90]
        SabotageCase{
            "hermite-for-quintic", "noise.json", {}, 1100, 1, 1100, "HermiteForQuintic"},  // [2282,
                                                                                           // 2282]
        SabotageCase{
            "tiles-truncate", "tiles.json", {}, 13000, 0, 300, "TilesTruncate"},  // [25955, 613]
        // The bumped normals keep their length (up to 2 for the vector map at strength 1): the
        // lighting of all three bumped spheres, none of the background [7589 on them, 0 else].
        SabotageCase{"bump-not-renormalized",
                     "bump.json",
                     {},
                     3800,
                     -1,
                     0,
                     "BumpNotRenormalized",
                     {0, 1, 2},
                     3800,
                     0},
        // The left sphere's map cancels N exactly (assets/textures/bump_cancel_raw.exr): NaN on
        // it alone, the other two spheres' normals are never zero [4231 on it, 0 else].
        SabotageCase{"bump-zero-unguarded",
                     "bump.json",
                     {kCancellingBump},
                     2100,
                     -1,
                     0,
                     "BumpZeroUnguarded",
                     {0},
                     2100,
                     0},
        // The far marble plane with a noise offset of 1e6, where float32 keeps 1/16 of the
        // fraction; the cube's (1e7) and the egg's (1e6) offsets go unreduced too: on the three
        // objects, none on the background [12790: 12786 on the plane, 4 on the others].
        SabotageCase{"noise-offset-not-rebased",
                     "noise_far.json",
                     {"objects.0.material.offset=[1000000.0, 0.0, 0.0]"},
                     6000,  // [12790]
                     -1,
                     0,
                     "NoiseOffsetNotRebased",
                     {0, 1, 2},
                     6000,
                     0},
        // Environment mapping (envmap.json): the reflection about the flat triangle's normal
        // (the mirror sphere's facets, the box's bump ignored), and the cube's +X and -X faces
        // swapped (seen only in the reflections: the camera's skybox shows -Z, +Y and -Y).
        SabotageCase{"reflect-geometric-normal",
                     "envmap.json",
                     {},
                     2700,  // [5380, 5380]
                     2,
                     2700,
                     "ReflectGeometricNormal"},
        SabotageCase{"cube-face-swapped",
                     "envmap.json",
                     {},
                     3000,  // [5966, 5966]
                     2,
                     3000,
                     "CubeFaceSwapped"},
        // Displacement (displacement.json): each patch moves its copies of shared vertices
        // along its own face normal, so the tessellated sphere's patches part (cracks) and its
        // surface sits elsewhere. The compute refinement (the noise sphere) shares its vertices,
        // so it does not crack, but it runs the same code and moves along face normals too (34
        // of its pixels fail); the bump-only sphere, not displaced, must not fail [1223 on the
        // two displaced spheres, 10 of them the tessellated one's without the defect, 0 else].
        SabotageCase{"displace-face-normal",
                     "displacement.json",
                     {},
                     600,  // [1224]
                     -1,
                     0,
                     "DisplaceFaceNormal",
                     {1, 2},
                     600,
                     0},
        // The lighting loop's bound is a specialization constant (common/lighting.glsl):
        // built for one light, phong.json's spheres lose the other three lights' terms; the
        // background is unlit [12686 on the spheres, 0 else].
        SabotageCase{"light-constants-first-only",
                     "phong.json",
                     {},
                     6000,  // [12686]
                     -1,
                     0,
                     "LightConstantsFirstOnly",
                     {0, 1},
                     6300,
                     0},
        // HDR judged unclamped (docs/tolerances-point-values.md): the channels above 1 of the
        // final colour 2% and 5% too bright, the sky of environment.json's background (22333
        // pixels above 1). 2% is just over the 1.78% the threshold allows above 1.
        SabotageCase{"hdr-gain-2pct",
                     "environment.json",
                     {},
                     650,  // [1306, 1306]
                     3,
                     650,
                     "HdrGain2Percent"},
        SabotageCase{"hdr-gain-5pct",
                     "environment.json",
                     {},
                     7500,  // [15411, 15411]
                     3,
                     7500,
                     "HdrGain5Percent"},
        // Perspective interpolation: the receding plane's UVs interpolated linearly in screen
        // space (noperspective) land in the texture rule's pixels, on the plane [22815 failing,
        // 22815 in the texture rule, all on the plane].
        SabotageCase{"uv-affine", "filtering.json", {}, 11000, 2, 11000, "UvAffine", {0}, 11000, 0},
        // The flat soup welded back (soup_flat.json drawn as a soup): the faceted sphere's
        // lighting turns smooth; the smooth sphere's normals are already shared [4916 on the
        // faceted sphere, 0 else; 2760 of them in the position rule's pixels, its creases].
        SabotageCase{"soup-smoothed-normals",
                     "soup_flat.json",
                     {},
                     2400,
                     -1,
                     0,
                     "SoupSmoothedNormals",
                     {1},
                     2400,
                     0,
                     true},
        // Against the reference, not only another GPU frame (tests/meshes_test.cpp): each of
        // triangles.json's meshes is one triangle, so the soup loses both objects, whose pixels
        // show the background [16240 on the two, 0 else; 16189 in the texture rule's].
        SabotageCase{"soup-drops-last-triangle",
                     "triangles.json",
                     {},
                     8100,
                     -1,
                     0,
                     "SoupDropsLastTriangle",
                     {0, 1},
                     8100,
                     0,
                     true}),
    [](const auto& param) { return std::string(param.param.label); });

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// The scene and overrides of the noise-offset case without the defect pass (no scene test covers
// them): so its failures above come from the defect alone.
class SabotageControl : public test::GpuTest {};

// The cancelling bump map of the bump-zero-unguarded case falls back to the geometric normal and
// passes without the defect.
TEST_F(SabotageControl, CancellingBumpMapPassesWhenGuarded) {
    auto scene =
        loadScene(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/bump.json", {kCancellingBump});
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->stats.failing, 0u) << formatStats(result->stats, CompareOptions{});
}

TEST_F(SabotageControl, FarMarbleAtOffset1e6PassesWhenRebased) {
    auto scene = loadScene(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/noise_far.json",
                           {"objects.0.material.offset=[1000000.0, 0.0, 0.0]"});
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->stats.failing, 0u) << formatStats(result->stats, CompareOptions{});
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// The point-value layer (docs/tolerances-point-values.md): a gain too small for any pixel to
// leave its interval fails the mean. The finest graded gain, 0.5%, on phong.json (measured
// |mean| / bound 1.65 in the worst-caught channel when written); 1%, 2% and 4% are asserted per
// scene in scene_test.cpp.
class PointValueSabotage : public test::GpuTest {};

TEST_F(PointValueSabotage, HalfPercentGainFailsTheMeanOfPhong) {
    auto scene = loadScene(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/phong.json");
    ASSERT_TRUE(scene) << scene.error().message;
    RendererOptions options;
    options.defects = {"color-gain-0.5pct"};
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1, options);
    ASSERT_TRUE(result) << result.error().message;
    std::printf("%s\n", formatPointValues(result->stats.point).c_str());
    EXPECT_EQ(result->stats.failing, 0u) << "no pixel is expected to see 0.5%";
    EXPECT_FALSE(result->stats.point.meanWithinBound()) << formatPointValues(result->stats.point);
}

}  // namespace
}  // namespace texmap
