#include "pipelines.h"

#include "vk_check.h"

namespace texmap {

namespace {

struct Specialization {
    std::vector<VkSpecializationMapEntry> entries;
    VkSpecializationInfo info{};
    explicit Specialization(const SpecializationValues& values) {
        for (uint32_t i = 0; i < values.size(); ++i)
            entries.push_back({i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
        info.mapEntryCount = uint32_t(entries.size());
        info.pMapEntries = entries.data();
        info.dataSize = values.size() * sizeof(uint32_t);
        info.pData = values.data();
    }
    const VkSpecializationInfo* get() const { return entries.empty() ? nullptr : &info; }
};

}  // namespace

Result<UniqueShaderModule> createShaderModule(Context& ctx, const std::vector<uint32_t>& spirv,
                                              const std::string& label) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size() * sizeof(uint32_t);
    info.pCode = spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
    UniqueShaderModule owned(ctx.objects(), module, label);
    ctx.objects().describe(owned.serial(), std::to_string(spirv.size() * 4) + " bytes of SPIR-V");
    return owned;
}

namespace {

// The shader stages: modules (kept alive until the pipeline exists) and specialization infos.
struct Stages {
    std::vector<UniqueShaderModule> modules;
    std::vector<Specialization> specializations;
    std::vector<VkPipelineShaderStageCreateInfo> infos;
    VkShaderStageFlags flags = 0;
};

Result<Stages> makeStages(Context& ctx, const GraphicsPipelineDesc& d) {
    Stages s;
    s.specializations.reserve(d.stages.size());  // the infos point into it
    for (const PipelineStage& stage : d.stages) {
        TEXMAP_TRY_ASSIGN(UniqueShaderModule module,
                          createShaderModule(ctx, *stage.spirv, d.label + " (shader)"));
        s.specializations.emplace_back(stage.constants);
        VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        info.stage = stage.stage;
        info.module = module;
        info.pName = "main";
        info.pSpecializationInfo = s.specializations.back().get();
        s.infos.push_back(info);
        s.flags |= stage.stage;
        s.modules.push_back(std::move(module));
    }
    if ((s.flags & VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT) && !ctx.enabled().tessellationShader)
        return makeError(d.label + ": tessellation shaders are not supported by " +
                         ctx.info().name);
    if (d.polygonMode != VK_POLYGON_MODE_FILL && !ctx.enabled().fillModeNonSolid)
        return makeError(d.label + ": wireframe (fillModeNonSolid) is not supported by " +
                         ctx.info().name);
    return s;
}

// The fixed-function state of texmap's graphics passes: one interleaved vertex binding, dynamic
// viewport and scissor, no culling (as the CPU reference, triangles are two-sided), one colour
// attachment without blending, reversed-Z depth (projection.h).
struct FixedFunction {
    VkVertexInputBindingDescription binding{};
    std::vector<VkVertexInputAttributeDescription> attributes;
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    VkPipelineTessellationStateCreateInfo tessellation{
        VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO};
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    VkPipelineColorBlendAttachmentState blendAttachment{};
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    VkDynamicState dynamicStates[3] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                       VK_DYNAMIC_STATE_CULL_MODE};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};

    FixedFunction(const FixedFunction&) = delete;  // members point at each other
    FixedFunction(const GraphicsPipelineDesc& d, bool tessellated) {
        binding = {0, d.vertices.stride, VK_VERTEX_INPUT_RATE_VERTEX};
        for (uint32_t i = 0; i < d.vertices.attributes.size(); ++i)
            attributes.push_back(
                {i, 0, d.vertices.attributes[i].first, d.vertices.attributes[i].second});
        if (!attributes.empty()) {
            vertexInput.vertexBindingDescriptionCount = 1;
            vertexInput.pVertexBindingDescriptions = &binding;
            vertexInput.vertexAttributeDescriptionCount = uint32_t(attributes.size());
            vertexInput.pVertexAttributeDescriptions = attributes.data();
        }
        assembly.topology = tessellated ? VK_PRIMITIVE_TOPOLOGY_PATCH_LIST : d.topology;
        tessellation.patchControlPoints = d.patchControlPoints;
        viewport.viewportCount = viewport.scissorCount = 1;
        raster.polygonMode = d.polygonMode;
        raster.cullMode = VK_CULL_MODE_NONE;
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        depth.depthTestEnable = d.depthFormat != VK_FORMAT_UNDEFINED && d.depthTest;
        depth.depthWriteEnable = depth.depthTestEnable;
        depth.depthCompareOp = d.depthCompare;
        blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                         VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
        blend.attachmentCount = 1;
        blend.pAttachments = &blendAttachment;
        dynamic.dynamicStateCount = d.dynamicCullMode ? 3 : 2;
        dynamic.pDynamicStates = dynamicStates;
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachmentFormats = &d.colorFormat;
        rendering.depthAttachmentFormat = d.depthFormat;
    }
};

}  // namespace

Result<UniquePipeline> createGraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& d) {
    TEXMAP_TRY_ASSIGN(const Stages stages, makeStages(ctx, d));
    const bool tessellated = (stages.flags & VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT) != 0;
    const FixedFunction state(d, tessellated);
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                      &state.rendering};
    info.stageCount = uint32_t(stages.infos.size());
    info.pStages = stages.infos.data();
    info.pVertexInputState = &state.vertexInput;
    info.pInputAssemblyState = &state.assembly;
    info.pTessellationState = tessellated ? &state.tessellation : nullptr;
    info.pViewportState = &state.viewport;
    info.pRasterizationState = &state.raster;
    info.pMultisampleState = &state.multisample;
    info.pDepthStencilState = &state.depth;
    info.pColorBlendState = &state.blend;
    info.pDynamicState = &state.dynamic;
    info.layout = d.layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    TEXMAP_VK(
        vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    UniquePipeline owned(ctx.objects(), pipeline, d.label);
    ctx.objects().setStages(owned.serial(), stages.flags);
    return owned;
}

Result<UniquePipeline> createComputePipeline(Context& ctx, const std::vector<uint32_t>& spirv,
                                             VkPipelineLayout layout,
                                             const SpecializationValues& constants,
                                             const std::string& label) {
    TEXMAP_TRY_ASSIGN(UniqueShaderModule module,
                      createShaderModule(ctx, spirv, label + " (shader)"));
    Specialization spec(constants);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = spec.get();
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    UniquePipeline owned(ctx.objects(), pipeline, label);
    ctx.objects().setStages(owned.serial(), VK_SHADER_STAGE_COMPUTE_BIT);
    return owned;
}

}  // namespace texmap
