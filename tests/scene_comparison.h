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
#include "core/width_caps.h"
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

// The comparison's options for a scene (docs/tolerances-point-values.md): 2/255 on the encoded
// value, either side at discontinuities, and the width caps derived for it: the background rule's
// on a latitude-longitude background (a scene that reflects shows the cube as its skybox, whose
// texels are themselves legal lookups: no cap is derived there).
inline CompareOptions compareOptionsFor(const Scene& scene, const Frame& environment) {
    CompareOptions compare;
    if (!environment.rgba.empty() && !sceneReflects(scene))
        compare.ruleWidthCap[3] = latLongBackgroundWidthCap(
            environment, scene.environment.intensity, std::ldexp(1.0, -11));
    return compare;
}

// The scene's reference frame and the comparison options that go with it.
struct SceneReference {
    Frame expected;
    CompareOptions compare;
};

inline Result<SceneReference> renderReference(Context& ctx, const Scene& scene, int width,
                                              int height, int k, RenderPath path) {
    SceneReference out;
    reference::Options options = referenceOptions(ctx, width, height, k);
    // The compute path's geometry (exact spheres and planes) and footprint (ray differentials).
    if (path == RenderPath::Compute) options = reference::computePathOptions(options);
    Frame environment;
    if (!scene.environment.image.empty()) {
        TEXMAP_TRY_ASSIGN(TextureImage image,
                          loadTextureImage(scene.environment.image, ColorRole::Color));
        environment = textureToLinearFrame(image);
        options.environment = &environment;
    }
    TEXMAP_TRY_ASSIGN(out.expected, reference::render(scene, options));
    out.compare = compareOptionsFor(scene, environment);
    return out;
}

// The GPU's frame of the scene compared with a reference already rendered for it (the same size
// and k), e.g. the same scene again under a defect.
inline Result<SceneComparison> compareGpuFrame(Context& ctx, ShaderCompiler& compiler,
                                               const Scene& scene, const SceneReference& ref, int k,
                                               const RendererOptions& gpu = {}) {
    SceneComparison out;
    TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> renderer,
                      Renderer::create(ctx, compiler, scene, gpu));
    TEXMAP_TRY_ASSIGN(out.actual,
                      captureFrame(*renderer, {ref.expected.width, ref.expected.height, k}));
    out.expected = ref.expected;
    TEXMAP_TRY_ASSIGN(out.stats, compareFrames(out.actual, out.expected, ref.compare, &out.diff));
    return out;
}

inline Result<SceneComparison> compareWithReference(Context& ctx, ShaderCompiler& compiler,
                                                    const Scene& scene, int width, int height,
                                                    int k, const RendererOptions& gpu = {}) {
    TEXMAP_TRY_ASSIGN(SceneReference ref, renderReference(ctx, scene, width, height, k, gpu.path));
    return compareGpuFrame(ctx, compiler, scene, ref, k, gpu);
}

}  // namespace texmap::test
