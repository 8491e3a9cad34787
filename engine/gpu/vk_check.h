// Vulkan results turned into texmap::Error values that say what was attempted.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "core/result.h"

namespace texmap {

const char* vkResultName(VkResult result);

inline Status vkStatus(VkResult result, const char* what) {
    if (result == VK_SUCCESS) return Ok{};
    return makeError(std::string(what) + " failed: " + vkResultName(result));
}

}  // namespace texmap

// Returns an Error from the enclosing function when a Vulkan call fails.
#define TEXMAP_VK(call)                                                                     \
    do {                                                                                    \
        VkResult vk_result_ = (call);                                                       \
        if (vk_result_ != VK_SUCCESS) return ::texmap::vkStatus(vk_result_, #call).error(); \
    } while (0)
