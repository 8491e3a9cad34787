#include "wavefront_shade.h"

#include <map>
#include <tuple>

#include "../../../shaders/shared/gpu_types.h"
#include "../memory_barrier.h"
#include "../pipelines.h"
#include "ray_cast.h"

namespace texmap {

namespace {

// The materials that share one shade pipeline: same kind, variant and shading variant.
struct ShadeGroup {
    std::string kind;
    uint32_t variant = 0;
    uint32_t shading = 0;  // specialization constant 1 (core/surface_options.h, shadingVariant)
    std::vector<BindingDesc> materialBindings;  // set 1 (compute stage); empty: no set 1
    PassLayout layout;
    UniquePipeline pipeline;
};

// One shade pass: the materials of one queue (shadeQueueOfMaterial), one indirect dispatch.
// Materials that share a queue share a pipeline and have no set 1; a material with a set 1 has
// its queue alone.
struct ShadePass {
    std::vector<size_t> materials;
    uint32_t queue = 0;
    size_t group = 0;
    VkDescriptorSet set = VK_NULL_HANDLE;  // set 1 (of materials.front()), or null
};

class WavefrontShadeFeature final : public RenderFeature {
  public:
    const Scene* scene = nullptr;
    const WavefrontBuffers* wavefront = nullptr;
    std::vector<ShadeGroup> groups;
    std::vector<ShadePass> shaded;
    std::vector<MaterialBinding> bindings;
    bool environmentImage = false;
    bool skybox = false;  // the background from the environment cube
    PassLayout missLayout;
    UniquePipeline miss;

    Status buildPipelines(FeatureContext& fc, const SetDesc& frameSet) override;
    void recordCompute(const ComputeContext& c) override;
    std::vector<std::string> passes() const override;

