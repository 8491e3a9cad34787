// The renderer creates only what a scene uses, read from what exists: every Vulkan object the
// engine's handles own is in the device's object registry (engine/gpu/object_registry.h), so the
// inventory below is what was really created (targets, read-back and staging included), compared
// with lists written out by hand. Anything extra, or missing, fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu_fixture.h"

namespace texmap {
namespace {

class LeaveOut : public test::GpuTest {
  protected:
    // Builds the scene, renders one 32x32 frame, and returns every object created meanwhile.
    std::vector<RegisteredObject> build(const std::string& json) {
        auto scene = parseScene(json, "leave-out.json");
        EXPECT_TRUE(scene) << scene.error().message;
        if (!scene) return {};
        const uint64_t mark = ctx().objects().mark();
        std::vector<RegisteredObject> out;
        {
            auto renderer = Renderer::create(ctx(), compiler(), *scene);
            EXPECT_TRUE(renderer) << renderer.error().message;
            if (!renderer) return {};
            FrameCapture capture(**renderer);
            auto frame = capture.render(scene->camera, {32, 32, 1});
            EXPECT_TRUE(frame) << frame.error().message;
            out = ctx().objects().since(mark);  // while they are alive
        }
        return out;
    }
};

// "type: label" of the objects alive at the end, without the memory and views every buffer and
// image has, sorted.
std::vector<std::string> inventory(const std::vector<RegisteredObject>& objects) {
    std::vector<std::string> out;
    for (const RegisteredObject& o : objects)
        if (o.alive && o.type != VK_OBJECT_TYPE_DEVICE_MEMORY &&
            o.type != VK_OBJECT_TYPE_IMAGE_VIEW)
            out.push_back(std::string(objectTypeName(o.type)) + ": " + o.label);
    std::sort(out.begin(), out.end());
    return out;
}

size_t countViews(const std::vector<RegisteredObject>& objects, VkImageViewType type) {
    return size_t(std::count_if(objects.begin(), objects.end(), [&](const RegisteredObject& o) {
        return o.type == VK_OBJECT_TYPE_IMAGE_VIEW && o.viewType == type;
    }));
}

const char* kStripesOnly = R"({
  "camera": {"position": [0, 0, 4]},
  "objects": [{"mesh": "sphere", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]], "blend": "hard"}},
              {"mesh": "cube", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,0,0],[0,0,1]], "blend": "hard"}}],
  "materials": {"unused": {"kind": "tiles", "size": 1, "colors": [[1,1,1],[0,0,0]]}}
})";

TEST_F(LeaveOut, StripesOnlySceneCreatesExactlyItsMeshesOnePipelineAndTheTarget) {
    const auto objects = build(kStripesOnly);
    // Two meshes, the materials (and their uniform slots with the surface pipeline's set 1 for
    // them) and frame uniforms; one pipeline shared by both objects (same kind and variant) and
    // nothing for the unused tiles material; no texture, sampler, noise table or compute pass;
    // the capture's colour and depth targets and read-back buffer.
    const std::vector<std::string> expected = {
        "buffer: frame uniforms",
        "buffer: indices of cube",
        "buffer: indices of sphere(rings=32,segments=64)",
        "buffer: material uniforms",
        "buffer: materials",
        "buffer: read-back buffer",
        "buffer: vertices of cube",
        "buffer: vertices of sphere(rings=32,segments=64)",
        "descriptor pool: frame pool",
        "descriptor pool: surface/stripes pool",
        "descriptor set layout: frame set 0",
        "descriptor set layout: surface/stripes set 0",
        "descriptor set layout: surface/stripes set 1",
        "image: colour target",
        "image: depth target",
        "pipeline layout: frame",
        "pipeline layout: surface/stripes",
        "pipeline: surface/stripes",
        "query pool: frame timestamps",
    };
    EXPECT_EQ(inventory(objects), expected);
    EXPECT_EQ(countViews(objects, VK_IMAGE_VIEW_TYPE_3D), 0u);
    EXPECT_EQ(countViews(objects, VK_IMAGE_VIEW_TYPE_2D), 2u) << "the two targets only";
    // No upload happened (no texture): no staging buffer came and went.
    for (const RegisteredObject& o : objects)
        EXPECT_TRUE(o.alive || o.type == VK_OBJECT_TYPE_SHADER_MODULE) << o.label;
}

