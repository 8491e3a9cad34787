// Back-face culling of closed meshes (features/surfaces.cpp, SurfacesFeature::cullMode): a scene
// that holds every case where culling would change the picture if it were applied blindly (an
// open plane seen from below, a sphere around the camera, a sphere the near plane cuts open, a
// mirrored cube) beside closed meshes seen from outside, which are culled, matches the CPU
// reference (which never culls); the cull-every-mesh sabotage, which culls all of them, fails.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/scene.h"
#include "gpu_fixture.h"
#include "sabotage_regions.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

const char* const kScene = R"({
  "camera": {"position": [0, 0.4, 4], "target": [0, 0, 0], "fov": 60, "near": 0.5},
  "objects": [
    {"name": "closed cube, outside", "mesh": "cube", "transform": {"translate": [-1.6, 0.2, -1], "rotate": [20, 30, 0], "scale": 0.5},
     "material": {"kind": "tiles", "size": 0.3, "colors": [[0.9, 0.2, 0.2], [0.9, 0.9, 0.9]]}},
    {"name": "mirrored cube, outside", "mesh": "cube", "transform": {"translate": [1.6, 0.2, -1], "rotate": [10, -25, 0], "scale": [-0.5, 0.5, 0.5]},
     "material": {"kind": "tiles", "size": 0.3, "colors": [[0.2, 0.2, 0.9], [0.9, 0.9, 0.9]]}},
    {"name": "open plane seen from below", "mesh": "plane", "transform": {"translate": [0, 1.2, -1], "scale": 1.5},
     "material": {"kind": "stripes", "width": 0.2, "colors": [[0.2, 0.8, 0.2], [0.1, 0.1, 0.1]]}},
    {"name": "sphere the near plane cuts", "mesh": {"type": "sphere", "rings": 16, "segments": 32}, "transform": {"translate": [0.12, 0.3, 3.45], "scale": 0.1},
     "material": {"kind": "stripes", "width": 0.05, "colors": [[0.9, 0.6, 0.1], [0.3, 0.1, 0.0]]}},
    {"name": "sphere around the camera", "mesh": {"type": "sphere", "rings": 16, "segments": 32}, "transform": {"scale": 12},
     "material": {"kind": "stripes", "axis": "y", "width": 1.0, "colors": [[0.3, 0.4, 0.6], [0.5, 0.6, 0.8]]}}
  ],
  "lights": [{"type": "directional", "direction": [-0.3, -1, -0.5], "intensity": 0.8}],
  "ambient": [0.4, 0.4, 0.4]
})";

class Culling : public test::GpuTest {};

TEST_F(Culling, EveryCaseMatchesTheReferenceWhichNeverCulls) {
    auto scene = parseScene(kScene, test::testOutputDir("culling") + "/scene.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto renderer = Renderer::create(ctx(), compiler(), *scene);
    ASSERT_TRUE(renderer) << renderer.error().message;
    // The two cubes and both spheres are closed; the plane is open.
    const auto passes = (*renderer)->passes();
    EXPECT_TRUE(std::any_of(passes.begin(), passes.end(), [](const std::string& p) {
        return p.find("5 draws, 4 of closed meshes") != std::string::npos;
    }));
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1);
    ASSERT_TRUE(result) << result.error().message;
    std::printf("%s\n", formatStats(result->stats, CompareOptions{}).c_str());
    if (result->stats.failing > 0) {
        auto dir = writeComparisonImages(test::testOutputDir("culling/scene"), result->actual,
                                         result->expected, result->diff);
        ADD_FAILURE() << result->stats.failing << " failing pixels; images in "
                      << (dir ? *dir : "(could not write)");
    }
}

TEST_F(Culling, CullingEveryMeshFails) {
    auto scene = parseScene(kScene, test::testOutputDir("culling") + "/scene.json");
    ASSERT_TRUE(scene) << scene.error().message;
    RendererOptions sabotage;
    sabotage.defects = {"cull-every-mesh"};
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1, sabotage);
    ASSERT_TRUE(result) << result.error().message;
    std::printf("defect cull-every-mesh: %zu failing pixels\n", result->stats.failing);
    // The sky sphere's inside, the plane's underside and the cut sphere's inside vanish: about
    // half of the 55,506 measured when written.
    EXPECT_GE(result->stats.failing, 27000u) << "the defect went unnoticed";
    // On the four objects that blind culling breaks (the mirrored cube, whose winding the
    // defect does not turn over, so its front faces go; the plane, the cut sphere, the sky
    // sphere) and none on the closed cube seen from outside, whose culling is right (tests/
    // sabotage_regions.h: a pixel next to a broken object counts as its) [55506 on the four,
    // 0 elsewhere, when written; 538 of them on the mirrored cube].
    const test::RegionFailures on = test::failuresOnObjects(*scene, result->diff, {1, 2, 3, 4});
    std::printf("  %zu failing on the objects it breaks, %zu elsewhere\n", on.inside, on.outside);
    EXPECT_GE(on.inside, 27000u) << "the defect is not caught on the objects it breaks";
    EXPECT_EQ(on.outside, 0u) << "the comparison fails on the closed cube, whose culling is right";
}

}  // namespace
}  // namespace texmap
