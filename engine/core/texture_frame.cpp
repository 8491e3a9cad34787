#include "texture_frame.h"

#include <cstring>

#include "json_reader.h"

namespace texmap {

Frame textureToLinearFrame(const TextureImage& image) {
    Frame frame(image.width, image.height);
    const size_t count = size_t(image.width) * image.height;
    for (size_t i = 0; i < count; ++i) {
        glm::vec4& out = frame.rgba[i];
        if (image.format == TexelFormat::Rgba32Float) {
            std::memcpy(&out[0], image.texels.data() + 16 * i, 16);
            continue;
        }
        const uint8_t* t = image.texels.data() + 4 * i;
        for (int c = 0; c < 4; ++c) {
            const double v = t[c] / 255.0;
            // Alpha is never sRGB-encoded (Vulkan's _SRGB formats decode RGB only).
            out[c] = float(image.format == TexelFormat::Rgba8Srgb && c < 3 ? srgbToLinear(v) : v);
        }
    }
    return frame;
}

}  // namespace texmap
