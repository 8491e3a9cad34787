#include "environment_cube.h"

#include <atomic>

#include "../../../shaders/shared/gpu_types.h"
#include "../capture.h"
#include "../panorama_cube.h"
#include "core/environment_faces.h"
#include "feature_keys.h"

namespace texmap {

namespace {

class EnvironmentCubeFeature final : public RenderFeature {
  public:
    std::unique_ptr<PanoramaCube> cube;
    bool fromPanorama = true;  // else made from the surroundings when created

    std::vector<BindingDesc> frameBindings() const override {
        return {{gpu::kBindingEnvironmentCube, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                 VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT}};
    }
    void writeFrameBindings(DescriptorWriter& w, VkDescriptorSet set) const override {
        w.sampledImage(set, gpu::kBindingEnvironmentCube, cube->view(), cube->sampler());
    }
    Status buildPipelines(FeatureContext& fc, const SetDesc& frameSet) override {
        if (!fromPanorama) return Ok{};  // no conversion pass
        CubeBuildShaders shaders;
        TEXMAP_TRY_ASSIGN(shaders.convert,
                          fc.compile(cubeFromPanoramaSource(), "cube_from_panorama.comp.glsl"));
        TEXMAP_TRY_ASSIGN(shaders.mip, fc.compile(cubeMipSource(), "cube_mip.comp.glsl"));
        return cube->buildPipelines(fc.ctx, frameSet, shaders);
    }
    // Set 0 is the frame set: the panorama at kBindingEnvironment (the environment feature's).
    void recordPreparation(VkCommandBuffer cmd, VkDescriptorSet frameSet) override {
        if (fromPanorama) cube->record(cmd, frameSet);
    }
    std::vector<std::string> passes() const override {
        if (!fromPanorama) return {};  // the six faces were rendered when it was created
        return {
            "environment cube from panorama (compute, before the first frame)",
            "environment cube mips (compute, " + std::to_string(cube->levels() - 1) + " levels)"};
    }
};

// Source "surroundings" (core/environment_faces.h): the scene without its reflecting objects,
// drawn by a renderer of its own (the same surface pipelines) from the centre onto the six faces,
// each face's image mirrored into the cube's texels; the mips by the upload's blits (at a
// power-of-two size each blit's bilinear tap at the scaled texel centre is the 2x2 mean).
Status renderSurroundings(FeatureContext& fc, PanoramaCube& cube) {
    const int size = int(cube.size());
    TEXMAP_TRY_ASSIGN(Scene faces, surroundingsScene(fc.scene, 0));
    RendererOptions options;
    options.defects = fc.options.defects;  // the GPU's sabotage reaches its face renders too
    TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> renderer,
                      Renderer::create(fc.ctx, fc.compiler, faces, options));
    FrameCapture capture(*renderer);
    const bool mirror = !hasDefect(fc.options.defects, "surroundings-unmirrored");  // sabotage
    std::vector<glm::vec4> texels(size_t(size) * size * 6);
    for (int face = 0; face < 6; ++face) {
        TEXMAP_TRY_ASSIGN(Scene view, surroundingsScene(fc.scene, face));
        TEXMAP_TRY_ASSIGN(Frame image, capture.render(view.camera, {size, size, 1}));
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i)
                texels[(size_t(face) * size + j) * size + i] =
                    glm::vec4(glm::vec3(image.at(mirror ? size - 1 - i : i, j)), 1.0f);
    }
    return uploadImage(fc.ctx, cube.image(), texels.data(), texels.size() * sizeof(glm::vec4));
}

Result<std::unique_ptr<RenderFeature>> createEnvironmentCube(FeatureContext& fc) {
    auto feature = std::make_unique<EnvironmentCubeFeature>();
    const uint32_t size = uint32_t(fc.scene.environment.cube.size);
    TEXMAP_TRY_ASSIGN(feature->cube, PanoramaCube::create(fc.ctx, size, "environment cube"));
    if (fc.scene.environment.cube.source == CubeSource::Surroundings) {
        feature->fromPanorama = false;
        TEXMAP_TRY(renderSurroundings(fc, *feature->cube));
    }
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string environmentCubeNotNeeded(const Scene& scene, const SceneFeatures&) {
    return sceneReflects(scene) ? ""
                                : "no material reflects (reflectance 0): no cube map, no "
                                  "conversion or mip passes";
}

// The panorama (its file), the face size and the source.
std::string environmentCubeKey(const Scene& scene, const SceneNeeds&) {
    const EnvironmentCube& c = scene.environment.cube;
    // The surroundings depend on the whole scene: never kept across a reload.
    static std::atomic<uint64_t> reloads{0};
    const std::string surroundings =
        c.source == CubeSource::Surroundings ? std::to_string(++reloads) : "";
    return joinKey({fileStamp(scene.environment.image), std::to_string(c.size),
                    std::to_string(int(c.source)), surroundings});
}

}  // namespace

const FeatureInfo kEnvironmentCubeFeature = {
    "environment cube",
    "the environment cube map, its conversion and mip passes (compute) and its sampler",
    environmentCubeNotNeeded, createEnvironmentCube, environmentCubeKey};

}  // namespace texmap