    Status buildLayouts(FeatureContext& fc, const SetDesc& frameSet);
    Status buildGroupPipeline(FeatureContext& fc, ShadeGroup& g);
    Status buildMissPipeline(FeatureContext& fc);
};

Status WavefrontShadeFeature::buildLayouts(FeatureContext& fc, const SetDesc& frameSet) {
    SetDesc shared = frameSet;
    shared.capacity = 0;  // set 0 is allocated by the renderer
    TEXMAP_TRY_ASSIGN(
        missLayout,
        PassLayout::create(fc.ctx,
                           {"miss pass", {shared}, sizeof(gpu::ObjectConstants), kAllPassStages}));
    for (ShadeGroup& g : groups) {
        std::vector<SetDesc> sets = {shared};
        if (!g.materialBindings.empty()) {
            uint32_t count = 0;
            for (const ShadePass& p : shaded) count += &groups[p.group] == &g ? 1 : 0;
            sets.push_back({g.materialBindings, count});
        }
        TEXMAP_TRY_ASSIGN(
            g.layout, PassLayout::create(fc.ctx, {"shade/" + g.kind, sets,
                                                  sizeof(gpu::ObjectConstants), kAllPassStages}));
    }
    DescriptorWriter writer;
    for (ShadePass& p : shaded) {
        ShadeGroup& g = groups[p.group];
        if (g.materialBindings.empty()) continue;
        TEXMAP_TRY_ASSIGN(p.set, g.layout.allocate(1));
        for (const MaterialBinding& b : bindings)
            if (b.material == p.materials.front())
                writer.sampledImage(p.set, b.desc.binding, b.view, b.sampler);
    }
    writer.update(fc.ctx.device());
    return Ok{};
}

Status WavefrontShadeFeature::buildGroupPipeline(FeatureContext& fc, ShadeGroup& g) {
    const MaterialKind* kind = findMaterialKind(g.kind);
    const std::string materialFile = "materials/" + g.kind + ".glsl";
    auto defines = kind->shaderDefines(g.variant);
    defines.merge(shadingDefines(g.shading));
    std::string label = "wavefront_shade.comp.glsl + " + materialFile;
    for (const auto& [name, value] : defines) label += " + " + name;
    TEXMAP_TRY_ASSIGN(std::vector<uint32_t> spirv,
                      fc.compile({"wavefront_shade.comp.glsl",
                                  ShaderStage::Compute,
                                  defines,
                                  {{"texmap/material.glsl", materialFile}}},
                                 label));
    TEXMAP_TRY_ASSIGN(g.pipeline, createComputePipeline(fc.ctx, spirv, g.layout.pipelineLayout(),
                                                        {g.variant, g.shading}, "shade/" + g.kind));
    fc.ctx.objects().describe(g.pipeline.serial(),
                              "variant " + kind->variantName(g.variant) + ", " +
                                  shadingVariantName(g.shading) +
                                  " (specialization constants 0 = " + std::to_string(g.variant) +
                                  ", 1 = " + std::to_string(g.shading) + ")");
    return Ok{};
}

Status WavefrontShadeFeature::buildMissPipeline(FeatureContext& fc) {
    std::map<std::string, std::string> defines;
    if (environmentImage) defines["TEXMAP_ENVIRONMENT_IMAGE"] = "1";
    // The raster path's skybox rule (features/environment.cpp): a scene that reflects a cube made
    // from the panorama draws its background from that cube.
    if (skybox) defines["TEXMAP_SKYBOX"] = "1";
    std::string label = "wavefront_miss.comp.glsl";
    for (const auto& [name, value] : defines) label += " + " + name;
    TEXMAP_TRY_ASSIGN(
        std::vector<uint32_t> spirv,
        fc.compile({"wavefront_miss.comp.glsl", ShaderStage::Compute, defines, {}}, label));
    TEXMAP_TRY_ASSIGN(
        miss, createComputePipeline(fc.ctx, spirv, missLayout.pipelineLayout(), {}, "miss"));
    fc.ctx.objects().describe(miss.serial(), skybox ? "skybox from the environment cube"
                                             : environmentImage
                                                 ? "latitude-longitude environment image"
                                                 : "background colour");
    return Ok{};
}

Status WavefrontShadeFeature::buildPipelines(FeatureContext& fc, const SetDesc& frameSet) {
    if (!missLayout.pipelineLayout()) TEXMAP_TRY(buildLayouts(fc, frameSet));
    TEXMAP_TRY(buildMissPipeline(fc));
    for (ShadeGroup& g : groups) TEXMAP_TRY(buildGroupPipeline(fc, g));
    return Ok{};
}

// The passes write disjoint pixels of the same frame image, which synchronization validation
// cannot tell apart: a barrier orders each write after the previous pass's.
void frameWriteBarrier(VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT);
}

// Each pass reads its queue's count as its indirect dispatch (the ray-cast pass made it visible).
void WavefrontShadeFeature::recordCompute(const ComputeContext& c) {
    const VkCommandBuffer cmd = c.commands;
    gpu::ObjectConstants constants{};
    constants.indices = glm::uvec4(0, gpu::kMissQueue, c.band.firstRow, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, miss);
    vkCmdPushConstants(cmd, missLayout.pipelineLayout(), kAllPassStages, 0, sizeof constants,
                       &constants);
    vkCmdDispatchIndirect(cmd, wavefront->counts, gpu::kMissQueue * sizeof(gpu::ShadeQueueCount));
    VkPipeline bound = VK_NULL_HANDLE;
    for (const ShadePass& m : shaded) {
        frameWriteBarrier(cmd);
        const ShadeGroup& g = groups[m.group];
        if (g.pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, g.pipeline);
            bound = g.pipeline;
        }
        if (m.set)
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, g.layout.pipelineLayout(),
                                    1, 1, &m.set, 0, nullptr);
        constants.indices = glm::uvec4(0, m.queue, c.band.firstRow, 0);
        vkCmdPushConstants(cmd, g.layout.pipelineLayout(), kAllPassStages, 0, sizeof constants,
                           &constants);
        vkCmdDispatchIndirect(cmd, wavefront->counts, m.queue * sizeof(gpu::ShadeQueueCount));
    }
}

