#include "texture_probe.h"

#include <algorithm>
#include <cstring>

#include "pipelines.h"
#include "vk_check.h"

namespace texmap {

struct TextureProbe::Impl {
    Context& ctx;
    std::vector<uint32_t> spirv;
    Image texture2D, texture3D;  // the one not under test is a 1x1 stand-in
    UniqueDescriptorSetLayout setLayout;
    UniquePipelineLayout layout;
    UniqueDescriptorPool pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::vector<std::pair<uint32_t, UniquePipeline>> pipelines;  // by mode
    UniqueQueryPool queries;
    explicit Impl(Context& c) : ctx(c) {}

    Result<Image> upload(ImageKind kind, uint32_t w, uint32_t h, uint32_t d,
                         const std::vector<uint8_t>& texels, bool mipmaps) {
        ImageDesc desc{"probe texture",
                       kind,
                       VK_FORMAT_R8G8B8A8_UNORM,
                       w,
                       h,
                       d,
                       mipmaps ? 0u : 1u,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
        TEXMAP_TRY_ASSIGN(Image image, createImage(ctx, desc));
        TEXMAP_TRY(uploadImage(ctx, image, texels.data(), texels.size()));
        return image;
    }

    Result<VkPipeline> pipeline(ProbeMode mode) {
        for (const auto& [m, p] : pipelines)
            if (m == uint32_t(mode)) return p.get();
        TEXMAP_TRY_ASSIGN(UniquePipeline p,
                          createComputePipeline(ctx, spirv, layout, {uint32_t(mode)}));
        VkPipeline raw = p.get();
        pipelines.emplace_back(uint32_t(mode), std::move(p));
        return raw;
    }
};

TextureProbe::TextureProbe(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TextureProbe::~TextureProbe() = default;

Result<std::unique_ptr<TextureProbe>> TextureProbe::create(Context& ctx, ShaderCompiler& compiler) {
    auto impl = std::make_unique<Impl>(ctx);
    Impl& p = *impl;
    TEXMAP_TRY_ASSIGN(CompiledShader shader,
                      compiler.compile({"texture_probe.comp.glsl", ShaderStage::Compute, {}, {}}));
    p.spirv = std::move(shader.spirv);
    const std::vector<uint8_t> grey = {128, 128, 128, 255};
    TEXMAP_TRY_ASSIGN(p.texture2D, p.upload(ImageKind::Image2D, 1, 1, 1, grey, false));
    TEXMAP_TRY_ASSIGN(p.texture3D, p.upload(ImageKind::Image3D, 1, 1, 1, grey, false));

    const VkDescriptorSetLayoutBinding bindings[4] = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layoutInfo.bindingCount = 4;
    layoutInfo.pBindings = bindings;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateDescriptorSetLayout(ctx.device(), &layoutInfo, nullptr, &setLayout));
    p.setLayout = UniqueDescriptorSetLayout(ctx.device(), setLayout);
    VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::TextureProbeConstants)};
    VkPipelineLayoutCreateInfo pipelineLayoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pipelineLayoutInfo.setLayoutCount = 1;
    pipelineLayoutInfo.pSetLayouts = &setLayout;
    pipelineLayoutInfo.pushConstantRangeCount = 1;
    pipelineLayoutInfo.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreatePipelineLayout(ctx.device(), &pipelineLayoutInfo, nullptr, &layout));
    p.layout = UniquePipelineLayout(ctx.device(), layout);
    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                                           {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateDescriptorPool(ctx.device(), &poolInfo, nullptr, &pool));
    p.pool = UniqueDescriptorPool(ctx.device(), pool);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &setLayout;
    TEXMAP_VK(vkAllocateDescriptorSets(ctx.device(), &alloc, &p.set));
    VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    queryInfo.queryCount = 2;
    VkQueryPool queries = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateQueryPool(ctx.device(), &queryInfo, nullptr, &queries));
    p.queries = UniqueQueryPool(ctx.device(), queries);
    return std::unique_ptr<TextureProbe>(new TextureProbe(std::move(impl)));
}

