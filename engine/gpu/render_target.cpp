#include "render_target.h"

#include <cstring>

namespace texmap {

Result<Image> createDepthImage(Context& ctx, VkExtent2D extent, VkFormat format,
                               const std::string& label) {
    ImageDesc depth;
    depth.name = label;
    depth.format = format;
    depth.width = extent.width;
    depth.height = extent.height;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    return createImage(ctx, depth);
}

Result<std::unique_ptr<OffscreenTarget>> OffscreenTarget::create(Context& ctx, uint32_t width,
                                                                 uint32_t height, VkFormat color,
                                                                 VkFormat depth, bool readBack) {
    auto t = std::unique_ptr<OffscreenTarget>(new OffscreenTarget());
    ImageDesc desc;
    desc.name = "colour target";
    desc.format = color;
    desc.width = width;
    desc.height = height;
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    TEXMAP_TRY_ASSIGN(t->color_, createImage(ctx, desc));
    TEXMAP_TRY_ASSIGN(t->depth_, createDepthImage(ctx, {width, height}, depth, "depth target"));
    if (readBack) {
        TEXMAP_TRY_ASSIGN(t->readBack_,
                          createBuffer(ctx, VkDeviceSize(width) * height * formatTexelBytes(color),
                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT, "read-back buffer"));
    }
    return t;
}

void OffscreenTarget::recordBegin(VkCommandBuffer cmd) {
    color_.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // cleared by the pass anyway
    depth_.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    transitionImage(cmd, color_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    transitionImage(cmd, depth_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
}

void OffscreenTarget::recordEnd(VkCommandBuffer cmd, GpuTimer* timer) {
    if (readBack_.buffer) {
        transitionImage(cmd, color_, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {color_.desc.width, color_.desc.height, 1};
        vkCmdCopyImageToBuffer(cmd, color_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               readBack_.buffer, 1, &copy);
    }
    if (timer) timer->mark(cmd, 2);
    if (readBack_.buffer)
        hostReadBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

Result<Frame> OffscreenTarget::frame() const {
    if (!readBack_.buffer) return makeError("this offscreen target does not read back");
    if (color_.desc.format != VK_FORMAT_R32G32B32A32_SFLOAT)
        return makeError("read-back into a Frame needs an RGBA32F target");
    Frame frame(int(color_.desc.width), int(color_.desc.height));
    std::memcpy(frame.rgba.data(), readBack_.mapped, frame.rgba.size() * sizeof(glm::vec4));
    // The target's alpha is the coverage (surfaces write 1, the clear and the background 0): kept,
    // so that a written EXR's alpha says where a surface is (docs/input-rules.md, "EXR alpha").
    frame.coverage.resize(frame.rgba.size());
    for (size_t i = 0; i < frame.rgba.size(); ++i)
        frame.coverage[i] = frame.rgba[i].a > 0.5f ? 1 : 0;
    return frame;
}

}  // namespace texmap
