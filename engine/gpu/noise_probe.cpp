#include "noise_probe.h"

#include <algorithm>
#include <cstring>

#include "../../shaders/shared/gpu_types.h"
#include "core/noise_tables.h"
#include "gpu_types.h"
#include "pipelines.h"
#include "vk_check.h"

namespace texmap {

namespace {

using ProbeConstants = gpu::NoiseProbeConstants;  // written once, in shaders/shared/gpu_types.h

constexpr int kBakedSize = 64;

}  // namespace

struct NoiseProbe::Impl {
    Context& ctx;
    NoiseProbeOptions options;
    Buffer tables;
    Buffer points;
    Buffer values;
    Image baked;
    Image permutationTexture, gradientTexture;
    UniqueSampler sampler;
    UniqueSampler nearest;  // for the table textures (R32_UINT has no linear filtering)
    UniqueDescriptorSetLayout setLayout;
    UniquePipelineLayout layout;
    UniqueDescriptorPool pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    UniquePipeline pointPipeline, gridPipeline, bakedPipeline, storePipeline;
    UniqueQueryPool queries;
    size_t pointCapacity = 0, valueCapacity = 0;

    Impl(Context& c, const NoiseProbeOptions& o) : ctx(c), options(o) {}

    Status ensureBuffers(size_t pointCount, size_t valueCount) {
        if (pointCount > pointCapacity || !points.buffer) {
            pointCapacity = std::max<size_t>(pointCount, 1);
            TEXMAP_TRY_ASSIGN(
                points, createBuffer(ctx, pointCapacity * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT));
        }
        if (valueCount > valueCapacity || !values.buffer) {
            valueCapacity = std::max<size_t>(valueCount, 1);
            TEXMAP_TRY_ASSIGN(
                values, createBuffer(ctx, valueCapacity * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT));
        }
        VkDescriptorBufferInfo infos[3] = {{points.buffer, 0, VK_WHOLE_SIZE},
                                           {values.buffer, 0, VK_WHOLE_SIZE},
                                           {tables.buffer, 0, VK_WHOLE_SIZE}};
        VkDescriptorImageInfo image{sampler, baked.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkDescriptorImageInfo tableImages[2] = {
            {nearest, permutationTexture.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
            {nearest, gradientTexture.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
        VkWriteDescriptorSet writes[6] = {};
        const uint32_t bindings[3] = {0, 1, gpu::kBindingNoiseTables};
        for (int i = 0; i < 3; ++i) {
            writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[i].dstSet = set;
            writes[i].dstBinding = bindings[i];
            writes[i].descriptorCount = 1;
            writes[i].descriptorType = i == 2 && !options.tablesInStorageBuffer
                                           ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                           : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            writes[i].pBufferInfo = &infos[i];
        }
        writes[3] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[3].dstSet = set;
        writes[3].dstBinding = 2;
        writes[3].descriptorCount = 1;
        writes[3].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[3].pImageInfo = &image;
        for (int i = 0; i < 2; ++i) {
            writes[4 + i] = writes[3];
            writes[4 + i].dstBinding = uint32_t(4 + i);
            writes[4 + i].pImageInfo = &tableImages[i];
        }
        vkUpdateDescriptorSets(ctx.device(), 6, writes, 0, nullptr);
        return Ok{};
    }

    // Records one dispatch between two timestamps, submits, waits; returns GPU ms.
    Result<double> dispatch(VkPipeline pipeline, const ProbeConstants& constants, uint32_t gx,
                            uint32_t gy) {
        TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, ctx.beginCommands());
        vkCmdResetQueryPool(cmd, queries, 0, 2);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0,
                                nullptr);
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof constants,
                           &constants);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries, 0);
        vkCmdDispatch(cmd, gx, gy, 1);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, queries, 1);
        hostReadBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT);
        TEXMAP_TRY(ctx.submitAndWait(cmd));
        uint64_t stamps[2] = {};
        TEXMAP_VK(vkGetQueryPoolResults(ctx.device(), queries, 0, 2, sizeof stamps, stamps,
                                        sizeof(uint64_t),
                                        VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        return double(stamps[1] - stamps[0]) * ctx.limits().timestampPeriod * 1e-6;
    }
};

NoiseProbe::NoiseProbe(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NoiseProbe::~NoiseProbe() = default;

Result<std::unique_ptr<NoiseProbe>> NoiseProbe::create(Context& ctx, ShaderCompiler& compiler,
                                                       const NoiseProbeOptions& options) {
    auto impl = std::make_unique<Impl>(ctx, options);
    Impl& p = *impl;
    const NoiseTables tables = makeNoiseTables(options.seed);
    gpu::NoiseTablesGpu g = packNoiseTables(tables);
    TEXMAP_TRY_ASSIGN(p.tables, createBufferWithData(ctx, &g, sizeof g,
                                                     options.tablesInStorageBuffer
                                                         ? VK_BUFFER_USAGE_STORAGE_BUFFER_BIT
                                                         : VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
    ImageDesc desc{"probe baked noise",
                   ImageKind::Image3D,
                   VK_FORMAT_R32_SFLOAT,
                   kBakedSize,
                   kBakedSize,
                   kBakedSize,
                   1,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    TEXMAP_TRY(requireFormatFeatures(ctx, VK_FORMAT_R32_SFLOAT,
                                     VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
                                     "noise probe (R32_SFLOAT sampled with linear filtering)"));
    TEXMAP_TRY_ASSIGN(p.baked, createImage(ctx, desc));
    // The tables as 256x1 textures too (the texture-path benchmark variant reads them).
    std::vector<uint32_t> permutation(256);
    std::vector<glm::vec4> folded(256);
    for (int i = 0; i < 256; ++i) {
        permutation[i] = uint32_t(tables.permutation[i]);
        folded[i] = g.permutedGradients[i];
    }
    ImageDesc tableDesc{"noise permutation texture",
                        ImageKind::Image2D,
                        VK_FORMAT_R32_UINT,
                        256,
                        1,
                        1,
                        1,
                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    TEXMAP_TRY_ASSIGN(p.permutationTexture, createImage(ctx, tableDesc));
    TEXMAP_TRY(uploadImage(ctx, p.permutationTexture, permutation.data(), permutation.size() * 4));
    tableDesc.name = "noise gradient texture";
    tableDesc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    TEXMAP_TRY_ASSIGN(p.gradientTexture, createImage(ctx, tableDesc));
    TEXMAP_TRY(uploadImage(ctx, p.gradientTexture, folded.data(), folded.size() * 16));
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_LINEAR;
    samplerInfo.addressModeU = samplerInfo.addressModeV = samplerInfo.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_REPEAT;
    VkSampler sampler = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateSampler(ctx.device(), &samplerInfo, nullptr, &sampler));
    p.sampler = UniqueSampler(ctx.device(), sampler);
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_NEAREST;
    TEXMAP_VK(vkCreateSampler(ctx.device(), &samplerInfo, nullptr, &sampler));
    p.nearest = UniqueSampler(ctx.device(), sampler);

    const VkDescriptorType tableType = options.tablesInStorageBuffer
                                           ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                           : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    const VkDescriptorSetLayoutBinding bindings[6] = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {gpu::kBindingNoiseTables, tableType, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layoutInfo.bindingCount = 6;
    layoutInfo.pBindings = bindings;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateDescriptorSetLayout(ctx.device(), &layoutInfo, nullptr, &setLayout));
    p.setLayout = UniqueDescriptorSetLayout(ctx.device(), setLayout);
    VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(ProbeConstants)};
    VkPipelineLayoutCreateInfo pipelineLayoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pipelineLayoutInfo.setLayoutCount = 1;
    pipelineLayoutInfo.pSetLayouts = &setLayout;
    pipelineLayoutInfo.pushConstantRangeCount = 1;
    pipelineLayoutInfo.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreatePipelineLayout(ctx.device(), &pipelineLayoutInfo, nullptr, &layout));
    p.layout = UniquePipelineLayout(ctx.device(), layout);
    const VkDescriptorPoolSize sizes[3] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3},
                                           {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                           {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 3}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 3;
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateDescriptorPool(ctx.device(), &poolInfo, nullptr, &pool));
    p.pool = UniqueDescriptorPool(ctx.device(), pool);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &setLayout;
    TEXMAP_VK(vkAllocateDescriptorSets(ctx.device(), &alloc, &p.set));

    std::map<std::string, std::string> defines;
    if (options.tablesInStorageBuffer) defines["TEXMAP_NOISE_TABLES_SSBO"] = "1";
    if (options.tablesInSharedMemory) defines["TEXMAP_NOISE_TABLES_SHARED"] = "1";
    if (options.unfolded) defines["TEXMAP_NOISE_UNFOLDED"] = "1";
    if (options.pInTableW) defines["TEXMAP_NOISE_P_IN_W"] = "1";
    if (options.pWide) defines["TEXMAP_NOISE_P_WIDE"] = "1";
    if (options.tablesInTextures) defines["TEXMAP_NOISE_TABLES_TEXTURE"] = "1";
    TEXMAP_TRY_ASSIGN(
        CompiledShader shader,
        compiler.compile({"noise_probe.comp.glsl", ShaderStage::Compute, defines, {}}));
    const uint32_t variant = options.quintic ? gpu::kNoiseQuintic : 0u;
    TEXMAP_TRY_ASSIGN(p.pointPipeline,
                      createComputePipeline(ctx, shader.spirv, layout, {variant, 0u, 64u, 1u}));
    TEXMAP_TRY_ASSIGN(p.gridPipeline,
                      createComputePipeline(ctx, shader.spirv, layout,
                                            {variant, 1u, options.groupX, options.groupY}));
    TEXMAP_TRY_ASSIGN(p.bakedPipeline,
                      createComputePipeline(ctx, shader.spirv, layout,
                                            {variant, 2u, options.groupX, options.groupY}));
    TEXMAP_TRY_ASSIGN(p.storePipeline,
                      createComputePipeline(ctx, shader.spirv, layout,
                                            {variant, 3u, options.groupX, options.groupY}));
    VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    queryInfo.queryCount = 2;
    VkQueryPool queries = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateQueryPool(ctx.device(), &queryInfo, nullptr, &queries));
    p.queries = UniqueQueryPool(ctx.device(), queries);

    std::unique_ptr<NoiseProbe> probe(new NoiseProbe(std::move(impl)));
    // Fill the probe's 64^3 texture with the probe itself: noise at texel centres 0.37 lattice
    // cells apart, so trilinear lookups sample a realistic field.
    std::vector<glm::vec3> centres;
    centres.reserve(size_t(kBakedSize) * kBakedSize * kBakedSize);
    for (int z = 0; z < kBakedSize; ++z)
        for (int y = 0; y < kBakedSize; ++y)
            for (int x = 0; x < kBakedSize; ++x)
                centres.push_back(glm::vec3(x + 0.5f, y + 0.5f, z + 0.5f) * 0.37f);
    TEXMAP_TRY_ASSIGN(std::vector<float> texels, probe->evaluate(centres));
    TEXMAP_TRY(uploadImage(ctx, probe->impl_->baked, texels.data(), texels.size() * 4));
    return probe;
}

Result<std::vector<float>> NoiseProbe::evaluate(const std::vector<glm::vec3>& points) {
    Impl& p = *impl_;
    if (p.baked.layout == VK_IMAGE_LAYOUT_UNDEFINED) {
        // During create() the baked texture is not filled yet, but the set that binds it must
        // name a valid layout: transition it first.
        TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, p.ctx.beginCommands());
        transitionImage(cmd, p.baked, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        TEXMAP_TRY(p.ctx.submitAndWait(cmd));
    }
    TEXMAP_TRY(p.ensureBuffers(points.size(), points.size()));
    auto* out = static_cast<glm::vec4*>(p.points.mapped);
    for (size_t i = 0; i < points.size(); ++i) out[i] = glm::vec4(points[i], 0.0f);
    ProbeConstants constants{glm::uvec4(uint32_t(points.size()), 0, 0, 0), glm::vec4(0.0f)};
    const uint32_t groups = uint32_t((points.size() + 63) / 64);
    const uint32_t gx = std::min<uint32_t>(groups, 65535), gy = (groups + gx - 1) / gx;
    TEXMAP_TRY(p.dispatch(p.pointPipeline, constants, gx, gy));
    const auto* v = static_cast<const float*>(p.values.mapped);
    return std::vector<float>(v, v + points.size());
}

Result<GridTiming> NoiseProbe::timeGrid(int nx, int ny, double spacing, double z, GridWork work,
                                        int repeats, GridTiming* cold, std::vector<float>* values) {
    Impl& p = *impl_;
    TEXMAP_TRY(p.ensureBuffers(1, size_t(nx) * ny));
    ProbeConstants constants{glm::uvec4(uint32_t(nx), uint32_t(ny), 0, 0),
                             glm::vec4(float(spacing), float(z), 0, 0)};
    const uint32_t gx = (uint32_t(nx) + p.options.groupX - 1) / p.options.groupX;
    const uint32_t gy = (uint32_t(ny) + p.options.groupY - 1) / p.options.groupY;
    GridTiming best;
    repeats = std::max(repeats, 1);
    for (int r = 0; r <= repeats; ++r) {
        TEXMAP_TRY_ASSIGN(double ms,
                          p.dispatch(work == GridWork::Noise         ? p.gridPipeline.get()
                                     : work == GridWork::BakedLookup ? p.bakedPipeline.get()
                                                                     : p.storePipeline.get(),
                                     constants, gx, gy));
        GridTiming t{ms, ms > 0 ? double(nx) * ny / (ms * 1e-3) : 0.0};
        if (r == 0) {
            if (cold) *cold = t;
            continue;  // the first dispatch includes the JIT
        }
        if (best.ms == 0 || t.ms < best.ms) best = t;
    }
    if (values) {
        const auto* v = static_cast<const float*>(p.values.mapped);
        values->assign(v, v + size_t(nx) * ny);
    }
    return best;
}

}  // namespace texmap
