// Where a frame is drawn. The renderer records its pass into any RenderTarget: an offscreen image
// whose pixels are copied into a host buffer in the same submission (capture, tests, benchmarks),
// or a swapchain image (the viewer, tools/viewer). Read-back happens only when the target asks.
#pragma once

#include <memory>

#include "core/frame.h"
#include "gpu_timer.h"
#include "resources.h"

namespace texmap {

class RenderTarget {
  public:
    virtual ~RenderTarget() = default;
    virtual VkExtent2D extent() const = 0;
    virtual VkFormat colorFormat() const = 0;
    virtual VkImageView colorView() const = 0;
    virtual VkImageView depthView() const = 0;
    // Before the pass: the colour and depth images become attachments (their contents are
    // cleared, so the old contents are discarded).
    virtual void recordBegin(VkCommandBuffer commands) = 0;
    // After the pass, between timer marks 1 and 2 (`timer` null: the frame is not timed): e.g.
    // the copy into a read-back buffer, or the transition for presentation.
    virtual void recordEnd(VkCommandBuffer commands, GpuTimer* timer) = 0;
    // Semaphores of the submission (a swapchain's acquire and present); null: none.
    virtual VkSemaphore waitSemaphore() const { return VK_NULL_HANDLE; }
    virtual VkSemaphore signalSemaphore() const { return VK_NULL_HANDLE; }
};

// The depth attachment every target needs (reversed-Z, projection.h).
Result<Image> createDepthImage(Context& ctx, VkExtent2D extent, VkFormat format,
                               const std::string& label);

class OffscreenTarget final : public RenderTarget {
  public:
    // readBack: copy the colour image into a host buffer after each frame (frame() reads it).
    static Result<std::unique_ptr<OffscreenTarget>> create(Context& ctx, uint32_t width,
                                                           uint32_t height, VkFormat color,
                                                           VkFormat depth, bool readBack);
    VkExtent2D extent() const override { return {color_.desc.width, color_.desc.height}; }
    VkFormat colorFormat() const override { return color_.desc.format; }
    VkImageView colorView() const override { return color_.view; }
    VkImageView depthView() const override { return depth_.view; }
    void recordBegin(VkCommandBuffer commands) override;
    void recordEnd(VkCommandBuffer commands, GpuTimer* timer) override;
    // The last frame read back (RGBA32F targets only): linear RGB, alpha 1, and the coverage
    // (1 where a surface was drawn: the surfaces write alpha 1, the clear and the background 0).
    Result<Frame> frame() const;

  private:
    Image color_, depth_;
    Buffer readBack_;
};

}  // namespace texmap
