// Texture lookups in a compute shader (shaders/texture_probe.comp.glsl): the hardware sampler
// with explicit LOD or gradients, and the lecture's written-out lookups over texelFetch. The
// filtering tests compare its results with the CPU reference's sampler and lookup verifier.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <vector>

#include "../../shaders/shared/gpu_types.h"
#include "device.h"
#include "resources.h"
#include "shaders.h"

namespace texmap {

enum class ProbeMode : uint32_t {
    Lod2D,
    Grad2D,
    Lod3D,
    Grad3D,
    LectureNearest,
    LectureBilinear,
    LectureTrilinear
};

// coord (xyz, w = explicit LOD, or the level for the lecture's lookups), dx, dy (textureGrad).
using ProbeLookup = gpu::TextureProbeLookup;

struct ProbeSampler {
    VkFilter magFilter = VK_FILTER_LINEAR, minFilter = VK_FILTER_LINEAR;
    VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    VkSamplerAddressMode wrapU = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                         wrapV = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                         wrapW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    float lodBias = 0.0f, minLod = 0.0f, maxLod = VK_LOD_CLAMP_NONE;
    float anisotropy = 0.0f;  // 0: off; only ever with linear filters (lavapipe stalls otherwise)
};

class TextureProbe {
  public:
    static Result<std::unique_ptr<TextureProbe>> create(Context& ctx, ShaderCompiler& compiler);
    ~TextureProbe();

    // Uploads an RGBA8 UNORM texture (kind 2D or 3D; its mip chain made on the GPU when `mipmaps`)
    // and returns every level as the GPU holds it, tightly packed, for the reference.
    Result<std::vector<std::vector<uint8_t>>> setTexture(ImageKind kind, uint32_t width,
                                                         uint32_t height, uint32_t depth,
                                                         const std::vector<uint8_t>& rgba8,
                                                         bool mipmaps);
    // `gpuMs`, if given, receives the dispatch's GPU time (timestamps around it). The first run
    // of a mode includes lavapipe's JIT: time a second run.
    Result<std::vector<glm::vec4>> run(ProbeMode mode, const ProbeSampler& sampler,
                                       const std::vector<ProbeLookup>& lookups,
                                       double* gpuMs = nullptr);

  private:
    struct Impl;
    explicit TextureProbe(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace texmap
