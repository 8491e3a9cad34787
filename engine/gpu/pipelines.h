// Graphics and compute pipelines from SPIR-V, with variants chosen by specialization constants.
#pragma once

#include <cstdint>
#include <vector>

#include "device.h"

namespace texmap {

// Specialization constant values, constant_id = position in the vector.
using SpecializationValues = std::vector<uint32_t>;

struct GraphicsPipelineDesc {
    const std::vector<uint32_t>* vertexSpirv = nullptr;
    const std::vector<uint32_t>* fragmentSpirv = nullptr;
    SpecializationValues fragmentConstants;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;  // undefined: no depth attachment
    bool depthTest = true;
    // Interleaved vertex attributes: stride and per-attribute (format, offset); empty for none.
    uint32_t vertexStride = 0;
    std::vector<std::pair<VkFormat, uint32_t>> vertexAttributes;
};

Result<UniqueShaderModule> createShaderModule(Context& ctx, const std::vector<uint32_t>& spirv);
Result<UniquePipeline> createGraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& desc);
Result<UniquePipeline> createComputePipeline(Context& ctx, const std::vector<uint32_t>& spirv,
                                             VkPipelineLayout layout,
                                             const SpecializationValues& constants = {});

}  // namespace texmap
