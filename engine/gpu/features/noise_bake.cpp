#include "noise_bake.h"

#include <glm/gtc/matrix_transform.hpp>

#include "../../../shaders/shared/gpu_types.h"
#include "../pipelines.h"
#include "../resources.h"
#include "../samplers.h"
#include "feature_keys.h"

namespace texmap {

namespace {

constexpr VkFormat kBakedFieldFormat = VK_FORMAT_R32_SFLOAT;

struct BakedField {
    size_t material = 0;
    Image image;
    VkDescriptorSet writeSet = VK_NULL_HANDLE;  // image3D, bake pass
    VkPipeline pipeline = VK_NULL_HANDLE;       // one of pipelines, by (kind, variant)
};

class NoiseBakeFeature final : public RenderFeature {
  public:
    UniqueSampler sampler;
    std::vector<BakedField> fields;
    PassLayout layout;  // set 0 (shared) + set 1: the storage image written
    struct Pipeline {
        std::string kind;
        uint32_t variant = 0;
        UniquePipeline pipeline;
    };
    std::vector<Pipeline> pipelines;
    const Scene* scene = nullptr;

    VkShaderStageFlags stages = kAllPassStages;  // FeatureContext::passStages
    Status buildPipelines(FeatureContext& fc, const SetDesc& frameSet) override;
    void recordPreparation(VkCommandBuffer cmd, VkDescriptorSet frameSet) override;
};

Status NoiseBakeFeature::buildPipelines(FeatureContext& fc, const SetDesc& frameSet) {
    SetDesc write{
        {{gpu::kBindingBakedField, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
        uint32_t(fields.size())};
    if (!layout.pipelineLayout()) {
        SetDesc shared = frameSet;
        shared.capacity = 0;  // set 0 is allocated by the renderer
        TEXMAP_TRY_ASSIGN(layout, PassLayout::create(fc.ctx, {"bake pass",
                                                              {shared, write},
                                                              sizeof(gpu::ObjectConstants),
                                                              fc.passStages}));
        stages = fc.passStages;
        DescriptorWriter writer;
        for (BakedField& f : fields) {
            TEXMAP_TRY_ASSIGN(f.writeSet, layout.allocate(1));
            writer.storageImage(f.writeSet, gpu::kBindingBakedField, f.image.view);
        }
        writer.update(fc.ctx.device());
    }
    pipelines.clear();
    for (BakedField& f : fields) {
        const MaterialDesc& m = fc.scene.materials[f.material];
        const uint32_t variant = findMaterialKind(m.kind)->variant(m);
        f.pipeline = VK_NULL_HANDLE;
        for (const Pipeline& p : pipelines)
            if (p.kind == m.kind && p.variant == variant) f.pipeline = p.pipeline;
        if (f.pipeline) continue;
        const std::string materialFile = "materials/" + m.kind + ".glsl";
        TEXMAP_TRY_ASSIGN(std::vector<uint32_t> spirv,
                          fc.compile({"bake_field.comp.glsl",
                                      ShaderStage::Compute,
                                      {},
                                      {{"texmap/material.glsl", materialFile}}},
                                     "bake_field.comp.glsl + " + materialFile));
        TEXMAP_TRY_ASSIGN(UniquePipeline pipeline,
                          createComputePipeline(fc.ctx, spirv, layout.pipelineLayout(), {variant},
                                                "bake/" + m.kind));
        fc.ctx.objects().describe(pipeline.serial(),
                                  "variant " + findMaterialKind(m.kind)->variantName(variant));
        f.pipeline = pipeline;
        pipelines.push_back({m.kind, variant, std::move(pipeline)});
    }
    return Ok{};
}

// One dispatch per baked material, 8x8x1 invocations a group, each leaving its image ready to
// sample.
void NoiseBakeFeature::recordPreparation(VkCommandBuffer cmd, VkDescriptorSet frameSet) {
    for (BakedField& f : fields) {
        transitionImage(cmd, f.image, VK_IMAGE_LAYOUT_GENERAL);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, f.pipeline);
        const VkDescriptorSet sets[2] = {frameSet, f.writeSet};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.pipelineLayout(), 0, 2,
                                sets, 0, nullptr);
        gpu::ObjectConstants constants{};
        constants.indices = glm::uvec4(uint32_t(f.material), 0, 0, 0);
        vkCmdPushConstants(cmd, layout.pipelineLayout(), stages, 0, sizeof constants, &constants);
        const uint32_t n = f.image.desc.width;
        vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, n);
        transitionImage(cmd, f.image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
}

Result<std::unique_ptr<RenderFeature>> createNoiseBake(FeatureContext& fc) {
    auto feature = std::make_unique<NoiseBakeFeature>();
    feature->scene = &fc.scene;
    TEXMAP_TRY(requireFormatFeatures(
        fc.ctx, kBakedFieldFormat,
        VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
        "baked noise (R32_SFLOAT storage image, sampled with linear filtering)"));
    SamplerDesc sampler;
    sampler.label = "baked fields";  // trilinear in u, v, w; clamp to edge
    sampler.wrapU = sampler.wrapV = sampler.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    TEXMAP_TRY_ASSIGN(feature->sampler, createSampler(fc.ctx, sampler));
    for (size_t i = 0; i < fc.scene.materials.size(); ++i) {
        const auto& need = fc.needs.materials[i].bakedField;
        if (!need) continue;
        const BakeDomain& d = need->domain;
        ImageDesc desc;
        desc.name = "baked field of " + fc.scene.materials[i].name;
        desc.kind = ImageKind::Image3D;
        desc.format = kBakedFieldFormat;
        desc.width = desc.height = desc.depth = uint32_t(d.resolution);
        desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        BakedField field;
        field.material = i;
        TEXMAP_TRY_ASSIGN(field.image, createImage(fc.ctx, desc));
        fc.ctx.objects().describe(
            field.image.image.serial(),
            std::to_string(d.resolution) + "^3 R32F over q-box " + std::to_string(d.extent.x) +
                " x " + std::to_string(d.extent.y) + " x " + std::to_string(d.extent.z));
        fc.materialBindings.push_back({i,
                                       {need->binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                        VK_SHADER_STAGE_FRAGMENT_BIT},
                                       field.image.view,
                                       feature->sampler});
        feature->fields.push_back(std::move(field));
    }
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string noiseBakeNotNeeded(const Scene&, const SceneFeatures& f) {
    return f.bakedFields ? "" : "no material bakes its noise";
}

}  // namespace

// Per baked material: its parameters (the bake reads them packed) and domain, and the tables.
std::string noiseBakeKey(const Scene& scene, const SceneNeeds& needs) {
    std::vector<std::string> parts = {std::to_string(scene.noiseSeed)};
    for (size_t i = 0; i < needs.materials.size(); ++i)
        if (const auto& baked = needs.materials[i].bakedField)
            parts.insert(parts.end(),
                         {std::to_string(i), std::to_string(baked->binding),
                          bakeDomainKey(baked->domain), materialKey(scene.materials[i])});
    return joinKey(parts);
}

const FeatureInfo kNoiseBakeFeature = {
    "noise bake", "baked noise fields (3D textures) and the bake pass (compute)",
    noiseBakeNotNeeded, createNoiseBake, noiseBakeKey};

}  // namespace texmap
