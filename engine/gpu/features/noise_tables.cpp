#include "noise_tables.h"

#include "../../../shaders/shared/gpu_types.h"
#include "../gpu_types.h"
#include "../resources.h"
#include "core/noise_tables.h"

namespace texmap {

namespace {

class NoiseTablesFeature final : public RenderFeature {
  public:
    Buffer tables;
    VkShaderStageFlags stages = kAllPassStages;  // FeatureContext::passStages
    std::vector<BindingDesc> frameBindings() const override {
        return {{gpu::kBindingNoiseTables, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, stages}};
    }
    void writeFrameBindings(DescriptorWriter& w, VkDescriptorSet set) const override {
        w.buffer(set, gpu::kBindingNoiseTables, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, tables.buffer);
    }
};

Result<std::unique_ptr<RenderFeature>> createNoiseTables(FeatureContext& fc) {
    auto feature = std::make_unique<NoiseTablesFeature>();
    feature->stages = fc.passStages;
    const gpu::NoiseTablesGpu g = packNoiseTables(makeNoiseTables(fc.scene.noiseSeed));
    TEXMAP_TRY_ASSIGN(
        feature->tables,
        createBufferWithData(fc.ctx, &g, sizeof g, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                             "noise tables (seed " + std::to_string(fc.scene.noiseSeed) + ")"));
    fc.ctx.objects().describe(feature->tables.buffer.serial(),
                              "256 gradients by rejection sampling + permutation, " +
                                  std::to_string(sizeof g) + " bytes");
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string noiseTablesNotNeeded(const Scene&, const SceneFeatures& f) {
    return f.noiseTables ? "" : "no material evaluates Perlin noise";
}

}  // namespace

std::string noiseTablesKey(const Scene& scene, const SceneNeeds&) {
    return std::to_string(scene.noiseSeed);
}

const FeatureInfo kNoiseTablesFeature = {"noise tables", "noise tables (gradients, permutation)",
                                         noiseTablesNotNeeded, createNoiseTables, noiseTablesKey};

}  // namespace texmap
