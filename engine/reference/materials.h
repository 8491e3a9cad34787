// CPU evaluation of each material kind, written from the formulas in the kinds' header comments
// (engine/core/materials/<kind>.h/.cpp), in double precision, independently of the GLSL. Each
// kind's evaluator lives in engine/reference/materials/<kind>.cpp; a new kind adds its file and
// one line in the table in materials.cpp. Nothing else here names a kind: textures, baked fields
// and noise tables are built from what the kinds declare (core/material_kind.h, MaterialNeeds).
#pragma once

#include "sampler.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/material_kind.h"
#include "core/materials/noise_family.h"
#include "core/noise_tables.h"
#include "core/object_bounds.h"
#include "core/result.h"
#include "core/sampler_spec.h"
#include "noise.h"

namespace texmap {
struct Scene;
}

namespace texmap::reference {

// Where a camera sample meets a surface, in the object space of the hit object.
struct SurfaceHit {
    glm::dvec3 objectPoint{0.0};
    // The change of the surface point for one step of the render's sample grid in image x and y
    // (1/k output pixel at k samples per axis: the GPU renders a k-times larger image and
    // differentiates per pixel of that image), by ray differentials against the plane of the hit
    // triangle. Zero: no footprint (every octave kept); infinite: the differential ray was
    // parallel to the plane or met it behind the camera (every octave faded out).
    glm::dvec3 dPdx{0.0}, dPdy{0.0};
    // The mesh UV at the point and its change per sample step (the same ray differentials).
    glm::dvec2 uv{0.0}, dUVdx{0.0}, dUVdy{0.0};
    // World space, unit (zero where undefined). normal: the interpolated vertex normal;
    // geometricNormal: the triangle's plane, facing the viewer; viewDirection: from the point
    // towards the eye; tangent and bitangent: the mesh's tangent frame, zero where it has none.
    glm::dvec3 normal{0.0}, geometricNormal{0.0}, viewDirection{0.0};
    glm::dvec3 tangent{0.0}, bitangent{0.0};
};

// A noise field sampled at the texel centres of an N^3 grid over a box in noise space (q), looked
// up as Vulkan's linear filter does: the reference's model of a "baked" noise material's 3D
// texture, in double precision.
struct BakedField {
    BakeDomain domain;
    std::vector<double> values;  // texel (i, j, k) at ((k * N) + j) * N + i

    // The texel with each index clamped to [0, N-1] (CLAMP_TO_EDGE).
    double texel(int64_t i, int64_t j, int64_t k) const;
    // Trilinear: uvw = (q - origin) / extent, x = uvw.x N - 0.5, i0 = floor(x), a = x - i0
    // (likewise y, z), blend of the 8 texels i0..i0+1 (each index clamped).
    double sample(const glm::dvec3& q) const;
};

// What one material's evaluation reads beyond its parameters (null when it needs none).
struct MaterialInputs {
    const NoiseTables* noise = nullptr;
    const BakedField* baked = nullptr;      // a material that declared a BakedFieldNeed
    const Texture* texture = nullptr;       // the first TextureNeed of the material
    const SamplerState* sampler = nullptr;  // and the sampler it declared
    int anisotropy = 1;                     // that sampler's anisotropy (not modelled)
    const ObjectBounds* bounds = nullptr;   // the box of the objects using it (a mapping's frame)
};

// The reference's sampler for what a material declared (engine/core/sampler_spec.h).
SamplerState referenceSampler(const SamplerSpec& spec);
// The coordinate (and its derivatives) a texture material samples at.
struct TextureLookup {
    glm::dvec3 coord{0.0}, dx{0.0}, dy{0.0};
};
// The material's texture coordinate at the hit (its evaluator's `lookup`); zero for a material
// without a texture.
TextureLookup materialTextureLookup(const MaterialDesc& m, const SurfaceHit& hit,
                                    const MaterialInputs& inputs);
// The absolute error of that coordinate the GPU's arithmetic may add (its evaluator's
// `coordinateError`; e.g. atan and acos of a spherical mapping): 0 when exact up to float.
double materialCoordinateError(const MaterialDesc& m);
// The factor the albedo applies to the texel per channel (its evaluator's `texelScale`; 1 when it
// has none).
glm::dvec3 materialTexelScale(const MaterialDesc& m);

// The texture a material declared, as the GPU holds it: level 0 from the declaration's texels
// (decoded to linear double), the rest by the GPU's blit rule (linear blits of the level above,
// sRGB filtered in linear space, each level rounded to 8 bits) when it has mipmaps. Null, with
// `error` set, when the texels cannot be loaded.
std::shared_ptr<const Texture> loadDeclaredTexture(const TextureNeed& need, std::string& error);

// The per-render data of the materials: the noise tables (makeNoiseTables(scene.noiseSeed), built
// only if some material used by an object needs them) and one baked field per baked noise
// material (null for every other material index).
struct MaterialContext {
    std::shared_ptr<const NoiseTables> noise;
    std::vector<std::shared_ptr<const BakedField>> baked;  // indexed like Scene::materials
    // The first texture each material declared, with the mip chain the GPU makes (linear blits
    // of the level above, sRGB filtered in linear space, each level rounded to 8 bits), and its
    // sampler, by material.
    std::vector<std::shared_ptr<const Texture>> textures;
    std::vector<SamplerState> samplers;
    std::vector<int> anisotropy;
    std::vector<ObjectBounds> bounds;  // materialObjectBounds, by material
    std::string error;                 // a texture that could not be loaded

