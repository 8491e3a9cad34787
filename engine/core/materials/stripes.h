#pragma once

#include "../material_kind.h"

namespace texmap {

class StripesKind final : public MaterialKind {
  public:
    // Values of the surface shader's specialization constant 0 (shaders/materials/stripes.glsl).
    // kUniform: both colours are equal, so every blend of them is that colour and the shader
    // leaves the pattern out (measured in texmap bench frames: README, "Frames against glmark2").
    static constexpr uint32_t kSmooth = gpu::kStripesSmooth, kHard = gpu::kStripesHard,
                              kUniform = gpu::kStripesUniform;
    std::string_view name() const override;
    Result<MaterialDesc> parse(const JsonReader& r) const override;
    gpu::MaterialParams pack(const MaterialDesc& m, const PackInputs& in) const override;
    uint32_t variant(const MaterialDesc& m) const override;
    std::string variantName(uint32_t variant) const override;
};

}  // namespace texmap