TEST_F(LeaveOut, EachVariantInUseGetsItsPipeline) {
    const auto objects = build(R"({
      "camera": {"position": [0, 0, 4]},
      "objects": [{"mesh": "sphere", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]], "blend": "hard"}},
                  {"mesh": "cube", "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0,0,0]], "blend": "smooth"}},
                  {"mesh": "plane", "material": {"kind": "tiles", "size": 1, "colors": [[1,1,1],[0,0,0]]}}]})");
    std::vector<std::string> pipelines;
    for (const RegisteredObject& o : objects)
        if (o.type == VK_OBJECT_TYPE_PIPELINE) pipelines.push_back(o.label + " " + o.detail);
    ASSERT_EQ(pipelines.size(), 3u);
    EXPECT_NE(pipelines[0].find("surface/stripes variant smooth"), std::string::npos)
        << pipelines[0];
    EXPECT_NE(pipelines[1].find("surface/stripes variant hard"), std::string::npos) << pipelines[1];
    EXPECT_NE(pipelines[2].find("surface/tiles"), std::string::npos) << pipelines[2];
}

// Noise needs its tables; a baked field (3D image, its sampler, the bake pass) only where a
// material bakes.
TEST_F(LeaveOut, NoiseTablesAndBakedFieldsOnlyWhereUsed) {
    const std::string base = R"({"camera": {"position": [0, 0, 4]}, "objects": [
        {"mesh": "sphere", "material": {"kind": "marble", "strategy": "STRATEGY"}}]})";
    for (const std::string strategy : {"per-fragment", "baked"}) {
        std::string text = base;
        text.replace(text.find("STRATEGY"), 8, strategy);
        const auto objects = build(text);
        const auto items = inventory(objects);
        auto has = [&](const std::string& item) {
            return std::find(items.begin(), items.end(), item) != items.end();
        };
        const bool baked = strategy == "baked";
        EXPECT_TRUE(has("buffer: noise tables (seed 0)")) << strategy;
        EXPECT_EQ(has("image: baked field of objects[0].material"), baked) << strategy;
        EXPECT_EQ(has("sampler: baked fields"), baked) << strategy;
        EXPECT_EQ(has("pipeline: bake/marble"), baked) << strategy;
        EXPECT_EQ(countViews(objects, VK_IMAGE_VIEW_TYPE_3D), baked ? 1u : 0u) << strategy;
    }
}

// A textured material: its image, sampler and mip chain, and the staging buffer that uploaded
// it, which is gone after the upload (a transient object).
TEST_F(LeaveOut, TextureUploadLeavesItsImageAndSamplerAndNoStaging) {
    const std::string scene = R"({"camera": {"position": [0, 0, 4]}, "objects": [
        {"mesh": "plane", "material": {"kind": "image", "file": ")" TEXMAP_SOURCE_DIR
                              R"(/assets/textures/checker_fine.png"}}]})";
    const auto objects = build(scene);
    size_t images = 0, samplers = 0, staging = 0, stagingAlive = 0;
    for (const RegisteredObject& o : objects) {
        if (o.type == VK_OBJECT_TYPE_IMAGE && o.label.find("checker_fine.png") != std::string::npos)
            ++images;
        if (o.type == VK_OBJECT_TYPE_SAMPLER) ++samplers;
        if (o.type == VK_OBJECT_TYPE_BUFFER && o.label.rfind("staging upload of", 0) == 0) {
            ++staging;
            stagingAlive += o.alive ? 1 : 0;
        }
    }
    EXPECT_EQ(images, 1u);
    EXPECT_EQ(samplers, 1u);
    EXPECT_EQ(staging, 1u);
    EXPECT_EQ(stagingAlive, 0u);
}