std::vector<std::string> WavefrontShadeFeature::passes() const {
    std::vector<std::string> out = {std::string("miss (wavefront_miss.comp.glsl): queue 0, ") +
                                    (skybox             ? "the skybox from the environment cube"
                                     : environmentImage ? "the latitude-longitude environment"
                                                        : "the background colour") +
                                    ", per band, indirect"};
    for (const ShadePass& m : shaded) {
        const ShadeGroup& g = groups[m.group];
        std::string names;
        for (size_t i : m.materials)
            names += (names.empty() ? "" : ", ") + scene->materials[i].name;
        out.push_back("shade " + names + " (wavefront_shade.comp.glsl + " + "materials/" + g.kind +
                      ".glsl, variant " + findMaterialKind(g.kind)->variantName(g.variant) + ", " +
                      shadingVariantName(g.shading) + "): queue " + std::to_string(m.queue) +
                      ", per band, indirect");
    }
    return out;
}

// Groups the used materials by (kind, variant, shading variant), as the surfaces feature does:
// one pipeline each, with the set-1 bindings now for the compute stage; and the group's passes,
// one per queue (shadeQueueOfMaterial).
void groupMaterials(const FeatureContext& fc, WavefrontShadeFeature& f) {
    std::map<std::tuple<std::string, uint32_t, uint32_t>, std::vector<size_t>> byKey;
    for (size_t i = 0; i < fc.scene.materials.size(); ++i) {
        if (!fc.needs.used[i]) continue;
        const MaterialDesc& m = fc.scene.materials[i];
        byKey[{m.kind, findMaterialKind(m.kind)->variant(m), shadingVariant(m.surface)}].push_back(
            i);
    }
    const std::vector<uint32_t> queueOf = shadeQueueOfMaterial(fc.scene, fc.needs);
    for (const auto& [key, materials] : byKey) {
        ShadeGroup g;
        g.kind = std::get<0>(key);
        g.variant = std::get<1>(key);
        g.shading = std::get<2>(key);
        for (const MaterialBinding& b : fc.materialBindings)
            if (b.material == materials.front()) {
                BindingDesc desc = b.desc;
                desc.stages = VK_SHADER_STAGE_COMPUTE_BIT;
                g.materialBindings.push_back(desc);
            }
        std::map<uint32_t, std::vector<size_t>> byQueue;
        for (size_t i : materials) byQueue[queueOf[i]].push_back(i);
        for (auto& [queue, shared] : byQueue)
            f.shaded.push_back({std::move(shared), queue, f.groups.size()});
        f.groups.push_back(std::move(g));
    }
}

Result<std::unique_ptr<RenderFeature>> createWavefrontShade(FeatureContext& fc) {
    auto f = std::make_unique<WavefrontShadeFeature>();
    f->scene = &fc.scene;
    f->wavefront = fc.wavefront;
    if (!f->wavefront) return makeError("wavefront shade: the ray-cast feature was not built");
    f->bindings = fc.materialBindings;
    f->environmentImage = fc.features.environmentImage;
    f->skybox = sceneReflects(fc.scene) && fc.scene.environment.cube.source == CubeSource::Panorama;
    groupMaterials(fc, *f);
    return std::unique_ptr<RenderFeature>(std::move(f));
}

std::string wavefrontShadeNotNeeded(const Scene&, const SceneFeatures&) {
    return "";  // the miss pass always runs
}

}  // namespace

const FeatureInfo kWavefrontShadeFeature = {
    "wavefront shade", "the miss pass and one shade pipeline per material kind and variant",
    wavefrontShadeNotNeeded, createWavefrontShade};

}  // namespace texmap
