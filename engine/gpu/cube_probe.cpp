#include "cube_probe.h"

#include <cstring>

#include "../../shaders/shared/gpu_types.h"
#include "compute_dispatch.h"
#include "descriptor_writer.h"
#include "pipelines.h"
#include "samplers.h"

namespace texmap {

struct CubeProbe::Impl {
    Context& ctx;
    Image cube;
    PassLayout layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    UniquePipeline pipeline;
    GpuTimer timer;
    explicit Impl(Context& c) : ctx(c) {}
};

CubeProbe::CubeProbe(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CubeProbe::~CubeProbe() = default;

Result<std::unique_ptr<CubeProbe>> CubeProbe::create(Context& ctx, ShaderCompiler& compiler) {
    auto impl = std::make_unique<Impl>(ctx);
    Impl& p = *impl;
    TEXMAP_TRY_ASSIGN(CompiledShader shader,
                      compiler.compile({"cube_probe.comp.glsl", ShaderStage::Compute, {}, {}}));
    const VkShaderStageFlags c = VK_SHADER_STAGE_COMPUTE_BIT;
    TEXMAP_TRY_ASSIGN(
        p.layout, PassLayout::create(ctx, {"cube probe",
                                           {{{{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c},
                                              {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c},
                                              {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, c}},
                                             1}},
                                           sizeof(gpu::TextureProbeConstants),
                                           c}));
    TEXMAP_TRY_ASSIGN(p.set, p.layout.allocate(0));
    TEXMAP_TRY_ASSIGN(
        p.pipeline,
        createComputePipeline(ctx, shader.spirv, p.layout.pipelineLayout(), {}, "cube probe"));
    TEXMAP_TRY_ASSIGN(p.timer, GpuTimer::create(ctx, 2, "cube probe timestamps"));
    return std::unique_ptr<CubeProbe>(new CubeProbe(std::move(impl)));
}

Status CubeProbe::setCube(uint32_t size, const std::vector<glm::vec4>& texels) {
    Impl& p = *impl_;
    if (texels.size() != size_t(size) * size * 6)
        return makeError("cube probe: expected 6 x size^2 texels");
    ImageDesc desc{"cube probe texture",
                   ImageKind::Cube,
                   VK_FORMAT_R32G32B32A32_SFLOAT,
                   size,
                   size,
                   1,
                   1,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
    TEXMAP_TRY_ASSIGN(p.cube, createImage(p.ctx, desc));
    return uploadImage(p.ctx, p.cube, texels.data(), texels.size() * sizeof(glm::vec4));
}

Result<std::vector<glm::vec4>> CubeProbe::run(VkFilter filter,
                                              const std::vector<glm::vec4>& lookups) {
    Impl& p = *impl_;
    SamplerDesc desc;
    desc.label = "cube probe sampler";
    desc.magFilter = desc.minFilter = filter;
    desc.wrapU = desc.wrapV = desc.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    desc.maxLod = 0.0f;
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    TEXMAP_TRY_ASSIGN(UniqueSampler sampler, createSampler(p.ctx, desc));
    std::vector<gpu::TextureProbeLookup> in(lookups.size());
    for (size_t i = 0; i < lookups.size(); ++i) in[i].coord = lookups[i];
    TEXMAP_TRY_ASSIGN(
        Buffer inBuffer,
        createBufferWithData(p.ctx, in.data(), in.size() * sizeof in[0],
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "cube probe lookups"));
    TEXMAP_TRY_ASSIGN(Buffer out,
                      createBuffer(p.ctx, lookups.size() * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                   "cube probe results"));
    DescriptorWriter()
        .buffer(p.set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, inBuffer.buffer)
        .buffer(p.set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, out.buffer)
        .sampledImage(p.set, 2, p.cube.view, sampler)
        .update(p.ctx.device());
    const gpu::TextureProbeConstants constants{glm::uvec4(uint32_t(lookups.size()), 1u, 0u, 0u)};
    TEXMAP_TRY_ASSIGN(const double ms,
                      timedDispatch(p.ctx, p.timer,
                                    {p.pipeline, &p.layout, p.set, &constants, sizeof constants,
                                     (uint32_t(lookups.size()) + 63) / 64, 1, 1}));
    (void)ms;
    std::vector<glm::vec4> results(lookups.size());
    std::memcpy(results.data(), out.mapped, results.size() * 16);
    return results;
}

}  // namespace texmap
