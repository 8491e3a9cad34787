#include "swapchain.h"

#include <algorithm>

#include "core/json_reader.h"
#include "vk_check.h"

namespace texmap {

namespace {

constexpr VkImageUsageFlags kImageUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;  // src: screenshots

template <typename T, typename F>
std::vector<T> enumerateAll(F query) {
    uint32_t count = 0;
    query(&count, nullptr);
    std::vector<T> out(count);
    query(&count, out.data());
    out.resize(count);
    return out;
}

VkPresentModeKHR choosePresentMode(const Context& ctx, VkSurfaceKHR surface, bool vsync) {
    if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // the one mode every surface has
    const auto modes = enumerateAll<VkPresentModeKHR>([&](uint32_t* n, VkPresentModeKHR* m) {
        vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice(), surface, n, m);
    });
    for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR})
        if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
    return VK_PRESENT_MODE_FIFO_KHR;
}

Result<UniqueSemaphore> createSemaphore(Context& ctx, const std::string& label) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateSemaphore(ctx.device(), &info, nullptr, &s));
    return UniqueSemaphore(ctx.objects(), s, label);
}

}  // namespace

Result<VkFormat> SwapchainTarget::chooseFormat(const Context& ctx, VkSurfaceKHR surface) {
    const auto formats = enumerateAll<VkSurfaceFormatKHR>([&](uint32_t* n, VkSurfaceFormatKHR* f) {
        vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), surface, n, f);
    });
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
                return wanted;
    return makeError("the window surface offers no B8G8R8A8_SRGB or R8G8B8A8_SRGB format (" +
                     std::to_string(formats.size()) +
                     " formats): the renderer's linear output needs the sRGB encoding");
}

Result<std::unique_ptr<SwapchainTarget>> SwapchainTarget::create(Context& ctx,
                                                                 const SwapchainOptions& options) {
    std::unique_ptr<SwapchainTarget> t(new SwapchainTarget(ctx, options));
    TEXMAP_TRY_ASSIGN(t->format_, chooseFormat(ctx, options.surface));
    t->presentMode_ = choosePresentMode(ctx, options.surface, options.vsync);
    TEXMAP_TRY_ASSIGN(t->acquired_, createSemaphore(ctx, "swapchain image acquired"));
    TEXMAP_TRY(t->build(options.extent));
    return t;
}

SwapchainTarget::~SwapchainTarget() {
    vkDeviceWaitIdle(ctx_.device());  // the last presentation may still read an image
}

Status SwapchainTarget::recreate(VkExtent2D extent) {
    if (extent.width == 0 || extent.height == 0)
        return makeError("cannot make a swapchain of size 0 (the window is minimised)");
    TEXMAP_VK(vkDeviceWaitIdle(ctx_.device()));
    return build(extent);
}

// Vulkan spec, "WSI Swapchain": the extent is the surface's current extent unless that is the
// special value 0xFFFFFFFF, in which case the window's size clamped to the allowed range.
Status SwapchainTarget::build(VkExtent2D wanted) {
    VkSurfaceCapabilitiesKHR caps;
    TEXMAP_VK(
        vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physicalDevice(), options_.surface, &caps));
    if ((caps.supportedUsageFlags & kImageUsage) != kImageUsage)
        return makeError(
            "the window surface's images cannot be colour attachments and copy sources");
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == 0xFFFFFFFFu) {
        extent.width =
            std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height =
            std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent.width == 0 || extent.height == 0)
        return makeError("the window surface has size 0 (minimised)");
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = options_.surface;
    // One more than the minimum, so that acquiring never waits for the presentation engine to
    // give back the image it is showing.
    info.minImageCount = caps.minImageCount + 1;
    if (caps.maxImageCount > 0)
        info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
    info.imageFormat = format_;
    info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = kImageUsage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha &
                                                            -caps.supportedCompositeAlpha);
    info.presentMode = presentMode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR raw = VK_NULL_HANDLE;
    TEXMAP_VK(vkCreateSwapchainKHR(ctx_.device(), &info, nullptr, &raw));
    views_.clear();  // the old views and semaphores go before the old swapchain
    rendered_.clear();
    swapchain_ = UniqueSwapchain(ctx_.objects(), raw, "swapchain");
    ctx_.objects().describe(swapchain_.serial(), std::to_string(extent.width) + "x" +
                                                     std::to_string(extent.height) + " " +
                                                     formatName(format_));
    extent_ = extent;
    images_ = enumerateAll<VkImage>(
        [&](uint32_t* n, VkImage* i) { vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, n, i); });
    for (size_t i = 0; i < images_.size(); ++i) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = images_[i];
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format_;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView rawView = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateImageView(ctx_.device(), &view, nullptr, &rawView));
        views_.emplace_back(ctx_.objects(), rawView, "swapchain image " + std::to_string(i));
        TEXMAP_TRY_ASSIGN(UniqueSemaphore s,
                          createSemaphore(ctx_, "image " + std::to_string(i) + " rendered"));
        rendered_.push_back(std::move(s));
    }
    TEXMAP_TRY_ASSIGN(depth_, createDepthImage(ctx_, extent, options_.depthFormat, "window depth"));
    TEXMAP_TRY_ASSIGN(readBuffer_,
                      createBuffer(ctx_, VkDeviceSize(extent.width) * extent.height * 4,
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT, "screenshot read-back"));
    readBackValid_ = false;
    ++generation_;
    return Ok{};
}

