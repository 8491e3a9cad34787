#include "environment.h"

#include <map>

#include "../../../shaders/shared/gpu_types.h"
#include "../pipelines.h"
#include "../resources.h"
#include "../samplers.h"
#include "core/texture_image.h"
#include "feature_keys.h"

namespace texmap {

namespace {

class EnvironmentFeature final : public RenderFeature {
  public:
    Image image;
    UniqueSampler sampler;
    PassLayout layout;
    UniquePipeline background;

    std::vector<BindingDesc> frameBindings() const override {
        // The compute path's miss pass (wavefront_shade.h) samples it too.
        return {{gpu::kBindingEnvironment, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                 VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT}};
    }
    void writeFrameBindings(DescriptorWriter& w, VkDescriptorSet set) const override {
        w.sampledImage(set, gpu::kBindingEnvironment, image.view, sampler);
    }
    Status buildPipelines(FeatureContext& fc, const SetDesc& frameSet) override;
    void recordDraws(const DrawContext& dc) override;
};

Status EnvironmentFeature::buildPipelines(FeatureContext& fc, const SetDesc& frameSet) {
    if (fc.options.path == RenderPath::Compute) return Ok{};  // the miss pass draws it there
    if (!layout.pipelineLayout()) {
        SetDesc shared = frameSet;
        shared.capacity = 0;
        TEXMAP_TRY_ASSIGN(layout, PassLayout::create(fc.ctx, {"background pass",
                                                              {shared},
                                                              sizeof(gpu::ObjectConstants),
                                                              fc.passStages}));
    }
    TEXMAP_TRY_ASSIGN(
        std::vector<uint32_t> vertex,
        fc.compile({"background.vert.glsl", ShaderStage::Vertex, {}, {}}, "background.vert.glsl"));
    // A scene that reflects has the environment cube (environment_cube.h): the skybox draws the
    // background from it; otherwise the lat-long image is looked up along each ray.
    // (From the panorama only: a cube of the surroundings holds the scene's own objects.)
    const bool skybox =
        sceneReflects(fc.scene) && fc.scene.environment.cube.source == CubeSource::Panorama;
    std::map<std::string, std::string> defines;
    if (skybox) defines["TEXMAP_SKYBOX"] = "1";
    TEXMAP_TRY_ASSIGN(
        std::vector<uint32_t> fragment,
        fc.compile({"background.frag.glsl", ShaderStage::Fragment, defines, {}},
                   skybox ? "background.frag.glsl (skybox)" : "background.frag.glsl"));
    GraphicsPipelineDesc desc;
    desc.label = "background";
    desc.stages = {{VK_SHADER_STAGE_VERTEX_BIT, &vertex, {}},
                   {VK_SHADER_STAGE_FRAGMENT_BIT, &fragment, {}}};
    desc.layout = layout.pipelineLayout();
    desc.colorFormat = fc.options.colorFormat;
    desc.depthFormat = fc.options.depthFormat;
    desc.depthTest = false;  // drawn first; the surfaces cover it
    TEXMAP_TRY_ASSIGN(background, createGraphicsPipeline(fc.ctx, desc));
    fc.ctx.objects().describe(background.serial(), skybox ? "skybox from the environment cube"
                                                          : "latitude-longitude environment image");
    return Ok{};
}

void EnvironmentFeature::recordDraws(const DrawContext& dc) {
    if (!background) return;  // the compute path
    gpu::ObjectConstants none{};
    vkCmdPushConstants(dc.commands, layout.pipelineLayout(), dc.passStages, 0, sizeof none, &none);
    vkCmdBindPipeline(dc.commands, VK_PIPELINE_BIND_POINT_GRAPHICS, background);
    vkCmdDraw(dc.commands, 3, 1, 0, 0);  // one triangle over the screen
}

Result<std::unique_ptr<RenderFeature>> createEnvironment(FeatureContext& fc) {
    auto feature = std::make_unique<EnvironmentFeature>();
    const std::string& file = fc.scene.environment.image;
    TEXMAP_TRY_ASSIGN(TextureImage texels, loadTextureImage(file, ColorRole::Color));
    ImageDesc desc;
    desc.name = "environment " + file;
    desc.kind = ImageKind::Image2D;
    desc.format = texels.format == TexelFormat::Rgba32Float  ? VK_FORMAT_R32G32B32A32_SFLOAT
                  : texels.format == TexelFormat::Rgba8Unorm ? VK_FORMAT_R8G8B8A8_UNORM
                                                             : VK_FORMAT_R8G8B8A8_SRGB;
    desc.width = uint32_t(texels.width);
    desc.height = uint32_t(texels.height);
    desc.mipLevels = 1;  // one level, so the u seam cannot pick a coarse mip
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    TEXMAP_TRY_ASSIGN(feature->sampler,
                      createSampler(fc.ctx, latLongSamplerDesc("environment", desc.format)));
    TEXMAP_TRY_ASSIGN(feature->image, createImage(fc.ctx, desc));
    TEXMAP_TRY(uploadImage(fc.ctx, feature->image, texels.texels.data(), texels.texels.size()));
    if (texels.sanitizedTexels)
        fc.ctx.objects().describe(
            feature->image.image.serial(),
            std::to_string(texels.width) + "x" + std::to_string(texels.height) + " " +
                texelFormatName(texels.format) + ", " + std::to_string(texels.sanitizedTexels) +
                " NaN/Inf texels replaced");
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string environmentNotNeeded(const Scene&, const SceneFeatures& f) {
    return f.environmentImage ? ""
                              : "the scene has no environment.image (background is a clear colour)";
}

}  // namespace

// The image, and whether the background is the skybox: the colour and intensity are frame
// uniforms, written every frame.
std::string environmentKey(const Scene& scene, const SceneNeeds&) {
    const bool skybox =
        sceneReflects(scene) && scene.environment.cube.source == CubeSource::Panorama;
    return joinKey({fileStamp(scene.environment.image), skybox ? "skybox" : ""});
}

const FeatureInfo kEnvironmentFeature = {
    "environment", "environment image, its sampler and the background pipeline",
    environmentNotNeeded, createEnvironment, environmentKey};

}  // namespace texmap
