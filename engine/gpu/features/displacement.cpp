#include "displacement.h"

#include <string>
#include <vector>

#include "../../../shaders/shared/gpu_types.h"
#include "../memory_barrier.h"
#include "../pipelines.h"
#include "../resources.h"
#include "core/displacement.h"
#include "core/scene_meshes.h"

namespace texmap {

namespace {

bool refinedByCompute(const MaterialDesc& m) {
    return m.surface.displacement.enabled &&
           m.surface.displacement.method == DisplacementMethod::Compute;
}

// One refinement: a base mesh drawn with one compute-displaced material.
struct Refinement {
    size_t material = 0;
    const Mesh* mesh = nullptr;
    uint32_t vertexCount = 0;
    Buffer base, sources;  // read by the pass only
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

struct RefinePipeline {
    uint32_t variant = 0, shading = 0;
    UniquePipeline pipeline;
};

class DisplacementFeature final : public RenderFeature {
  public:
    DisplacedMeshes published;
    std::vector<Refinement> refinements;
    std::vector<MaterialBinding> heightMaps;  // the materials' bump textures (height source)
    PassLayout layout;
    VkShaderStageFlags stages = kAllPassStages;  // FeatureContext::passStages
    std::vector<RefinePipeline> pipelines;

    Status buildPipelines(FeatureContext& fc, const SetDesc& frameSet) override;
    void recordPreparation(VkCommandBuffer cmd, VkDescriptorSet frameSet) override;
    std::vector<std::string> passes() const override {
        return {"displacement refinement (compute, " + std::to_string(refinements.size()) +
                " dispatches, before the first frame)"};
    }

