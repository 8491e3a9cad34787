// The compute path (RendererOptions::path = RenderPath::Compute) against the CPU reference with
// the compute path's rules (reference::computePathOptions: exact spheres and planes, the
// ray-differential footprint), for every example scene in assets/scenes/ (a scene added there
// is tested without listing it); the two paths against each other on interior pixels; the
// sabotage of the ray differentials; and the passes and resources the path builds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/compare.h"
#include "core/json_reader.h"
#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu/features/ray_cast.h"
#include "gpu_fixture.h"
#include "sabotage_regions.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

std::string scenePath(const std::string& file) {
    return std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + file;
}

std::vector<std::string> exampleScenes() {
    std::vector<std::string> files;
    for (const auto& entry :
         fs::directory_iterator(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes"))
        if (entry.path().extension() == ".json") files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    return files;
}

// Budgets on bound widths above the default 0.5% (README, "Tolerances"), with the reasons the
// raster path's scene tests give: the rules behind them (the spec's atan/acos error, the LOD
// hull of the texture rule) are the same on this path. Measured values are in README.md.
struct Budget {
    double widePercent;
    const char* reason;
};
const std::map<std::string, Budget> kBudgets = {
    {"environment.json",
     {30.0,
      "the spec's atan/acos error (2^-11 in u and v) is half a texel of the 1024-wide HDR "
      "panorama"}},
    {"envmap.json",
     {40.0,
      "the skybox's and the reflections' cube texels each span the panorama lookup's atan/acos "
      "range (the raster path's budget for envmap.json, tests/scene_test.cpp)"}},
    {"globe.json", {15.0, "the spherical mapping's atan and acos may be off by 2^-11 in u and v"}},
    {"filtering.json",
     {20.0,
      "a receding high-frequency checker: the spec's LOD interval spans mip levels whose "
      "texels differ strongly"}},
    {"noise_far.json", {0.7, "the far marble plane is seen at grazing angles"}},
    // Textured meshes, the texture rule: the raster path's budget for it (tests/scene_test.cpp,
    // kLodHull, filtering.json), which has no case for these scenes. Its interval is the legal
    // hull over the spec's LOD interval (the scale-factor bounds widened by
    // 2^-mipmapPrecisionBits) and subTexelPrecisionBits, which a compute shader's textureGrad is
    // held to as a fragment shader's lookup is; only the union over the 8 neighbours' LODs (the
    // raster path's per-quad derivatives) is gone here, and it hardly mattered: at 320x180 the
    // raster path measured 7.8%, 6.0% and 8.5% (texmap compare against the raster reference),
    // this path 7.5%, 6.0% and 8.2%.
    {"boxtextured.json",
     {20.0,
      "the texture rule: at the logo's hard colour edges the LOD interval spans mip levels "
      "whose texels differ strongly (the raster path's budget for textures)"}},
    {"boxtextured_factor.json",
     {20.0,
      "the texture rule on boxtextured.json's mipmapped logo, each channel scaled by the "
      "material's baseColorFactor (the raster path's budget for textures)"}},
    {"triangles.json",
     {20.0,
      "the texture rule: at the logo's hard colour edges, repeated and mirrored over two "
      "receding triangles, the LOD interval spans mip levels whose texels differ strongly "
      "(the raster path's budget for textures)"}},
    {"degenerate.json",
     {20.0,
      "the texture rule: a minified fine checker, whose mip levels differ strongly across "
      "the LOD interval (the raster path's budget for textures)"}},
};

class ComputePath : public test::GpuTest {};

RendererOptions computePath(const DefectSet& defects = {}) {
    RendererOptions o;
    o.path = RenderPath::Compute;
    o.defects = defects;
    return o;
}

// A scene the compute path refuses (computePathRefusal) is skipped with the reason, so that the
// list of refused scenes is visible in the test log; everything else must render.
bool refused(const Scene& scene, std::string& why) {
    why = computePathRefusal(scene, computePath());
    return !why.empty();
}

void checkComparison(const test::SceneComparison& result, const std::string& name, int width,
                     int height, double budget, const char* reason) {
    const CompareStats& stats = result.stats;
    std::printf("compute path %s %dx%d\n%s\n", name.c_str(), width, height,
                formatStats(stats, CompareOptions{}).c_str());
    if (stats.failing > 0) {
        auto dir = writeComparisonImages(test::testOutputDir("compute/" + name), result.actual,
                                         result.expected, result.diff);
        ADD_FAILURE() << stats.failing << " pixels outside tolerance; images in "
                      << (dir ? *dir : "(could not write: " + dir.error().message + ")");
    }
    ASSERT_TRUE(stats.coverageCompared);
    EXPECT_GT(stats.coveredExpected, 0u) << "the scene shows no surface";
    EXPECT_LE(std::abs(double(stats.coveredActual) - double(stats.coveredExpected)),
              double(stats.silhouettePixels))
        << stats.coveredActual << " covered on the GPU, " << stats.coveredExpected
        << " in the reference";
    const double widePercent = 100.0 * double(stats.intervalsWiderThan[2]) / double(width * height);
    EXPECT_LE(widePercent, budget)
        << "pixels judged by an interval wider than 10/255; budget " << budget << "%: " << reason;
}

class ComputePathMatchesReference : public test::GpuTest,
                                    public ::testing::WithParamInterface<std::string> {};

TEST_P(ComputePathMatchesReference, WithinTolerance) {
    const std::string file = GetParam();
    auto scene = loadScene(scenePath(file));
    ASSERT_TRUE(scene) << scene.error().message;
    std::string why;
    if (refused(*scene, why)) GTEST_SKIP() << "the compute path refuses " << file << ": " << why;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1, computePath());
    ASSERT_TRUE(result) << result.error().message;
    const auto budget = kBudgets.find(file);
    checkComparison(*result, fs::path(file).stem().string(), 320, 180,
                    budget == kBudgets.end() ? 0.5 : budget->second.widePercent,
                    budget == kBudgets.end() ? "the default" : budget->second.reason);
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, ComputePathMatchesReference,
                         ::testing::ValuesIn(exampleScenes()), [](const auto& param) {
                             std::string name = fs::path(param.param).stem().string();
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// One ray per sample with --spp: the target is k times larger and the differentials follow it.
TEST_F(ComputePath, SupersampledStripesMatchTheReference) {
    auto scene = loadScene(scenePath("stripes_hard.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 160, 90, 2, computePath());
    ASSERT_TRUE(result) << result.error().message;
    checkComparison(*result, "stripes_hard_160x90_k2", 160, 90, 1.0,
                    "at 160x90 a silhouette is a larger share of the pixels");
}

// The scene with every built-in sphere replaced by a 256 x 512 tessellation: its facets' sagitta
// (1 - cos(pi / 512), 1.9e-5 of the radius) and normal error (the same order) are far below what
// shows at 160 x 90, so the raster path sees the compute path's exact sphere.
Scene withFineSpheres(Scene scene) {
    auto fine = std::make_shared<const Mesh>(makeUvSphere(256, 512));
    for (SceneObject& o : scene.objects)
        if (o.mesh->shape == MeshShape::Sphere) o.mesh = fine;
    return scene;
}

// The pixels where the two paths must agree: both references judge them by value, and every
// value either of them allows lies within 0.5/255 of every other. By value: the pixel's 3x3
// neighbourhood is one region in both (no silhouette, crease or hard edge). Within 0.5/255: the
// union of the two references' legal intervals [lower, upper] spans at most 0.5/255 in each
// channel (sRGB-encoded). Most such surface pixels have no interval at all (lower = upper: then
// this is the two references agreeing within 0.5/255). The background of a latitude-longitude
// environment always has one (the spec's atan/acos error, README "Tolerances"), narrow where the
// panorama is smooth; both paths look it up by the same formula (the compute path's miss pass,
// the raster path's background pass), so those pixels count too: environment.json, a small
// sphere before a panorama, is mostly background. There the two GPU frames, both float32 (no
// 8-bit rounding before the comparison), may differ only by shader arithmetic: the threshold's
// 1/255 share for it (README, "Tolerances").
class PathsAgree : public test::GpuTest, public ::testing::WithParamInterface<std::string> {};

double encoded(float linear) {
    return linearToSrgb(std::clamp(double(linear), 0.0, 1.0));
}

struct ComparedPixels {
    std::vector<bool> mask;
    size_t surface = 0, background = 0;
};

ComparedPixels pixelsJudgedByValue(const Frame& ra, const Frame& ca) {
    const int w = ra.width, h = ra.height;
    auto uniform = [&](const Frame& f, int x, int y) {
        const uint32_t id = f.region[size_t(y) * w + x];
        for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny)
            for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx)
                if (f.region[size_t(ny) * w + nx] != id) return false;
        return true;
    };
    auto span = [&](size_t p, int c) {
        return encoded(std::max(ra.upper[p][c], ca.upper[p][c])) -
               encoded(std::min(ra.lower[p][c], ca.lower[p][c]));
    };
    ComparedPixels out;
    out.mask.assign(size_t(w) * h, false);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t p = size_t(y) * w + x;
            if (!uniform(ra, x, y) || !uniform(ca, x, y)) continue;
            if (span(p, 0) > 0.5 / 255.0 || span(p, 1) > 0.5 / 255.0 || span(p, 2) > 0.5 / 255.0)
                continue;
            out.mask[p] = true;
            (ra.region[p] == reference::kBackgroundRegion ? out.background : out.surface) += 1;
        }
    return out;
}

// Over the compared pixels: how many differ by more than 1/255 (encoded), and the largest
// difference.
std::pair<size_t, double> differences(const Frame& a, const Frame& b, const ComparedPixels& set) {
    size_t differing = 0;
    double worst = 0.0;
    for (size_t p = 0; p < set.mask.size(); ++p) {
        if (!set.mask[p]) continue;
        double d = 0.0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(encoded(a.rgba[p][c]) - encoded(b.rgba[p][c])));
        worst = std::max(worst, d);
        differing += d > 1.0 / 255.0 ? 1 : 0;
    }
    return {differing, worst};
}

TEST_P(PathsAgree, OnInteriorPixels) {
    const std::string file = GetParam();
    auto scene = loadScene(scenePath(file));
    ASSERT_TRUE(scene) << scene.error().message;
    std::string why;
    if (refused(*scene, why)) GTEST_SKIP() << "the compute path refuses " << file << ": " << why;
    const int w = 160, h = 90;
    auto raster = test::compareWithReference(ctx(), compiler(), withFineSpheres(*scene), w, h, 1);
    auto compute = test::compareWithReference(ctx(), compiler(), *scene, w, h, 1, computePath());
    ASSERT_TRUE(raster) << raster.error().message;
    ASSERT_TRUE(compute) << compute.error().message;
    const ComparedPixels set = pixelsJudgedByValue(raster->expected, compute->expected);
    size_t covered = 0;
    for (uint32_t id : compute->expected.region)
        covered += id != reference::kBackgroundRegion ? 1 : 0;
    const auto [differing, worst] = differences(raster->actual, compute->actual, set);
    std::printf(
        "%s: %zu pixels of %zu judged by value (%zu surface, %zu background; %zu "
        "covered), %zu differ by more than 1/255, largest difference %.3f/255\n",
        file.c_str(), set.surface + set.background, size_t(w * h), set.surface, set.background,
        covered, differing, worst * 255.0);
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(set.surface + set.background, size_t(w * h) / 10) << "too few pixels to compare";
    if (scene->environment.image.empty()) return;
    // A skybox (a reflecting scene's background from the cube, shared by both paths) has no
    // lat-long lookup to shift; its sabotages are the cube's (tests/envmap_test.cpp).
    if (sceneReflects(*scene) && scene->environment.cube.source == CubeSource::Panorama) return;
    // The check can fail on the background: the compute path's environment lookup shifted by
    // 0.002 in u (two texels of the 1024-wide panorama) differs from the raster path's. Most of
    // the compared background is smooth (that is why its interval is narrow), so only some of it
    // changes by more than 1/255: 160 pixels when this was written; at least about half of them.
    auto renderer =
        Renderer::create(ctx(), compiler(), *scene, computePath({"background-u-shift"}));
    ASSERT_TRUE(renderer) << renderer.error().message;
    auto shifted = captureFrame(**renderer, {w, h, 1});
    ASSERT_TRUE(shifted) << shifted.error().message;
    const size_t shiftedDiffering = differences(raster->actual, *shifted, set).first;
    std::printf("%s with background-u-shift on the compute path: %zu differ by more than 1/255\n",
                file.c_str(), shiftedDiffering);
    EXPECT_GE(shiftedDiffering, 80u) << "a shifted background went unnoticed";
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, PathsAgree, ::testing::ValuesIn(exampleScenes()),
                         [](const auto& param) {
                             std::string name = fs::path(param.param).stem().string();
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// Sabotage: a zero footprint (no ray differentials) must fail where the footprint matters, inside
// the pixels of the rule that depends on it (README, the sabotage table).
// Measured at 320x180 when the rule was checked: filtering.json 24860 failing, 24854 in the
// texture rule's pixels; noise_far.json 982 and noise.json 4363, of which 357 and 367 in the
// position rule's (the rest in pixels no rule widens: the footprint rule has none here).
struct DifferentialsCase {
    const char* file;
    int minFailing;
    int rule;  // BoundRule index: the footprint rule has no pixels on this path, so texture (2) or
               // position (0) where the octave clamp changes the colour at a boundary; -1: none
    int minInRule;  // failing pixels inside the pixels that rule widened, at least
    const char* label;
};

class ComputeSabotage : public test::GpuTest,
                        public ::testing::WithParamInterface<DifferentialsCase> {};

TEST_P(ComputeSabotage, ZeroFootprintFails) {
    const DifferentialsCase& c = GetParam();
    auto scene = loadScene(scenePath(c.file));
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1,
                                             computePath({"ray-differentials-zero"}));
    ASSERT_TRUE(result) << result.error().message;
    const CompareStats& s = result->stats;
    std::printf("ray-differentials-zero on %s (compute path): %zu failing pixels (%.2f%%)", c.file,
                s.failing, 100.0 * double(s.failing) / (320.0 * 180.0));
    for (int r = 0; r < kBoundRuleCount; ++r)
        std::printf(", %zu in %s", s.ruleFailing[r], boundRuleName(r));
    std::printf("\n");
    EXPECT_GE(s.failing, size_t(c.minFailing)) << "the defect went unnoticed";
    if (c.rule >= 0) {
        EXPECT_GE(s.ruleFailing[c.rule], size_t(c.minInRule))
            << "the defect is not caught inside the pixels the " << boundRuleName(c.rule)
            << " rule widens";
    }
}

void PrintTo(const DifferentialsCase& c, std::ostream* os) {
    *os << c.file;
}

INSTANTIATE_TEST_SUITE_P(
    Defects, ComputeSabotage,
    ::testing::Values(DifferentialsCase{"noise_far.json", 300, -1, 0, "NoiseFar"},
                      DifferentialsCase{"noise.json", 100, -1, 0, "Noise"},
                      DifferentialsCase{"filtering.json", 3000, 2, 12000, "Filtering"}),
    [](const auto& param) { return std::string(param.param.label); });

// Sabotage: the bumped normal left unnormalised must fail on this path too (its shade pass runs
// the fragment path's bump code), as it does on the raster path (tests/sabotage_test.cpp).
TEST_F(ComputePath, BumpNotRenormalizedFails) {
    auto scene = loadScene(scenePath("bump.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1,
                                             computePath({"bump-not-renormalized"}));
    ASSERT_TRUE(result) << result.error().message;
    std::printf("bump-not-renormalized on bump.json (compute path): %zu failing pixels\n",
                result->stats.failing);
    EXPECT_GE(result->stats.failing, 500u) << "the defect went unnoticed";
    // On the three bumped spheres and nowhere else (tests/sabotage_regions.h).
    const test::RegionFailures on = test::failuresOnObjects(*scene, result->diff, {0, 1, 2});
    std::printf("  %zu failing on the bumped spheres, %zu elsewhere\n", on.inside, on.outside);
    EXPECT_GE(on.inside, 500u) << "the defect is not caught on the bumped spheres";
    EXPECT_EQ(on.outside, 0u) << "the comparison fails where the defect changes nothing";
}

// What the compute path builds for a stripes-only scene, read from the object registry: no
// vertex or index buffers and no surface pipelines; the ray geometry (no mesh tree for the exact
// sphere, one for the cube), one shade pipeline for the one (kind, variant) in use, the miss and
// ray-cast pipelines, the compute frame, and the output pass into the target.
TEST_F(ComputePath, LeavesOutTheRasterResources) {
    auto scene = parseScene(R"({"camera": {"position": [0, 0, 4]},
      "objects": [{"mesh": "sphere", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]], "blend": "hard"}},
                  {"mesh": "cube", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,0,0],[0,0,1]], "blend": "hard"}}],
      "materials": {"unused": {"kind": "tiles", "size": 1, "colors": [[1,1,1],[0,0,0]]}}})",
                            "compute-leave-out.json");
    ASSERT_TRUE(scene) << scene.error().message;
    const uint64_t mark = ctx().objects().mark();
    std::vector<std::string> items, leftOut, passes;
    {
        auto renderer = Renderer::create(ctx(), compiler(), *scene, computePath());
        ASSERT_TRUE(renderer) << renderer.error().message;
        FrameCapture capture(**renderer);
        auto frame = capture.render(scene->camera, {32, 32, 1});
        ASSERT_TRUE(frame) << frame.error().message;
        for (const RegisteredObject& o : ctx().objects().since(mark))
            if (o.alive && (o.type == VK_OBJECT_TYPE_BUFFER || o.type == VK_OBJECT_TYPE_PIPELINE ||
                            o.type == VK_OBJECT_TYPE_IMAGE))
                items.push_back(std::string(objectTypeName(o.type)) + ": " + o.label);
        for (const LeftOutItem& l : (*renderer)->leftOut()) leftOut.push_back(l.what);
        passes = (*renderer)->passes();
    }
    std::sort(items.begin(), items.end());
    const std::vector<std::string> expected = {
        "buffer: frame uniforms",
        "buffer: hit records",
        "buffer: materials",
        "buffer: ray frame",
        "buffer: ray instance BVH nodes",
        "buffer: ray instances",
        "buffer: ray mesh BVH nodes",
        "buffer: ray triangle normals and UVs",
        "buffer: ray triangles",
        "buffer: read-back buffer",
        "buffer: shade queue counts",
        "buffer: shade queues",
        "image: colour target",
        "image: compute frame",
        "image: depth target",
        "pipeline: compute output",
        "pipeline: miss",
        "pipeline: ray cast",
        "pipeline: shade/stripes",
    };
    EXPECT_EQ(items, expected);
    EXPECT_NE(std::find(leftOut.begin(), leftOut.end(), "vertex and index buffers"), leftOut.end());
    EXPECT_NE(std::find(leftOut.begin(), leftOut.end(),
                        "shade pipeline and shader for material kind \"tiles\""),
              leftOut.end());
    ASSERT_EQ(passes.size(), 4u) << "ray cast, miss, one shade pass, the output";
    EXPECT_NE(passes[0].find("ray cast"), std::string::npos) << passes[0];
    EXPECT_NE(passes[0].find("1 BVH meshes, 12 triangles"), std::string::npos) << passes[0];
    // Both stripes materials share the pipeline and so the pass (one queue, one dispatch; the
    // material comes from each hit record): one shade pass per material kind in use.
    EXPECT_NE(passes[2].find("shade objects[0].material, objects[1].material"), std::string::npos)
        << passes[2];
}