Result<bool> SwapchainTarget::acquire() {
    const VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquired_,
                                             VK_NULL_HANDLE, &current_);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) return false;
    // SUBOPTIMAL still signals the semaphore: the frame is drawn, and present() asks for the
    // recreate.
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR)
        return vkStatus(r, "vkAcquireNextImageKHR").error();
    return true;
}

Result<bool> SwapchainTarget::present() {
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    const VkSemaphore wait = rendered_[current_];
    const VkSwapchainKHR swapchain = swapchain_;
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain;
    info.pImageIndices = &current_;
    const VkResult r = vkQueuePresentKHR(ctx_.queue(), &info);
    if (copiedThisFrame_) readBackValid_ = true;  // the frame's fence has been waited on
    copiedThisFrame_ = false;
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
    if (r != VK_SUCCESS) return vkStatus(r, "vkQueuePresentKHR").error();
    return true;
}

void SwapchainTarget::barrier(VkCommandBuffer cmd, VkImageLayout from, VkImageLayout to,
                              VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                              VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) const {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = images_[current_];
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

// The submission waits for the acquire semaphore at COLOR_ATTACHMENT_OUTPUT; the transition's
// source stage is that stage, so it is ordered after the presentation engine's read (Vulkan
// spec, "Swapchain image acquire and present"). The old contents are discarded (cleared anyway).
void SwapchainTarget::recordBegin(VkCommandBuffer cmd) {
    barrier(cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    depth_.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    transitionImage(cmd, depth_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
}

void SwapchainTarget::recordEnd(VkCommandBuffer cmd, GpuTimer* timer) {
    if (overlay) overlay(cmd, current_);
    VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkAccessFlags2 access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    copiedThisFrame_ = readBackRequested_;
    if (readBackRequested_) {
        barrier(cmd, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stage, access,
                VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {extent_.width, extent_.height, 1};
        vkCmdCopyImageToBuffer(cmd, images_[current_], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               readBuffer_.buffer, 1, &copy);
        layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        stage = VK_PIPELINE_STAGE_2_COPY_BIT;
        access = VK_ACCESS_2_NONE;  // a read: only an execution dependency is needed
        readBackRequested_ = false;
    }
    if (timer) timer->mark(cmd, 2);
    if (copiedThisFrame_)
        hostReadBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    // Presentation needs no destination stage: the render-finished semaphore orders it.
    barrier(cmd, layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, stage, access, VK_PIPELINE_STAGE_2_NONE,
            VK_ACCESS_2_NONE);
}

Result<Frame> SwapchainTarget::takeReadBack() {
    if (!readBackValid_) return makeError("no swapchain image has been read back yet");
    readBackValid_ = false;
    Frame frame(int(extent_.width), int(extent_.height));
    const auto* bytes = static_cast<const uint8_t*>(readBuffer_.mapped);
    // Bytes per pixel in memory order: B, G, R, A for B8G8R8A8, R, G, B, A for R8G8B8A8.
    const bool bgra = format_ == VK_FORMAT_B8G8R8A8_SRGB;
    float decode[256];
    for (int v = 0; v < 256; ++v) decode[v] = float(srgbToLinear(v / 255.0));
    for (size_t i = 0; i < frame.rgba.size(); ++i) {
        const uint8_t* p = bytes + 4 * i;
        frame.rgba[i] = {decode[bgra ? p[2] : p[0]], decode[p[1]], decode[bgra ? p[0] : p[2]],
                         1.0f};
    }
    return frame;
}

}  // namespace texmap
