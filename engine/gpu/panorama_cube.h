// The environment cube map made from the latitude-longitude panorama on the GPU, in a
// preprocessing pass (issue 10 (b)): level 0 by shaders/cube_from_panorama.comp.glsl (each texel
// the panorama's bilinear value along the direction through the texel's centre), then every mip
// level by shaders/cube_mip.comp.glsl (the 2x2 box mean of the level above, per face). RGBA32F,
// six layers, a cube view sampled trilinearly (seamless cube filtering is core in Vulkan). The
// environment cube feature (features/panorama_cube.h) and `texmap bench envmap` use it.
#pragma once

#include <memory>
#include <vector>

#include "core/texture_image.h"
#include "pass_layout.h"
#include "resources.h"
#include "shaders.h"

namespace texmap {

constexpr VkFormat kPanoramaCubeFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

struct CubeBuildShaders {
    std::vector<uint32_t> convert;  // cube_from_panorama.comp.glsl
    std::vector<uint32_t> mip;      // cube_mip.comp.glsl
};

class PanoramaCube {
  public:
    // The cube (size a power of two: the full chain halves exactly), its per-level storage views
    // and its sampler.
    static Result<std::unique_ptr<PanoramaCube>> create(Context& ctx, uint32_t size,
                                                        const std::string& label);
    // The passes' layout (set 0 as `set0` describes it, which must hold the panorama at
    // kBindingEnvironment; set 1 the levels) on the first call, and the pipelines (again on a
    // shader reload).
    Status buildPipelines(Context& ctx, const SetDesc& set0, const CubeBuildShaders& shaders);
    // The conversion and the mip passes, barriers between them; leaves the cube
    // SHADER_READ_ONLY_OPTIMAL. `set0` holds the panorama (kBindingEnvironment).
    void record(VkCommandBuffer commands, VkDescriptorSet set0);

    Image& image() { return cube_; }
    VkImageView view() const { return cube_.view; }
    VkSampler sampler() const { return sampler_; }
    uint32_t size() const { return cube_.desc.width; }
    uint32_t levels() const { return cube_.desc.mipLevels; }

  private:
    PanoramaCube() = default;
    Image cube_;
    UniqueSampler sampler_;
    std::vector<UniqueImageView> levelViews_;  // 2D-array views of one level, six layers
    PassLayout layout_;
    std::vector<VkDescriptorSet> levelSets_;  // per level: target = level, source = level - 1
    UniquePipeline convert_, mip_;
};

// A panorama on the GPU for a build outside the renderer (tests, `texmap bench envmap`): the
// image (RGBA32F, one level), the environment's sampler (linear, u repeating, v clamped) and a
// set 0 that holds them at kBindingEnvironment (its description `setDesc`, for buildPipelines).
struct PanoramaSource {
    Image image;
    UniqueSampler sampler;
    SetDesc setDesc;
    PassLayout layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
};
Result<std::unique_ptr<PanoramaSource>> uploadPanorama(Context& ctx, const TextureImage& texels);
// Builds a cube from it in one submission; `gpuMs`, if given, receives the GPU time of the
// conversion and mip passes (timestamps around them).
Status buildCube(Context& ctx, PanoramaCube& cube, const PanoramaSource& panorama,
                 double* gpuMs = nullptr);

// The shaders' sources, for compiling them with the caller's compiler (and defects' defines).
ShaderSource cubeFromPanoramaSource();
ShaderSource cubeMipSource();

}  // namespace texmap