Result<std::vector<std::vector<uint8_t>>> TextureProbe::setTexture(
    ImageKind kind, uint32_t width, uint32_t height, uint32_t depth,
    const std::vector<uint8_t>& rgba8, bool mipmaps) {
    Impl& p = *impl_;
    TEXMAP_TRY_ASSIGN(Image image, p.upload(kind, width, height, depth, rgba8, mipmaps));
    std::vector<std::vector<uint8_t>> levels;
    for (uint32_t level = 0; level < image.desc.mipLevels; ++level) {
        TEXMAP_TRY_ASSIGN(std::vector<uint8_t> bytes, readImage(p.ctx, image, level));
        levels.push_back(std::move(bytes));
    }
    (kind == ImageKind::Image3D ? p.texture3D : p.texture2D) = std::move(image);
    return levels;
}

Result<std::vector<glm::vec4>> TextureProbe::run(ProbeMode mode, const ProbeSampler& s,
                                                 const std::vector<ProbeLookup>& lookups,
                                                 double* gpuMs) {
    Impl& p = *impl_;
    if (s.anisotropy > 0.0f && (s.magFilter != VK_FILTER_LINEAR || s.minFilter != VK_FILTER_LINEAR))
        return makeError(
            "anisotropic filtering is only combined with linear filters (it stalls lavapipe)");
    for (VkSamplerAddressMode m : {s.wrapU, s.wrapV, s.wrapW})
        if (m == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE && !p.ctx.mirrorClampToEdge())
            return makeError("mirror-clamp-to-edge wrapping is not supported by " +
                             p.ctx.info().name);
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = s.magFilter;
    info.minFilter = s.minFilter;
    info.mipmapMode = s.mipmapMode;
    info.addressModeU = s.wrapU;
    info.addressModeV = s.wrapV;
    info.addressModeW = s.wrapW;
    info.mipLodBias = s.lodBias;
    info.minLod = s.minLod;
    info.maxLod = s.maxLod;
    info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    if (s.anisotropy > 0.0f) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(s.anisotropy, p.ctx.limits().maxSamplerAnisotropy);
    }
    VkSampler rawSampler = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateSampler(p.ctx.device(), &info, nullptr, &rawSampler));
    UniqueSampler sampler(p.ctx.device(), rawSampler);

    TEXMAP_TRY_ASSIGN(
        Buffer in, createBufferWithData(p.ctx, lookups.data(), lookups.size() * sizeof(ProbeLookup),
                                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT));
    TEXMAP_TRY_ASSIGN(Buffer out,
                      createBuffer(p.ctx, lookups.size() * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT));
    VkDescriptorBufferInfo buffers[2] = {{in.buffer, 0, VK_WHOLE_SIZE},
                                         {out.buffer, 0, VK_WHOLE_SIZE}};
    VkDescriptorImageInfo images[2] = {
        {sampler, p.texture2D.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {sampler, p.texture3D.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    VkWriteDescriptorSet writes[4] = {};
    for (uint32_t i = 0; i < 4; ++i) {
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = p.set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType =
            i < 2 ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        if (i < 2)
            writes[i].pBufferInfo = &buffers[i];
        else
            writes[i].pImageInfo = &images[i - 2];
    }
    vkUpdateDescriptorSets(p.ctx.device(), 4, writes, 0, nullptr);

    TEXMAP_TRY_ASSIGN(VkPipeline pipeline, p.pipeline(mode));
    TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, p.ctx.beginCommands());
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &p.set, 0,
                            nullptr);
    const uint32_t constants[2] = {uint32_t(lookups.size()), p.texture2D.desc.mipLevels};
    vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof constants, constants);
    vkCmdResetQueryPool(cmd, p.queries, 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, p.queries, 0);
    vkCmdDispatch(cmd, (constants[0] + 63) / 64, 1, 1);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, p.queries, 1);
    hostReadBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT);
    TEXMAP_TRY(p.ctx.submitAndWait(cmd));
    if (gpuMs) {
        uint64_t stamps[2] = {};
        TEXMAP_VK(vkGetQueryPoolResults(p.ctx.device(), p.queries, 0, 2, sizeof stamps, stamps,
                                        sizeof(uint64_t),
                                        VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        *gpuMs = double(stamps[1] - stamps[0]) * p.ctx.limits().timestampPeriod * 1e-6;
    }
    std::vector<glm::vec4> results(lookups.size());
    std::memcpy(results.data(), out.mapped, results.size() * 16);
    return results;
}

}  // namespace texmap
