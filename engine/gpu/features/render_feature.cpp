#include "render_feature.h"

#include <algorithm>

#include "../../../shaders/shared/gpu_types.h"
#include "core/surface_options.h"

namespace texmap {

Result<std::vector<uint32_t>> FeatureContext::compile(ShaderSource source,
                                                      const std::string& label) {
    for (const std::string& name : options.defects)
        if (const DefectInfo* d = findDefect(name); d && *d->define)
            source.defines[d->define] = d->value;
    const PrecompiledShader* ready = nullptr;
    if (precompiled)
        for (const PrecompiledShader& p : *precompiled)
            if (p.source == source) ready = &p;
    TEXMAP_TRY_ASSIGN(CompiledShader shader,
                      ready ? Result<CompiledShader>(ready->shader) : compiler.compile(source));
    compiled.push_back({source, label, source.stage, shader.spirv.size() * 4, shader.fromCache,
                        shader.files, shader.key});
    return std::move(shader.spirv);
}

std::vector<ComputeBand> computeBands(VkExtent2D extent) {
    const uint32_t rows = std::max(1u, kComputeBandPixels / std::max(1u, extent.width));
    std::vector<ComputeBand> bands;
    for (uint32_t y = 0; y < extent.height; y += rows)
        bands.push_back({y, std::min(rows, extent.height - y)});
    return bands;
}

VkShaderStageFlags passStagesFor(const Scene& scene, const RendererOptions& options) {
    if (options.path != RenderPath::Raster) return kAllPassStages;
    for (const SceneObject& o : scene.objects)
        if (o.material < scene.materials.size() &&
            (shadingVariant(scene.materials[o.material].surface) & gpu::kShadingTessellated))
            return kAllPassStages | kTessellationStages;
    return kAllPassStages;
}

}  // namespace texmap
