#include "samplers.h"

#include <algorithm>

#include "resources.h"
#include "vk_check.h"

namespace texmap {

namespace {

const char* filterText(VkFilter f) {
    return f == VK_FILTER_NEAREST ? "nearest" : "linear";
}

const char* wrapText(VkSamplerAddressMode m) {
    switch (m) {
        case VK_SAMPLER_ADDRESS_MODE_REPEAT:
            return "repeat";
        case VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT:
            return "mirror";
        case VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE:
            return "clamp";
        case VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER:
            return "border";
        case VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE:
            return "mirror-clamp";
        default:
            return "?";
    }
}

}  // namespace

VkSamplerAddressMode vulkanAddressMode(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Repeat:
            return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        case TextureWrap::Mirror:
            return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        case TextureWrap::Clamp:
            return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case TextureWrap::Border:
            return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
        case TextureWrap::MirrorClamp:
            return VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

SamplerDesc latLongSamplerDesc(const std::string& label, VkFormat format) {
    SamplerDesc d;
    d.label = label;
    d.wrapU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    d.wrapV = d.wrapW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    d.maxLod = 0.0f;
    d.format = format;
    return d;
}

SamplerDesc samplerDescFor(const SamplerSpec& spec, const std::string& label, VkFormat format) {
    SamplerDesc d;
    d.label = label;
    d.magFilter = d.minFilter =
        spec.filter == TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
    d.mipmapMode = spec.filter == TextureFilter::Trilinear ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                           : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    d.wrapU = vulkanAddressMode(spec.wrap[0]);
    d.wrapV = vulkanAddressMode(spec.wrap[1]);
    d.wrapW = vulkanAddressMode(spec.wrap[2]);
    d.lodBias = float(spec.lodBias);
    d.anisotropy = float(spec.anisotropy);
    d.format = format;
    return d;
}

Result<UniqueSampler> createSampler(Context& ctx, const SamplerDesc& d) {
    for (VkSamplerAddressMode a : {d.wrapU, d.wrapV, d.wrapW})
        if (a == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE &&
            !ctx.enabled().samplerMirrorClampToEdge)
            return makeError(d.label + ": wrap mirror-clamp is not supported by " +
                             ctx.info().name);
    const bool linear = d.magFilter == VK_FILTER_LINEAR || d.minFilter == VK_FILTER_LINEAR ||
                        d.mipmapMode == VK_SAMPLER_MIPMAP_MODE_LINEAR;
    if (linear && d.format != VK_FORMAT_UNDEFINED)
        TEXMAP_TRY(requireFormatFeatures(ctx, d.format,
                                         VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
                                         d.label + " (linear filtering)"));
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = d.magFilter;
    info.minFilter = d.minFilter;
    info.mipmapMode = d.mipmapMode;
    info.addressModeU = d.wrapU;
    info.addressModeV = d.wrapV;
    info.addressModeW = d.wrapW;
    const float maxBias = ctx.limits().maxSamplerLodBias;
    info.mipLodBias = std::clamp(d.lodBias, -maxBias, maxBias);
    info.minLod = d.minLod;
    info.maxLod = d.maxLod;
    info.borderColor = d.border;
    if (d.anisotropy > 1.0f) {
        if (!ctx.enabled().samplerAnisotropy)
            return makeError(d.label + ": anisotropic filtering is not supported by " +
                             ctx.info().name);
        // lavapipe stalls on anisotropy with a nearest filter, and it is not what anyone wants.
        if (d.magFilter != VK_FILTER_LINEAR || d.minFilter != VK_FILTER_LINEAR)
            return makeError(d.label + ": anisotropic filtering needs linear filters");
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(d.anisotropy, ctx.limits().maxSamplerAnisotropy);
    }
    VkSampler raw = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateSampler(ctx.device(), &info, nullptr, &raw));
    UniqueSampler sampler(ctx.objects(), raw, d.label);
    std::string detail =
        std::string(filterText(d.magFilter)) + "/" + filterText(d.minFilter) +
        (d.mipmapMode == VK_SAMPLER_MIPMAP_MODE_LINEAR ? ", mip linear" : ", mip nearest") +
        ", wrap " + wrapText(d.wrapU) + "/" + wrapText(d.wrapV) + "/" + wrapText(d.wrapW);
    if (info.mipLodBias != 0.0f) detail += ", LOD bias " + std::to_string(info.mipLodBias);
    if (info.anisotropyEnable) detail += ", anisotropy " + std::to_string(int(info.maxAnisotropy));
    if (info.maxLod == 0.0f) detail += ", level 0 only";
    ctx.objects().describe(sampler.serial(), detail);
    return sampler;
}

}  // namespace texmap
