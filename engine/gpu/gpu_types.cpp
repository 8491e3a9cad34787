#include "gpu_types.h"

namespace texmap {

// The layouts the shaders assume (std140/std430 agree because every member is a vec4, uvec4 or
// mat4): any padding the compiler added would shift every later member on the GPU.
static_assert(sizeof(gpu::Light) == 32);
static_assert(sizeof(gpu::FrameUniforms) == 64 + 8 * 16 + gpu::kMaxLights * sizeof(gpu::Light));
static_assert(sizeof(gpu::MaterialParams) == 15 * 16);
static_assert(sizeof(gpu::DisplaceSource) == 32);
static_assert(sizeof(gpu::CubeBuildConstants) == 16);
static_assert(sizeof(gpu::ObjectConstants) == 128,
              "push constants: 128 bytes is every device's minimum");
static_assert(sizeof(gpu::NoiseProbeConstants) == 32);
static_assert(sizeof(gpu::Vertex) == 48, "the surface pass reads 48-byte interleaved vertices");
static_assert(sizeof(gpu::TextureProbeLookup) == 48);
static_assert(sizeof(gpu::TextureProbeConstants) == 16);
static_assert(sizeof(gpu::NoiseTablesGpu) == (256 + 256 + 64 + 256 + 1) * 16);
static_assert(sizeof(gpu::RayFrame) == 3 * 16);
static_assert(sizeof(gpu::RayInstance) == 2 * 64 + 7 * 16);
static_assert(sizeof(gpu::RayBvhNode) == 3 * 16);
static_assert(sizeof(gpu::RayTriangle) == 3 * 16);
static_assert(sizeof(gpu::RayTriangleShading) == 4 * 16);
static_assert(sizeof(gpu::HitRecord) == 10 * 16);
static_assert(sizeof(gpu::RayTriangleTangents) == 3 * 16);
static_assert(sizeof(gpu::ShadeQueueCount) == 16, "its first 12 bytes are the indirect dispatch");
static_assert(sizeof(gpu::RayProbeRay) == 32);
static_assert(sizeof(gpu::RayProbeHit) == 32);
static_assert(sizeof(gpu::RayProbeConstants) == 16);

gpu::NoiseTablesGpu packNoiseTables(const NoiseTables& tables) {
    gpu::NoiseTablesGpu g{};
    for (int i = 0; i < NoiseTables::kSize; ++i) {
        const int p = tables.permutation[i];
        g.gradients[i] = glm::vec4(glm::vec3(tables.gradients[i]), 0.0f);
        g.permutedGradients[i] = glm::vec4(glm::vec3(tables.gradients[size_t(p)]), float(p));
        g.permutation[i >> 2][i & 3] = uint32_t(p);
        g.permutationWide[i] = glm::uvec4(uint32_t(p), 0, 0, 0);
    }
    g.turbulenceMean =
        glm::vec4(float(kTurbulenceMeanHermite), float(kTurbulenceMeanQuintic), 0.0f, 0.0f);
    return g;
}

}  // namespace texmap
