// One way to make a VkSampler: from a SamplerDesc, with the device checks done first (the
// mirror-clamp-to-edge feature, anisotropy support and limit, the LOD bias limit, and linear
// filtering of the sampled format), each failure an error that names what is missing.
#pragma once

#include <string>

#include "core/sampler_spec.h"
#include "device.h"

namespace texmap {

struct SamplerDesc {
    std::string label;  // the object registry's name, and the subject of error messages
    VkFilter magFilter = VK_FILTER_LINEAR, minFilter = VK_FILTER_LINEAR;
    VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    VkSamplerAddressMode wrapU = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                         wrapV = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                         wrapW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    float lodBias = 0.0f;  // clamped to +-maxSamplerLodBias
    float minLod = 0.0f, maxLod = VK_LOD_CLAMP_NONE;
    float anisotropy = 1.0f;  // > 1 enables it (capped at maxSamplerAnisotropy); linear only
    VkBorderColor border = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    // The format it will sample, for the linear-filter check; UNDEFINED skips the check.
    VkFormat format = VK_FORMAT_UNDEFINED;
};

// The Vulkan sampler a material's SamplerSpec asks for.
SamplerDesc samplerDescFor(const SamplerSpec& spec, const std::string& label, VkFormat format);
// A latitude-longitude panorama's sampler: linear at level 0 only (so the u seam cannot pick a
// coarse mip), u repeating (longitude wraps), v and w clamped (the poles do not).
SamplerDesc latLongSamplerDesc(const std::string& label, VkFormat format);
VkSamplerAddressMode vulkanAddressMode(TextureWrap wrap);

Result<UniqueSampler> createSampler(Context& ctx, const SamplerDesc& desc);

}  // namespace texmap