    Status buildLayout(FeatureContext& fc, const SetDesc& frameSet);
};

Result<Refinement> refine(FeatureContext& fc, size_t material, const Mesh& mesh, GpuMesh& refined) {
    const uint32_t level =
        displacementLevel(fc.scene.materials[material].surface.displacement.level);
    const RefinedSize size = refinedSize(mesh, level);
    if (size.triangles > kMaxSceneTriangles || size.vertices >= UINT32_MAX)
        return makeError("displacement of " + mesh.name + " at level " + std::to_string(level) +
                         ": " + std::to_string(size.triangles) +
                         " refined triangles, above the scene budget of " +
                         std::to_string(kMaxSceneTriangles));
    const RefinedTopology topology = refineTopology(mesh, level);
    std::vector<gpu::DisplaceSource> sources(topology.vertices.size());
    for (size_t i = 0; i < sources.size(); ++i) {
        sources[i].base = glm::uvec4(topology.vertices[i].base, 0u);
        sources[i].weights = glm::vec4(glm::vec3(topology.vertices[i].weights), 0.0f);
    }
    // The base mesh's indexed vertices, as the pass reads them (12 floats each), whatever the
    // meshes feature drew (a soup's buffer has another order).
    const std::vector<gpu::Vertex> base = meshVertices(mesh);
    Refinement r;
    r.material = material;
    r.mesh = &mesh;
    r.vertexCount = uint32_t(sources.size());
    const std::string name = fc.scene.materials[material].name + " on " + mesh.name;
    TEXMAP_TRY_ASSIGN(r.base,
                      createBufferWithData(fc.ctx, base.data(), base.size() * sizeof(gpu::Vertex),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                           "displacement base vertices of " + name));
    TEXMAP_TRY_ASSIGN(r.sources, createBufferWithData(fc.ctx, sources.data(),
                                                      sources.size() * sizeof(gpu::DisplaceSource),
                                                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                      "displacement sources of " + name));
    TEXMAP_TRY_ASSIGN(refined.vertices, createBuffer(fc.ctx, sources.size() * sizeof(gpu::Vertex),
                                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                                     "refined vertices of " + name));
    TEXMAP_TRY_ASSIGN(
        refined.indices,
        createBufferWithData(fc.ctx, topology.indices.data(),
                             topology.indices.size() * sizeof(uint32_t),
                             VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "refined indices of " + name));
    refined.indexCount = uint32_t(topology.indices.size());
    refined.vertexCount = r.vertexCount;
    fc.ctx.objects().describe(refined.vertices.buffer.serial(),
                              std::to_string(size.vertices) + " vertices at level " +
                                  std::to_string(level) + ", " + std::to_string(size.vertexBytes) +
                                  " bytes");
    fc.ctx.objects().describe(refined.indices.buffer.serial(),
                              std::to_string(size.triangles) + " triangles, " +
                                  std::to_string(size.indexBytes) + " bytes");
    return r;
}

Status DisplacementFeature::buildLayout(FeatureContext& fc, const SetDesc& frameSet) {
    SetDesc shared = frameSet;
    shared.capacity = 0;  // set 0 is allocated by the renderer
    SetDesc own{
        {{gpu::kBindingRefineBase, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
         {gpu::kBindingRefineSources, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
          VK_SHADER_STAGE_COMPUTE_BIT},
         {gpu::kBindingRefineOut, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
        uint32_t(refinements.size())};
    // The height maps' binding, where the scene has a bump texture. Every set writes it (lavapipe
    // reads each binding of a bound set, written or not): a noise height, whose shader variant
    // does not declare it, gets the scene's first bump texture there, unread.
    if (!heightMaps.empty())
        own.bindings.push_back({gpu::kBindingBumpTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                VK_SHADER_STAGE_COMPUTE_BIT});
    TEXMAP_TRY_ASSIGN(layout, PassLayout::create(fc.ctx, {"displacement refinement",
                                                          {shared, own},
                                                          sizeof(gpu::ObjectConstants),
                                                          fc.passStages}));
    stages = fc.passStages;
    DescriptorWriter writer;
    for (Refinement& r : refinements) {
        TEXMAP_TRY_ASSIGN(r.set, layout.allocate(1));
        const MaterialBinding* height = heightMaps.empty() ? nullptr : &heightMaps.front();
        for (const MaterialBinding& b : heightMaps)
            if (b.material == r.material) height = &b;
        if (height)
            writer.sampledImage(r.set, gpu::kBindingBumpTexture, height->view, height->sampler);
        const GpuMesh& out = *published.find(r.material, r.mesh);
        writer.buffer(r.set, gpu::kBindingRefineBase, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                      r.base.buffer);
        writer.buffer(r.set, gpu::kBindingRefineSources, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                      r.sources.buffer);
        writer.buffer(r.set, gpu::kBindingRefineOut, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                      out.vertices.buffer);
    }
    writer.update(fc.ctx.device());
    return Ok{};
}

Status DisplacementFeature::buildPipelines(FeatureContext& fc, const SetDesc& frameSet) {
    if (!layout.pipelineLayout()) TEXMAP_TRY(buildLayout(fc, frameSet));
    pipelines.clear();
    for (Refinement& r : refinements) {
        const MaterialDesc& m = fc.scene.materials[r.material];
        const uint32_t variant = findMaterialKind(m.kind)->variant(m);
        const uint32_t shading = shadingVariant(m.surface);
        r.pipeline = VK_NULL_HANDLE;
        for (const RefinePipeline& p : pipelines)
            if (p.variant == variant && p.shading == shading) r.pipeline = p.pipeline;
        if (r.pipeline) continue;
        const auto defines = shadingDefines(shading);
        std::string label = "displace_refine.comp.glsl";
        for (const auto& [name, value] : defines) label += " + " + name;
        TEXMAP_TRY_ASSIGN(
            std::vector<uint32_t> spirv,
            fc.compile({"displace_refine.comp.glsl", ShaderStage::Compute, defines, {}}, label));
        TEXMAP_TRY_ASSIGN(UniquePipeline pipeline,
                          createComputePipeline(fc.ctx, spirv, layout.pipelineLayout(),
                                                {variant, shading}, "displacement refinement"));
        fc.ctx.objects().describe(pipeline.serial(), shadingVariantName(shading));
        r.pipeline = pipeline;
        pipelines.push_back({variant, shading, std::move(pipeline)});
    }
    return Ok{};
}

// One dispatch per refinement (64 vertices a group), then the refined vertices are made visible
// to the surface pass's vertex input.
void DisplacementFeature::recordPreparation(VkCommandBuffer cmd, VkDescriptorSet frameSet) {
    for (const Refinement& r : refinements) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.pipeline);
        const VkDescriptorSet sets[2] = {frameSet, r.set};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.pipelineLayout(), 0, 2,
                                sets, 0, nullptr);
        gpu::ObjectConstants constants{};
        constants.indices = glm::uvec4(uint32_t(r.material), r.vertexCount, 0, 0);
        vkCmdPushConstants(cmd, layout.pipelineLayout(), stages, 0, sizeof constants, &constants);
        vkCmdDispatch(cmd, (r.vertexCount + 63) / 64, 1, 1);
    }
    if (!refinements.empty())
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                      VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
}

Result<std::unique_ptr<RenderFeature>> createDisplacement(FeatureContext& fc) {
    auto feature = std::make_unique<DisplacementFeature>();
    for (const MaterialBinding& b : fc.materialBindings)
        if (b.desc.binding == gpu::kBindingBumpTexture) feature->heightMaps.push_back(b);
    for (const SceneObject& o : fc.scene.objects) {
        const MaterialDesc& m = fc.scene.materials[o.material];
        if (!refinedByCompute(m) || feature->published.find(o.material, o.mesh.get())) continue;
        GpuMesh refined;
        TEXMAP_TRY_ASSIGN(Refinement r, refine(fc, o.material, *o.mesh, refined));
        feature->published.meshes.emplace(std::make_pair(o.material, o.mesh.get()),
                                          std::move(refined));
        feature->refinements.push_back(std::move(r));
    }
    fc.displaced = &feature->published;
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string displacementNotNeeded(const Scene& scene, const SceneFeatures&) {
    for (const SceneObject& o : scene.objects)
        if (refinedByCompute(scene.materials[o.material])) return "";
    return "no object's material displaces by the compute refinement (\"method\": \"compute\")";
}

}  // namespace

const FeatureInfo kDisplacementFeature = {
    "displacement", "refined vertex and index buffers and the refinement pass (compute)",
    displacementNotNeeded, createDisplacement};

}  // namespace texmap
