// Indexed meshes against triangle soups, and the meshes' stiff cases, on the GPU (validation on)
// and in the CPU reference:
// - a soup of the same vertices (RendererOptions::soup, vkCmdDraw) gives the same frame bit for
//   bit as the indexed draw; a soup with face normals (flatSoup, "faceNormals": true) does not,
//   and both renders match the reference;
// - degenerate triangles (zero area, repeated indices) and a 1e-6 sliver draw nothing and make
//   no NaN, on both sides;
// each check with the deliberate defect that must make it fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu_fixture.h"
#include "reference/reference.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

const std::string kScenes = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/";

class Meshes : public test::GpuTest {
  protected:
    Scene load(const std::string& file, const std::vector<std::string>& overrides = {}) {
        auto scene = loadScene(kScenes + file, overrides);
        EXPECT_TRUE(scene) << scene.error().message;
        return scene ? std::move(scene).value() : Scene{};
    }
    Frame render(const Scene& scene, const RendererOptions& options, int w = 320, int h = 180) {
        auto renderer = Renderer::create(ctx(), compiler(), scene, options);
        EXPECT_TRUE(renderer) << renderer.error().message;
        if (!renderer) return {};
        auto frame = captureFrame(**renderer, {w, h, 1});
        EXPECT_TRUE(frame) << frame.error().message;
        return frame ? std::move(frame).value() : Frame{};
    }
    static RendererOptions soup(DefectSet defects = {}) {
        RendererOptions o;
        o.soup = true;
        o.defects = std::move(defects);
        return o;
    }
};

// Bitwise: every float of every pixel (and the coverage) identical.
bool bitwiseEqual(const Frame& a, const Frame& b) {
    return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
           !a.rgba.empty() &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) == 0 &&
           a.coverage == b.coverage;
}

size_t nanPixels(const Frame& f) {
    size_t n = 0;
    for (const glm::vec4& p : f.rgba)
        n += std::isnan(p.r) || std::isnan(p.g) || std::isnan(p.b) || std::isnan(p.a) ? 1 : 0;
    return n;
}

size_t coveredPixels(const Frame& f) {
    size_t n = 0;
    for (uint8_t c : f.coverage) n += c ? 1 : 0;
    return n;
}

TEST_F(Meshes, SoupMatchesIndexedBitForBit) {
    for (const char* file :
         {"default.json", "boxtextured.json", "triangles.json", "engine.json", "soup_flat.json"}) {
        SCOPED_TRACE(file);
        const Scene scene = load(file);
        const Frame indexed = render(scene, {});
        const Frame soupFrame = render(scene, soup());
        EXPECT_GT(coveredPixels(indexed), 0u);
        EXPECT_TRUE(bitwiseEqual(indexed, soupFrame)) << "the soup's frame differs";
    }
}

// The check can fail: a soup without each mesh's last triangle differs (triangles.json: both
// triangles are in view, unlike the box's last, which lies on a face turned away).
TEST_F(Meshes, SoupThatDropsATriangleDiffers) {
    const Scene scene = load("triangles.json");
    const Frame indexed = render(scene, {});
    const Frame broken = render(scene, soup({"soup-drops-last-triangle"}));
    EXPECT_FALSE(bitwiseEqual(indexed, broken));
}

// Face normals change the picture: the faceted sphere differs from the smooth one drawn from
// the same sphere mesh, and both match the reference (which receives the same flat soup).
TEST_F(Meshes, FlatSoupDiffersFromSmoothAndBothMatchTheReference) {
    const Scene flat = load("soup_flat.json");
    const Scene smooth = load("soup_flat.json", {"objects.1.mesh.faceNormals=false"});
    EXPECT_EQ(flat.objects[1].mesh->positions.size(), 3 * flat.objects[1].mesh->triangleCount());
    EXPECT_FALSE(bitwiseEqual(render(flat, {}), render(smooth, {})));
    for (const Scene* scene : {&flat, &smooth}) {
        for (bool asSoup : {false, true}) {
            RendererOptions options;
            options.soup = asSoup;
            auto result =
                test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1, options);
            ASSERT_TRUE(result) << result.error().message;
            EXPECT_EQ(result->stats.failing, 0u)
                << (scene == &flat ? "flat" : "smooth") << (asSoup ? " soup" : " indexed") << ": "
                << formatStats(result->stats, CompareOptions{});
        }
    }
}