// Bump mapping: a height-map bump brings its image and sampler and the bump code (its define in
// the fragment shader, its source in the pipeline's shading variant); a noise bump brings the
// noise tables and no image; a scene without bump has none of them.
TEST_F(LeaveOut, BumpTexturesAndBumpCodeOnlyWhereUsed) {
    struct Case {
        const char* name;
        std::string bump;  // the material's "bump" member, or empty
        bool image, noise;
        const char* variant;  // in the pipeline's detail
        const char* define;   // in the fragment shader's defines, or null for none
    };
    const Case cases[] = {
        {"none", "", false, false, "lambert, phong, no bump", nullptr},
        {"height",
         R"(, "bump": {"source": "height", "file": ")" TEXMAP_SOURCE_DIR
         R"(/assets/textures/bump_domes_height.png"})",
         true, false, "lambert, phong, height-map bump", "TEXMAP_BUMP_TEXTURE"},
        {"noise", R"(, "bump": {"source": "noise"})", false, true, "lambert, phong, noise bump",
         "TEXMAP_BUMP_NOISE"},
    };
    for (const Case& c : cases) {
        const std::string scene = R"({"camera": {"position": [0, 0, 4]}, "objects": [
            {"mesh": "sphere", "material": {"kind": "stripes", "width": 0.3,
             "colors": [[1,1,1],[0,0,0]])" +
                                  c.bump + "}}]}";
        auto parsed = parseScene(scene, "leave-out.json");
        ASSERT_TRUE(parsed) << parsed.error().message;
        auto renderer = Renderer::create(ctx(), compiler(), *parsed);
        ASSERT_TRUE(renderer) << renderer.error().message;
        bool bumpDefine = false;
        for (const auto& shader : (*renderer)->shaders())
            for (const auto& [name, value] : shader.source.defines)
                bumpDefine = bumpDefine || name.rfind("TEXMAP_BUMP", 0) == 0;
        EXPECT_EQ(bumpDefine, c.define != nullptr) << c.name;
        if (c.define) {
            bool found = false;
            for (const auto& shader : (*renderer)->shaders())
                found = found || shader.source.defines.count(c.define) == 1;
            EXPECT_TRUE(found) << c.name << ": " << c.define;
        }
        renderer->reset();

        const auto objects = build(scene);
        const auto items = inventory(objects);
        auto has = [&](const std::string& item) {
            return std::find(items.begin(), items.end(), item) != items.end();
        };
        size_t images = 0, samplers = 0, pipelines = 0;
        for (const RegisteredObject& o : objects) {
            if (!o.alive) continue;
            images += o.type == VK_OBJECT_TYPE_IMAGE &&
                              o.label.find("bump_domes_height.png") != std::string::npos
                          ? 1
                          : 0;
            samplers += o.type == VK_OBJECT_TYPE_SAMPLER ? 1 : 0;
            if (o.type == VK_OBJECT_TYPE_PIPELINE) {
                ++pipelines;
                EXPECT_NE(o.detail.find(c.variant), std::string::npos)
                    << c.name << ": " << o.detail;
            }
        }
        EXPECT_EQ(images, c.image ? 1u : 0u) << c.name;
        EXPECT_EQ(samplers, c.image ? 1u : 0u) << c.name;
        EXPECT_EQ(pipelines, 1u) << c.name;
        EXPECT_EQ(has("buffer: noise tables (seed 0)"), c.noise) << c.name;
    }
}

