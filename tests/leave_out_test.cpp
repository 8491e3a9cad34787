// The renderer creates only what a scene uses: a stripes-only scene gets no cube map, no 3D
// texture, no noise table and no tessellation pipeline (checked on what Renderer::create actually
// made, not on the derived feature flags alone).
#include <gtest/gtest.h>

#include "core/scene.h"
#include "gpu/renderer.h"
#include "gpu_fixture.h"

namespace texmap {
namespace {

class LeaveOut : public test::GpuTest {};

const char* kStripesOnly = R"({
  "camera": {"position": [0, 0, 4]},
  "objects": [{"mesh": "sphere", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]], "blend": "hard"}},
              {"mesh": "cube", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,0,0],[0,0,1]], "blend": "hard"}}],
  "materials": {"unused": {"kind": "tiles", "size": 1, "colors": [[1,1,1],[0,0,0]]}}
})";

TEST_F(LeaveOut, StripesOnlySceneBuildsNoTexturesTablesOrTessellation) {
    auto scene = parseScene(kStripesOnly, "stripes-only.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto renderer = Renderer::create(ctx(), compiler(), *scene);
    ASSERT_TRUE(renderer) << renderer.error().message;
    const Renderer& r = **renderer;
    EXPECT_FALSE(r.hasBuilt(BuiltKind::CubeMap));
    EXPECT_FALSE(r.hasBuilt(BuiltKind::Image3D));
    EXPECT_FALSE(r.hasBuilt(BuiltKind::NoiseTable));
    EXPECT_FALSE(r.hasBuilt(BuiltKind::TessellationPipeline));
    EXPECT_FALSE(r.hasBuilt(BuiltKind::Image2D)) << "no environment image, no image material";
    EXPECT_FALSE(r.hasBuilt(BuiltKind::Sampler));

    // What it did build: one surface pipeline (two objects share the hard-stripes variant), and
    // no pipeline or shader for the tiles material nobody uses.
    int surfacePipelines = 0;
    for (const BuiltItem& b : r.built()) {
        if (b.kind == BuiltKind::GraphicsPipeline) {
            ++surfacePipelines;
            EXPECT_EQ(b.name, "surface/stripes");
        }
        EXPECT_EQ(b.name.find("tiles"), std::string::npos) << b.name;
    }
    EXPECT_EQ(surfacePipelines, 1);
    bool saysTilesLeftOut = false, saysCubeLeftOut = false;
    for (const LeftOutItem& l : r.leftOut()) {
        saysTilesLeftOut = saysTilesLeftOut || l.what.find("\"tiles\"") != std::string::npos;
        saysCubeLeftOut = saysCubeLeftOut || l.what.find("cube map") != std::string::npos;
    }
    EXPECT_TRUE(saysTilesLeftOut);
    EXPECT_TRUE(saysCubeLeftOut);
}

TEST_F(LeaveOut, EachVariantInUseGetsItsPipeline) {
    auto scene = parseScene(R"({
      "camera": {"position": [0, 0, 4]},
      "objects": [{"mesh": "sphere", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]], "blend": "hard"}},
                  {"mesh": "cube", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]], "blend": "smooth"}},
                  {"mesh": "plane", "material": {"kind": "tiles", "size": 1, "colors": [[1,1,1],[0,0,0]]}}]})",
                            "variants.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto renderer = Renderer::create(ctx(), compiler(), *scene);
    ASSERT_TRUE(renderer) << renderer.error().message;
    std::vector<std::string> pipelines;
    for (const BuiltItem& b : (*renderer)->built())
        if (b.kind == BuiltKind::GraphicsPipeline) pipelines.push_back(b.name + " " + b.detail);
    ASSERT_EQ(pipelines.size(), 3u);
    EXPECT_NE(pipelines[0].find("surface/stripes variant smooth"), std::string::npos)
        << pipelines[0];
    EXPECT_NE(pipelines[1].find("surface/stripes variant hard"), std::string::npos) << pipelines[1];
    EXPECT_NE(pipelines[2].find("surface/tiles"), std::string::npos) << pipelines[2];
}

// Noise needs its tables, and a 3D texture with its bake pass only where a material bakes.
TEST_F(LeaveOut, NoiseTablesAndBakedTexturesOnlyWhereUsed) {
    const std::string base = R"({"camera": {"position": [0, 0, 4]}, "objects": [
        {"mesh": "sphere", "material": {"kind": "marble", "strategy": "STRATEGY"}}]})";
    for (const std::string strategy : {"per-fragment", "baked"}) {
        std::string text = base;
        text.replace(text.find("STRATEGY"), 8, strategy);
        auto scene = parseScene(text, "noise.json");
        ASSERT_TRUE(scene) << scene.error().message;
        auto renderer = Renderer::create(ctx(), compiler(), *scene);
        ASSERT_TRUE(renderer) << renderer.error().message;
        const Renderer& r = **renderer;
        EXPECT_TRUE(r.hasBuilt(BuiltKind::NoiseTable)) << strategy;
        EXPECT_EQ(r.hasBuilt(BuiltKind::Image3D), strategy == "baked") << strategy;
        EXPECT_EQ(r.hasBuilt(BuiltKind::ComputePipeline), strategy == "baked") << strategy;
        EXPECT_FALSE(r.hasBuilt(BuiltKind::CubeMap));
        EXPECT_FALSE(r.hasBuilt(BuiltKind::TessellationPipeline));
        auto frame = (*renderer)->render({32, 32, 1});
        ASSERT_TRUE(frame) << frame.error().message;
    }
}

}  // namespace
}  // namespace texmap
