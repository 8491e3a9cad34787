// A window's swapchain as a RenderTarget (the viewer): the renderer draws into the acquired image
// exactly as into an offscreen one. The surface comes from the caller (the viewer makes it with
// GLFW; the engine never links a window library). One frame at a time, as every renderer frame
// waits on its fence: one acquire semaphore, and one render-finished semaphore per image (an image
// is acquired again only after the presentation that waited on its semaphore has released it).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "render_target.h"

namespace texmap {

struct SwapchainOptions {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    // The window's framebuffer size, used where the surface leaves the extent to the swapchain.
    VkExtent2D extent{1280, 720};
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;  // the renderer's (RendererOptions)
    // FIFO (waits for vertical blank); false: IMMEDIATE, else MAILBOX, else FIFO (measuring).
    bool vsync = true;
};

class SwapchainTarget final : public RenderTarget {
  public:
    // The colour format the target will have (an 8-bit sRGB format, so that the renderer's linear
    // output is encoded as a PNG would be): create the renderer with it.
    static Result<VkFormat> chooseFormat(const Context& ctx, VkSurfaceKHR surface);
    static Result<std::unique_ptr<SwapchainTarget>> create(Context& ctx,
                                                           const SwapchainOptions& options);
    ~SwapchainTarget() override;

    // Acquires the next image. false: the swapchain no longer matches the surface (recreate, and
    // acquire again); nothing was acquired.
    Result<bool> acquire();
    // Presents the acquired image after the frame's submission. false: out of date or suboptimal
    // (recreate before the next frame).
    Result<bool> present();
    // After a resize (waits for the device; an extent with a zero side is refused: minimised).
    Status recreate(VkExtent2D extent);
    // The next frame also copies its image into host memory (after the overlay); readBack() then
    // has it.
    void requestReadBack() { readBackRequested_ = true; }
    bool hasReadBack() const { return readBackValid_; }
    // Takes the image read back: linear RGB decoded from the 8-bit sRGB values, alpha 1.
    Result<Frame> takeReadBack();

    // Extra commands after the renderer's pass, into the acquired image (COLOR_ATTACHMENT_OPTIMAL
    // before and after): the viewer's overlay.
    std::function<void(VkCommandBuffer, uint32_t image)> overlay;

    VkExtent2D extent() const override { return extent_; }
    VkFormat colorFormat() const override { return format_; }
    VkImageView colorView() const override { return views_[current_]; }
    VkImageView depthView() const override { return depth_.view; }
    void recordBegin(VkCommandBuffer commands) override;
    void recordEnd(VkCommandBuffer commands, GpuTimer* timer) override;
    VkSemaphore waitSemaphore() const override { return acquired_; }
    VkSemaphore signalSemaphore() const override { return rendered_[current_]; }

    uint32_t imageCount() const { return uint32_t(images_.size()); }
    VkImageView imageView(uint32_t i) const { return views_[i]; }
    VkPresentModeKHR presentMode() const { return presentMode_; }
    // Incremented by every recreate (what the overlay's framebuffers depend on).
    uint64_t generation() const { return generation_; }

  private:
    using UniqueSwapchain =
        DeviceHandle<VkSwapchainKHR, VK_OBJECT_TYPE_SWAPCHAIN_KHR, vkDestroySwapchainKHR>;
    SwapchainTarget(Context& ctx, const SwapchainOptions& options) : ctx_(ctx), options_(options) {}
    Status build(VkExtent2D extent);
    void barrier(VkCommandBuffer commands, VkImageLayout from, VkImageLayout to,
                 VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                 VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) const;

    Context& ctx_;
    SwapchainOptions options_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkExtent2D extent_{0, 0};
    UniqueSwapchain swapchain_;
    std::vector<VkImage> images_;  // owned by the swapchain
    std::vector<UniqueImageView> views_;
    std::vector<UniqueSemaphore> rendered_;  // per image
    UniqueSemaphore acquired_;
    Image depth_;
    Buffer readBuffer_;
    uint32_t current_ = 0;
    uint64_t generation_ = 0;
    bool readBackRequested_ = false;
    bool readBackValid_ = false;
    bool copiedThisFrame_ = false;
};

}  // namespace texmap