// degenerate.json without its one proper triangle: zero-area triangles (collinear corners,
// repeated indices) and a sliver of aspect 1e-6 (height 2e-6 over a base of 2) cover no pixel
// centre at 320x180 (a pixel is about 0.02 units): nothing is drawn on the GPU, nothing is hit
// in the reference, and neither has a NaN.
TEST_F(Meshes, DegenerateTrianglesDrawNothingOnBothSides) {
    Scene scene = load("degenerate.json");
    ASSERT_EQ(scene.objects.size(), 2u);
    scene.objects.erase(scene.objects.begin());
    for (bool asSoup : {false, true}) {
        RendererOptions options;
        options.soup = asSoup;
        const Frame gpu = render(scene, options);
        ASSERT_TRUE(gpu.hasCoverage());
        EXPECT_EQ(coveredPixels(gpu), 0u) << (asSoup ? "soup" : "indexed");
        EXPECT_EQ(nanPixels(gpu), 0u);
    }
    reference::Options options = test::referenceOptions(ctx(), 320, 180, 1);
    auto reference = reference::render(scene, options);
    ASSERT_TRUE(reference) << reference.error().message;
    EXPECT_EQ(nanPixels(*reference), 0u);
    size_t hits = 0;
    for (uint32_t id : reference->region) hits += id != reference::kBackgroundRegion ? 1 : 0;
    EXPECT_EQ(hits, 0u);
    // The check can fail: "repairing" the repeated indices makes those triangles cover pixels.
    EXPECT_GT(coveredPixels(render(scene, RendererOptions{.defects = {"degenerate-repaired"}})),
              100u);
}

// The whole degenerate scene (with its proper triangle): no NaN on the GPU, the triangle is
// there.
TEST_F(Meshes, DegenerateSceneHasNoNaN) {
    const Scene scene = load("degenerate.json");
    for (bool asSoup : {false, true}) {
        RendererOptions options;
        options.soup = asSoup;
        const Frame gpu = render(scene, options);
        EXPECT_EQ(nanPixels(gpu), 0u);
        EXPECT_GT(coveredPixels(gpu), 1000u);
    }
}

// A model far from the origin (translated by 1e6, the camera with it) matches the reference:
// the host computes view x model in double and the GPU sees view-space positions only
// (camera-relative drawing). The check can fail: "world-space-float32" sends the positions
// through float32 world space first, where 1e6 keeps 1/16 of a unit: the box's corners at
// 1e6 + 0.03 +- 0.5 round by up to 1/32 (the offset 0.03 keeps them off the 1/16 grid):
// 5583 failing pixels when written.
TEST_F(Meshes, ModelFarFromTheOriginMatchesTheReference) {
    const std::vector<std::string> far = {
        R"(objects.0.transform={"translate": [1000000.03, 0.0, 0.0]})",
        "camera.position=[1000001.33, 1.1, 2.0]", "camera.target=[1000000.03, 0.0, 0.0]"};
    const Scene scene = load("boxtextured.json", far);
    auto result = test::compareWithReference(ctx(), compiler(), scene, 320, 180, 1);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->stats.failing, 0u) << formatStats(result->stats, CompareOptions{});
    EXPECT_GT(result->stats.coveredActual, 10000u) << "the box fills much of the frame";
    auto broken = test::compareWithReference(ctx(), compiler(), scene, 320, 180, 1,
                                             RendererOptions{.defects = {"world-space-float32"}});
    ASSERT_TRUE(broken) << broken.error().message;
    EXPECT_GT(broken->stats.failing, 2500u) << formatStats(broken->stats, CompareOptions{});
    std::printf("world-space-float32 on the box at 1e6: %zu failing pixels",
                size_t(broken->stats.failing));
    for (int r = 0; r < kBoundRuleCount; ++r)
        std::printf(", %zu in %s", broken->stats.ruleFailing[r], boundRuleName(r));
    std::printf("\n");
    // The box's textured faces move under their texels: the texture rule's pixels [5341 of the
    // 5583 when written; 73 in the position rule's, its edges].
    EXPECT_GT(broken->stats.ruleFailing[2], 2600u) << "not caught inside the texture rule's pixels";
}

}  // namespace
}  // namespace texmap
