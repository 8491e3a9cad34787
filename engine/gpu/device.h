// Vulkan instance, device and queue; the validation layer with a message-counting messenger.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "handles.h"

namespace texmap {

struct DeviceOptions {
    // Empty: the CPU device (lavapipe) if there is one, else the first device. Otherwise a device
    // index as listed by `texmap devices`, or a case-insensitive substring of its name.
    std::string device;
    // Enables VK_LAYER_KHRONOS_validation (when installed) and counts its warnings and errors.
    bool validate = false;
};

struct PhysicalDeviceInfo {
    uint32_t index = 0;
    std::string name;
    std::string type;    // "cpu", "discrete", ...
    std::string driver;  // driverName + driverInfo, e.g. "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"
    uint32_t apiVersion = 0;
};

class Context {
  public:
    static Result<std::unique_ptr<Context>> create(const DeviceOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
    const VkPhysicalDeviceFeatures& features() const { return features_; }
    const PhysicalDeviceInfo& info() const { return info_; }
    // VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE is an optional (1.2) feature, enabled if
    // present.
    bool mirrorClampToEdge() const { return mirrorClampToEdge_; }

    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
    // "installed but not enabled", "enabled", or "not installed".
    const std::string& validationState() const { return validationState_; }
    // Warnings and errors the validation layer reported so far.
    uint64_t validationMessages() const { return validationMessages_.load(); }

    // Memory type with all `required` flags among those allowed by `typeBits`, or an error.
    Result<uint32_t> findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;

    // One-shot command buffers: record, then submit and wait on a fence (one per call).
    Result<VkCommandBuffer> beginCommands();
    Status submitAndWait(VkCommandBuffer commands);

  private:
    Context() = default;
    static VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(
        VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceFeatures features_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    PhysicalDeviceInfo info_;
    bool mirrorClampToEdge_ = false;
    std::string validationState_;
    std::atomic<uint64_t> validationMessages_{0};
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
};

// The devices the loader sees, for `texmap devices`.
Result<std::vector<PhysicalDeviceInfo>> listPhysicalDevices();

}  // namespace texmap