// Gouraud lights vertices, so a Gouraud sphere is ray-cast as its triangles (one BVH mesh) where
// a Phong sphere is exact (none); a bump on a triangle mesh brings the corners' tangents, and
// only then.
TEST_F(ComputePath, GouraudCastsTrianglesAndBumpsBringTangents) {
    auto passesAndBuffers = [&](const std::string& material, const std::string& mesh) {
        auto scene = parseScene(R"({"camera": {"position": [0, 0, 4]},
          "objects": [{"mesh": ")" + mesh +
                                    R"(", "material": {"kind": "tiles", "size": 1, )" + material +
                                    R"("colors": [[1,1,1],[0,0,0]]}}]})",
                                "compute-shading.json");
        EXPECT_TRUE(scene) << scene.error().message;
        std::pair<std::string, std::vector<std::string>> out;
        if (!scene) return out;
        const uint64_t mark = ctx().objects().mark();
        auto renderer = Renderer::create(ctx(), compiler(), *scene, computePath());
        EXPECT_TRUE(renderer) << renderer.error().message;
        if (!renderer) return out;
        FrameCapture capture(**renderer);
        auto frame = capture.render(scene->camera, {32, 32, 1});
        EXPECT_TRUE(frame) << frame.error().message;
        out.first = (*renderer)->passes().at(0);
        for (const RegisteredObject& o : ctx().objects().since(mark))
            if (o.alive && o.type == VK_OBJECT_TYPE_BUFFER) out.second.push_back(o.label);
        return out;
    };
    auto has = [](const std::vector<std::string>& v, const char* label) {
        return std::find(v.begin(), v.end(), label) != v.end();
    };
    const auto gouraud = passesAndBuffers(R"("shading": "gouraud", )", "sphere");
    EXPECT_NE(gouraud.first.find("1 BVH meshes"), std::string::npos) << gouraud.first;
    const auto phong = passesAndBuffers(R"("shading": "phong", )", "sphere");
    EXPECT_NE(phong.first.find("0 BVH meshes"), std::string::npos) << phong.first;
    EXPECT_FALSE(has(phong.second, "ray triangle tangent frames"));
    const auto bumpedSphere =
        passesAndBuffers(R"("bump": {"source": "noise", "scale": 4, "strength": 0.1}, )", "sphere");
    EXPECT_FALSE(has(bumpedSphere.second, "ray triangle tangent frames"))
        << "the exact sphere's frame is analytic";
    const auto bumpedCube =
        passesAndBuffers(R"("bump": {"source": "noise", "scale": 4, "strength": 0.1}, )", "cube");
    EXPECT_TRUE(has(bumpedCube.second, "ray triangle tangent frames"));
}

}  // namespace
}  // namespace texmap
