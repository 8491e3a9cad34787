// Graphics and compute pipelines from SPIR-V, with variants chosen by specialization constants.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "device.h"

namespace texmap {

// Specialization constant values, constant_id = position in the vector.
using SpecializationValues = std::vector<uint32_t>;

struct PipelineStage {
    VkShaderStageFlagBits stage = VK_SHADER_STAGE_VERTEX_BIT;
    const std::vector<uint32_t>* spirv = nullptr;
    SpecializationValues constants;
};

// The vertex input: one interleaved binding, attribute i at location i.
struct VertexLayout {
    uint32_t stride = 0;
    std::vector<std::pair<VkFormat, uint32_t>> attributes;  // (format, offset); empty: none
};

struct GraphicsPipelineDesc {
    std::string label;                  // the object registry's name
    std::vector<PipelineStage> stages;  // vertex and fragment, plus tessellation stages if any
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;  // undefined: no depth attachment
    bool depthTest = true;
    // Reversed-Z (depth.h): nearer is greater.
    VkCompareOp depthCompare = VK_COMPARE_OP_GREATER;
    VertexLayout vertices;
    // PATCH_LIST with patchControlPoints for a tessellation variant.
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    uint32_t patchControlPoints = 3;
    VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
    // The cull mode set per draw (vkCmdSetCullMode, core in Vulkan 1.3) instead of none.
    bool dynamicCullMode = false;
};

Result<UniqueShaderModule> createShaderModule(Context& ctx, const std::vector<uint32_t>& spirv,
                                              const std::string& label);
Result<UniquePipeline> createGraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& desc);
Result<UniquePipeline> createComputePipeline(Context& ctx, const std::vector<uint32_t>& spirv,
                                             VkPipelineLayout layout,
                                             const SpecializationValues& constants,
                                             const std::string& label);

}  // namespace texmap