// Environment mapping (features/environment_cube.h): a scene that shows the panorama but reflects
// nothing builds no cube map, no conversion or mip pipelines and no cube sampler, and no shader
// of it has TEXMAP_REFLECT or TEXMAP_SKYBOX; one reflecting material brings exactly one cube
// image (one cube view), its sampler, the two compute pipelines, and the skybox.
TEST_F(LeaveOut, EnvironmentCubeOnlyWhereAMaterialReflects) {
    for (const char* reflectance : {"0", "0.5"}) {
        const bool reflects = std::string(reflectance) != "0";
        const std::string scene =
            R"({"camera": {"position": [0, 0, 4]}, "objects": [{"mesh": "sphere", "material":
                {"kind": "tiles", "size": 1, "colors": [[1,1,1],[0,0,0]], "reflectance": )" +
            std::string(reflectance) +
            R"(}}], "environment": {"image": ")" TEXMAP_SOURCE_DIR
            R"(/assets/hdri/courtyard.exr", "cube": {"size": 16}}})";
        auto parsed = parseScene(scene, "leave-out.json");
        ASSERT_TRUE(parsed) << parsed.error().message;
        {
            auto renderer = Renderer::create(ctx(), compiler(), *parsed);
            ASSERT_TRUE(renderer) << renderer.error().message;
            size_t reflect = 0, skybox = 0;
            for (const auto& shader : (*renderer)->shaders()) {
                reflect += shader.source.defines.count("TEXMAP_REFLECT");
                skybox += shader.source.defines.count("TEXMAP_SKYBOX");
            }
            EXPECT_EQ(reflect, reflects ? 1u : 0u) << reflectance;
            EXPECT_EQ(skybox, reflects ? 1u : 0u) << reflectance;
            std::map<std::string, std::string> leftOut;
            for (const LeftOutItem& l : (*renderer)->leftOut()) leftOut[l.what] = l.why;
            EXPECT_EQ(leftOut.count("the environment cube map, its conversion and mip passes "
                                    "(compute) and its sampler"),
                      reflects ? 0u : 1u);
        }
        const auto objects = build(scene);
        size_t cubeImages = 0, cubePipelines = 0, samplers = 0, cubeSamplers = 0;
        for (const RegisteredObject& o : objects) {
            if (!o.alive) continue;
            const bool cube = o.label.find("environment cube") != std::string::npos;
            cubeImages += o.type == VK_OBJECT_TYPE_IMAGE && cube ? 1 : 0;
            cubePipelines += o.type == VK_OBJECT_TYPE_PIPELINE && cube ? 1 : 0;
            samplers += o.type == VK_OBJECT_TYPE_SAMPLER ? 1 : 0;
            cubeSamplers += o.type == VK_OBJECT_TYPE_SAMPLER && cube ? 1 : 0;
        }
        EXPECT_EQ(cubeImages, reflects ? 1u : 0u) << reflectance;
        EXPECT_EQ(cubePipelines, reflects ? 2u : 0u) << reflectance;
        EXPECT_EQ(cubeSamplers, reflects ? 1u : 0u) << reflectance;
        EXPECT_EQ(samplers, reflects ? 2u : 1u) << "the panorama's sampler, and the cube's";
        EXPECT_EQ(countViews(objects, VK_IMAGE_VIEW_TYPE_CUBE), reflects ? 1u : 0u);
    }
}

// The left-out list names only features that exist, each with its reason.
TEST_F(LeaveOut, LeftOutListsTheFeaturesTheSceneDoesNotNeed) {
    auto scene = parseScene(kStripesOnly, "stripes-only.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto renderer = Renderer::create(ctx(), compiler(), *scene);
    ASSERT_TRUE(renderer) << renderer.error().message;
    std::map<std::string, std::string> leftOut;
    for (const LeftOutItem& l : (*renderer)->leftOut()) leftOut[l.what] = l.why;
    EXPECT_EQ(leftOut.count("environment image, its sampler and the background pipeline"), 1u);
    EXPECT_EQ(leftOut.count("noise tables (gradients, permutation)"), 1u);
    EXPECT_EQ(leftOut.count("baked noise fields (3D textures) and the bake pass (compute)"), 1u);
    EXPECT_EQ(leftOut.count("surface pipeline and shader for material kind \"tiles\""), 1u);
    EXPECT_EQ(leftOut.count("surface pipeline and shader for material kind \"stripes\""), 0u);
    EXPECT_EQ(leftOut.count("vertex and index buffers"), 0u);
}

}  // namespace
}  // namespace texmap
