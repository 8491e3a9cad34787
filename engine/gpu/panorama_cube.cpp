#include "panorama_cube.h"

#include <algorithm>

#include "../../shaders/shared/gpu_types.h"
#include "descriptor_writer.h"
#include "gpu_timer.h"
#include "memory_barrier.h"
#include "pipelines.h"
#include "samplers.h"
#include "vk_check.h"

namespace texmap {

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;

uint32_t groups(uint32_t texels) {
    return (texels + gpu::kCubeGroupSize - 1) / gpu::kCubeGroupSize;
}

// Trilinear: linear within and between levels; the wrap mode does not apply to cube lookups
// (seamless filtering reads across the edges).
SamplerDesc cubeSamplerDesc(const std::string& label) {
    SamplerDesc s;
    s.label = label;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    s.wrapU = s.wrapV = s.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    s.format = kPanoramaCubeFormat;
    return s;
}

}  // namespace

ShaderSource cubeFromPanoramaSource() {
    return {"cube_from_panorama.comp.glsl", ShaderStage::Compute, {}, {}};
}
ShaderSource cubeMipSource() {
    return {"cube_mip.comp.glsl", ShaderStage::Compute, {}, {}};
}

Result<std::unique_ptr<PanoramaCube>> PanoramaCube::create(Context& ctx, uint32_t size,
                                                           const std::string& label) {
    if (size == 0 || (size & (size - 1)) != 0)
        return makeError(label + ": the face size must be a power of two, got " +
                         std::to_string(size));
    TEXMAP_TRY(requireFormatFeatures(
        ctx, kPanoramaCubeFormat,
        VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
        "the environment cube (RGBA32F storage image, sampled with linear filtering)"));
    std::unique_ptr<PanoramaCube> cube(new PanoramaCube());
    ImageDesc desc;
    desc.name = label;
    desc.kind = ImageKind::Cube;
    desc.format = kPanoramaCubeFormat;
    desc.width = desc.height = size;
    desc.mipLevels = 0;  // the full chain
    desc.usage =
        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    TEXMAP_TRY_ASSIGN(cube->cube_, createImage(ctx, desc));
    for (uint32_t level = 0; level < cube->cube_.desc.mipLevels; ++level) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = cube->cube_.image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
        view.format = kPanoramaCubeFormat;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, 6};
        VkImageView raw = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateImageView(ctx.device(), &view, nullptr, &raw));
        cube->levelViews_.emplace_back(ctx.objects(), raw,
                                       label + " (level " + std::to_string(level) + " storage)");
        ctx.objects().setViewType(cube->levelViews_.back().serial(), view.viewType);
    }
    TEXMAP_TRY_ASSIGN(cube->sampler_, createSampler(ctx, cubeSamplerDesc(label)));
    return cube;
}

Status PanoramaCube::buildPipelines(Context& ctx, const SetDesc& set0,
                                    const CubeBuildShaders& shaders) {
    if (!layout_.pipelineLayout()) {
        SetDesc shared = set0;
        shared.capacity = 0;  // allocated by the caller (the renderer's frame set)
        const SetDesc levelSet{
            {{gpu::kBindingCubeTarget, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kCompute},
             {gpu::kBindingCubeSource, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kCompute}},
            levels()};
        TEXMAP_TRY_ASSIGN(layout_, PassLayout::create(ctx, {cube_.desc.name + " build",
                                                            {shared, levelSet},
                                                            sizeof(gpu::CubeBuildConstants),
                                                            kCompute}));
        DescriptorWriter writer;
        for (uint32_t level = 0; level < levels(); ++level) {
            TEXMAP_TRY_ASSIGN(VkDescriptorSet set, layout_.allocate(1));
            writer.storageImage(set, gpu::kBindingCubeTarget, levelViews_[level]);
            writer.storageImage(set, gpu::kBindingCubeSource, levelViews_[level ? level - 1 : 0]);
            levelSets_.push_back(set);
        }
        writer.update(ctx.device());
    }
    TEXMAP_TRY_ASSIGN(convert_,
                      createComputePipeline(ctx, shaders.convert, layout_.pipelineLayout(), {},
                                            cube_.desc.name + " from panorama"));
    ctx.objects().describe(convert_.serial(), "latitude-longitude panorama to cube level 0");
    TEXMAP_TRY_ASSIGN(mip_, createComputePipeline(ctx, shaders.mip, layout_.pipelineLayout(), {},
                                                  cube_.desc.name + " mips"));
    ctx.objects().describe(mip_.serial(), "2x2 box mean per face, a dispatch per level");
    return Ok{};
}

void PanoramaCube::record(VkCommandBuffer cmd, VkDescriptorSet set0) {
    transitionImage(cmd, cube_, VK_IMAGE_LAYOUT_GENERAL);
    for (uint32_t level = 0; level < levels(); ++level) {
        const uint32_t size = std::max(1u, this->size() >> level);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, level == 0 ? convert_ : mip_);
        const VkDescriptorSet sets[2] = {set0, levelSets_[level]};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.pipelineLayout(), 0, 2,
                                sets, 0, nullptr);
        const gpu::CubeBuildConstants constants{glm::uvec4(size, level, 0u, 0u)};
        vkCmdPushConstants(cmd, layout_.pipelineLayout(), kCompute, 0, sizeof constants,
                           &constants);
        vkCmdDispatch(cmd, groups(size), groups(size), 6);
        // This level's writes before the next level's reads.
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    }
    transitionImage(cmd, cube_, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

Result<std::unique_ptr<PanoramaSource>> uploadPanorama(Context& ctx, const TextureImage& texels) {
    if (texels.format != TexelFormat::Rgba32Float)
        return makeError(texels.source + ": the cube build takes a float (EXR/HDR) panorama");
    auto p = std::make_unique<PanoramaSource>();
    ImageDesc desc;
    desc.name = "panorama " + texels.source;
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.width = uint32_t(texels.width);
    desc.height = uint32_t(texels.height);
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    TEXMAP_TRY_ASSIGN(p->image, createImage(ctx, desc));
    TEXMAP_TRY(uploadImage(ctx, p->image, texels.texels.data(), texels.texels.size()));
    TEXMAP_TRY_ASSIGN(p->sampler, createSampler(ctx, latLongSamplerDesc("panorama", desc.format)));
    p->setDesc = {{{gpu::kBindingEnvironment, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kCompute}},
                  1};
    TEXMAP_TRY_ASSIGN(p->layout, PassLayout::create(ctx, {"panorama", {p->setDesc}, 0, 0}));
    TEXMAP_TRY_ASSIGN(p->set, p->layout.allocate(0));
    DescriptorWriter()
        .sampledImage(p->set, gpu::kBindingEnvironment, p->image.view, p->sampler)
        .update(ctx.device());
    return p;
}

Status buildCube(Context& ctx, PanoramaCube& cube, const PanoramaSource& panorama, double* gpuMs) {
    TEXMAP_TRY_ASSIGN(GpuTimer timer, GpuTimer::create(ctx, 2, "cube build timestamps"));
    TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, ctx.beginCommands());
    timer.reset(cmd);
    timer.mark(cmd, 0);
    cube.record(cmd, panorama.set);
    timer.mark(cmd, 1);
    TEXMAP_TRY(ctx.submitAndWait(cmd));
    TEXMAP_TRY(timer.read());
    if (gpuMs) *gpuMs = timer.ms(0, 1);
    return Ok{};
}

}  // namespace texmap
