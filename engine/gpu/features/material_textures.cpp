#include "material_textures.h"

#include <utility>

#include "../resources.h"
#include "../samplers.h"
#include "feature_keys.h"

namespace texmap {

namespace {

struct MaterialTexture {
    Image image;
    UniqueSampler sampler;
};

class MaterialTexturesFeature final : public RenderFeature {
  public:
    std::vector<MaterialTexture> textures;
};

VkFormat vulkanFormat(TexelFormat f) {
    switch (f) {
        case TexelFormat::Rgba8Srgb:
            return VK_FORMAT_R8G8B8A8_SRGB;
        case TexelFormat::Rgba8Unorm:
            return VK_FORMAT_R8G8B8A8_UNORM;
        case TexelFormat::Rgba32Float:
            return VK_FORMAT_R32G32B32A32_SFLOAT;
    }
    return VK_FORMAT_UNDEFINED;
}

ImageKind imageKind(TextureShape shape) {
    switch (shape) {
        case TextureShape::Image2D:
            return ImageKind::Image2D;
        case TextureShape::Image3D:
            return ImageKind::Image3D;
        case TextureShape::Cube:
            return ImageKind::Cube;
    }
    return ImageKind::Image2D;
}

Result<MaterialTexture> buildTexture(FeatureContext& fc, const MaterialDesc& m,
                                     const TextureNeed& need) {
    TEXMAP_TRY_ASSIGN(TextureImage texels, need.texels());
    ImageDesc desc;
    desc.name = need.label;
    desc.kind = imageKind(need.shape);
    desc.format = vulkanFormat(texels.format);
    desc.width = uint32_t(texels.width);
    desc.height = uint32_t(texels.height);
    desc.depth = uint32_t(texels.depth);
    desc.mipLevels = need.sampler.mipmaps ? 0u : 1u;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    MaterialTexture t;
    const SamplerSpec spec = gpuSamplerSpec(need.sampler, fc.options.defects);
    // The sampler first: its device checks (linear filtering of this format, mirror-clamp,
    // anisotropy) fail before any upload.
    TEXMAP_TRY_ASSIGN(
        t.sampler, createSampler(fc.ctx, samplerDescFor(spec, m.name + " sampler", desc.format)));
    TEXMAP_TRY_ASSIGN(t.image, createImage(fc.ctx, desc));
    TEXMAP_TRY(uploadImage(fc.ctx, t.image, texels.texels.data(), texels.texels.size()));
    return t;
}

Result<std::unique_ptr<RenderFeature>> createMaterialTextures(FeatureContext& fc) {
    auto feature = std::make_unique<MaterialTexturesFeature>();
    fc.textureLevels.resize(fc.scene.materials.size());
    for (size_t i = 0; i < fc.scene.materials.size(); ++i) {
        for (const TextureNeed& need : fc.needs.materials[i].textures) {
            TEXMAP_TRY_ASSIGN(MaterialTexture t, buildTexture(fc, fc.scene.materials[i], need));
            fc.textureLevels[i].push_back(t.image.desc.mipLevels);
            fc.materialBindings.push_back(
                {i,
                 {need.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fc.passStages},
                 t.image.view,
                 t.sampler});
            feature->textures.push_back(std::move(t));
        }
    }
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string materialTexturesNotNeeded(const Scene&, const SceneFeatures& f) {
    if (f.textures2D || f.textures3D) return "";
    return "no material samples a 2D image or a 3D volume";
}

}  // namespace

SamplerSpec gpuSamplerSpec(SamplerSpec spec, const DefectSet& defects) {
    if (hasDefect(defects, "wrong-wrap"))
        for (TextureWrap& w : spec.wrap)
            w = w == TextureWrap::Repeat ? TextureWrap::Mirror : TextureWrap::Repeat;
    if (hasDefect(defects, "nearest-for-trilinear") && spec.filter == TextureFilter::Trilinear)
        spec.filter = TextureFilter::Nearest;
    if (hasDefect(defects, "lod-bias-plus-one")) spec.lodBias += 1.0;
    // The graded LOD biases of the sensitivity sweep (docs/sensitivity.md).
    for (const auto& [name, bias] : {std::pair<const char*, double>{"lod-bias-0.125", 0.125},
                                     {"lod-bias-0.25", 0.25},
                                     {"lod-bias-0.5", 0.5},
                                     {"lod-bias-1", 1.0}})
        if (hasDefect(defects, name)) spec.lodBias += bias;
    return spec;
}

// Per textured material: each texture's declaration and sampler, and its texels' source: the
// file's stamp, or (generated texels) every parameter of the material.
std::string materialTexturesKey(const Scene& scene, const SceneNeeds& needs) {
    std::string key;
    for (size_t i = 0; i < needs.materials.size(); ++i)
        for (const TextureNeed& t : needs.materials[i].textures) {
            const std::string stamp = fileStamp(t.label);
            key += std::to_string(i) + ":" + std::to_string(t.binding) + "," +
                   textureShapeName(t.shape) + "," + samplerKey(t.sampler) + "," +
                   (stamp != t.label ? stamp : materialKey(scene.materials[i])) + ";";
        }
    return key;
}

const FeatureInfo kMaterialTexturesFeature = {
    "material textures", "material textures (2D images, 3D volumes), their mip chains and samplers",
    materialTexturesNotNeeded, createMaterialTextures, materialTexturesKey};

}  // namespace texmap
