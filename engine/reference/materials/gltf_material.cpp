// The glTF material (engine/core/materials/gltf_material.h), from its formula:
//   albedo = baseColorFactor * texel(uv)   (texel = 1 without a base-colour texture)
// with the texel by Vulkan's sampling rules from the model's image and sampler (sampler.h), at
// the interpolated mesh UV and its ray-differential footprint.
#include <limits>

#include "evaluators.h"

namespace texmap::reference {

namespace {

TextureLookup gltfLookup(const MaterialDesc&, const SurfaceHit& hit, const MaterialInputs&) {
    return {glm::dvec3(hit.uv, 0.0), glm::dvec3(hit.dUVdx, 0.0), glm::dvec3(hit.dUVdy, 0.0)};
}

// albedo = baseColorFactor * texel: the factor scales the texel's legal range.
glm::dvec3 gltfTexelScale(const MaterialDesc& m) {
    return m.vector("baseColorFactor");
}

MaterialValue gltfEvaluate(const MaterialDesc& m, const SurfaceHit& hit, const MaterialInputs& in) {
    const glm::dvec3 factor = gltfTexelScale(m);
    if (m.option("baseColorTexture") == "false") return shadingValue(factor, 0, hit);
    if (!in.texture || !in.sampler)
        return shadingValue(glm::dvec3(std::numeric_limits<double>::quiet_NaN()), 0, hit);
    const TextureLookup l = gltfLookup(m, hit, in);
    const glm::dvec4 texel = sampleGrad(*in.texture, *in.sampler, l.coord, l.dx, l.dy);
    return shadingValue(factor * glm::dvec3(texel), 0, hit);
}

}  // namespace

MaterialEvaluator gltfEvaluator() {
    MaterialEvaluator e{"gltf",
                        {"baseColorAlpha", "normalScale", "lodBias", "anisotropy"},
                        {"baseColorFactor"},
                        {{"baseColorTexture", {"true", "false"}}},
                        gltfEvaluate};
    e.lookup = gltfLookup;
    e.texelScale = gltfTexelScale;
    return e;
}

}  // namespace texmap::reference