    // Preconditions: every material used by an object passes checkMaterial. The bakes run on
    // `threads` std::threads (<= 1: the calling thread); the values do not depend on it.
    static MaterialContext create(const Scene& scene, int threads);
    MaterialInputs inputs(size_t material) const;
};

// What a material returns (the GLSL's ShadingSample, shaders/common/surface_point.glsl): the
// albedo (linear RGB), the shading normal (world space, unit), a mirror reflectance, and the
// region: a small integer that changes wherever the result is discontinuous (constant across
// regions where it is continuous).
struct MaterialValue {
    glm::dvec3 albedo{0.0};
    uint32_t region = 0;
    glm::dvec3 normal{0.0};
    double reflectance = 0.0;
};
// A material that only colours the surface: the hit's own normal.
inline MaterialValue shadingValue(const glm::dvec3& albedo, uint32_t region,
                                  const SurfaceHit& hit) {
    return {albedo, region, hit.normal, 0.0};
}

// How one material kind is evaluated on the CPU.
struct MaterialEvaluator {
    std::string_view kind;  // MaterialDesc::kind
    struct Option {
        std::string name;
        std::vector<std::string> values;  // the values the evaluator understands
    };
    // Parameters the function reads, checked once before rendering.
    std::vector<std::string> scalars, vectors;
    std::vector<Option> options;
    MaterialValue (*evaluate)(const MaterialDesc& m, const SurfaceHit& hit,
                              const MaterialInputs& inputs);
    bool usesNoise = false;  // reads MaterialInputs::noise (and ::baked when baked)
    // Further checks of the values (nullptr: none).
    Status (*validate)(const MaterialDesc& m) = nullptr;
    // Texture materials: where the texture is looked up (nullptr: no texture), and the absolute
    // coordinate error the GPU's arithmetic may add there (nullptr: none beyond float rounding).
    TextureLookup (*lookup)(const MaterialDesc& m, const SurfaceHit& hit,
                            const MaterialInputs& inputs) = nullptr;
    double (*coordinateError)(const MaterialDesc& m) = nullptr;
    // Texture materials whose albedo is the texel times a per-channel factor (albedo =
    // scale * texel.rgb, e.g. glTF's baseColorFactor): the factor (nullptr: 1, the texel itself).
    // The bound rules scale the texel's legal range by it.
    glm::dvec3 (*texelScale)(const MaterialDesc& m) = nullptr;
};

// nullptr for an unknown kind.
const MaterialEvaluator* findMaterialEvaluator(std::string_view kind);

// An Error unless the kind is known and every parameter its evaluator reads is present (and,
// for options, has a value the evaluator understands).
Status checkMaterial(const MaterialDesc& m);

// Dispatch by m.kind. Preconditions: checkMaterial(m) succeeds and `inputs` holds what the
// evaluator uses; otherwise the albedo is NaN and the region 0 (render() checks first and returns
// an Error instead).
MaterialValue evaluateMaterial(const MaterialDesc& m, const SurfaceHit& hit,
                               const MaterialInputs& inputs);
glm::dvec3 materialAlbedo(const MaterialDesc& m, const SurfaceHit& hit,
                          const MaterialInputs& inputs);
uint32_t materialRegion(const MaterialDesc& m, const SurfaceHit& hit, const MaterialInputs& inputs);
// The same at a point with no footprint and no inputs (for the kinds that need none).
glm::dvec3 materialAlbedo(const MaterialDesc& m, const glm::dvec3& objectPoint);
uint32_t materialRegion(const MaterialDesc& m, const glm::dvec3& objectPoint);

// The noise family (engine/core/materials/noise_family.h): the fractal parameters (scalars
// octaves, lacunarity, gain; option weight) and the field f(q) chosen by option "field":
// "noise" -> n(q), "fbm" -> fbm(q, footprint), "turbulence" -> turbulence(q, footprint).
FractalParams noiseFractalParams(const MaterialDesc& m);
double noiseField(const MaterialDesc& m, const NoiseTables& tables, const glm::dvec3& q,
                  double footprint);
// The field at every texel centre origin + (ijk + 0.5) / N * extent with footprint
// domain.texelFootprint(), on `threads` std::threads (the values do not depend on it).
BakedField bakeNoiseField(const MaterialDesc& m, const NoiseTables& tables,
                          const BakeDomain& domain, int threads);

// Folds a 64-bit integer (e.g. a cell index) into 32 bits; values less than 2^32 apart stay
// distinct.
uint32_t foldToUint32(int64_t value);
// A well-mixed 64-bit hash of a sequence of 64-bit values (order matters).
uint64_t hashValues(std::initializer_list<uint64_t> values);

}  // namespace texmap::reference
