// One scene rendered on the GPU and by the CPU reference with the device's precision limits, and
// compared under the stated tolerance (README, "Tolerances"): what the scene tests and the
// sabotage tests share.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/compare.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "gpu/capture.h"
#include "reference/reference.h"

namespace texmap::test {

// An example scene's path, assets/scenes/<file>.
inline std::string scenePath(const std::string& file) {
    return std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + file;
}

// Pixels with a NaN in any channel.
inline size_t countNan(const std::vector<glm::vec4>& pixels) {
    size_t n = 0;
    for (const glm::vec4& p : pixels)
        n += std::isnan(p.r) || std::isnan(p.g) || std::isnan(p.b) || std::isnan(p.a) ? 1 : 0;
    return n;
}

struct SceneComparison {
    Frame actual, expected, diff;
    CompareStats stats;
};

// The reference's options for this device: the position tolerance from subPixelPrecisionBits
// (the rasterizer snaps vertices to 2^-bits of a pixel; 4 times that is allowed) and the
// texture precision bits.
inline reference::Options referenceOptions(const Context& ctx, int width, int height, int k) {
    reference::Options options;
    options.width = width;
    options.height = height;
    options.samplesPerAxis = k;
    options.positionTolerance = 4.0 / double(1u << ctx.limits().subPixelPrecisionBits);
    options.subTexelPrecisionBits = int(ctx.limits().subTexelPrecisionBits);
    options.mipmapPrecisionBits = int(ctx.limits().mipmapPrecisionBits);
    return options;
}

inline Result<SceneComparison> compareWithReference(Context& ctx, ShaderCompiler& compiler,
                                                    const Scene& scene, int width, int height,
                                                    int k, const RendererOptions& gpu = {}) {
    SceneComparison out;
    TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> renderer,
                      Renderer::create(ctx, compiler, scene, gpu));
    TEXMAP_TRY_ASSIGN(out.actual, captureFrame(*renderer, {width, height, k}));
    reference::Options options = referenceOptions(ctx, width, height, k);
    // The compute path's geometry (exact spheres and planes) and footprint (ray differentials).
    if (gpu.path == RenderPath::Compute) options = reference::computePathOptions(options);
    Frame environment;
    if (!scene.environment.image.empty()) {
        TEXMAP_TRY_ASSIGN(TextureImage image,
                          loadTextureImage(scene.environment.image, ColorRole::Color));
        environment = textureToLinearFrame(image);
        options.environment = &environment;
    }
    TEXMAP_TRY_ASSIGN(out.expected, reference::render(scene, options));
    CompareOptions compare;  // 2/255 on the sRGB-encoded value; either side at discontinuities
    TEXMAP_TRY_ASSIGN(out.stats, compareFrames(out.actual, out.expected, compare, &out.diff));
    return out;
}

}  // namespace texmap::test
