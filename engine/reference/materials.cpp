#include "materials.h"

#include "materials/evaluators.h"

#include "parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "core/features.h"
#include "core/json_reader.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "core/texture_image.h"

namespace texmap::reference {

namespace {

// The table: one entry per kind, each from its file in materials/.
const std::vector<MaterialEvaluator>& evaluators() {
    static const std::vector<MaterialEvaluator> table = [] {
        std::vector<MaterialEvaluator> t = {stripesEvaluator(), tilesEvaluator()};
        for (const MaterialEvaluator& e : noiseFamilyEvaluators()) t.push_back(e);
        for (const MaterialEvaluator& e : textureEvaluators()) t.push_back(e);
        t.push_back(gltfEvaluator());
        return t;
    }();
    return table;
}

// The finaliser of SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", 2014): a bijection on 64 bits with good avalanche.
uint64_t mix64(uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

}  // namespace

uint32_t foldToUint32(int64_t value) {
    // The low 32 bits (two's complement): any 2^32 consecutive values stay distinct, so -1 and 0
    // differ (xor-ing in the high half would map -1 to 0).
    return uint32_t(uint64_t(value));
}

uint64_t hashValues(std::initializer_list<uint64_t> values) {
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (uint64_t v : values) h = mix64(h ^ mix64(v + 0x9e3779b97f4a7c15ull));
    return h;
}

const MaterialEvaluator* findMaterialEvaluator(std::string_view kind) {
    for (const MaterialEvaluator& e : evaluators())
        if (e.kind == kind) return &e;
    return nullptr;
}

Status checkMaterial(const MaterialDesc& m) {
    const std::string where = "material \"" + m.name + "\" (kind \"" + m.kind + "\")";
    const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
    if (!e) {
        std::string known;
        for (const MaterialEvaluator& k : evaluators())
            known += (known.empty() ? "" : " | ") + std::string(k.kind);
        return makeError(
            where + ": the CPU reference has no evaluator for this kind (known: " + known + ")");
    }
    for (const std::string& key : e->scalars)
        if (!m.scalars.count(key)) return makeError(where + ": missing scalar \"" + key + "\"");
    for (const std::string& key : e->vectors)
        if (!m.vectors.count(key)) return makeError(where + ": missing vector \"" + key + "\"");
    for (const MaterialEvaluator::Option& option : e->options) {
        auto found = m.options.find(option.name);
        if (found == m.options.end())
            return makeError(where + ": missing option \"" + option.name + "\"");
        bool understood = false;
        for (const std::string& value : option.values) understood |= value == found->second;
        if (!understood)
            return makeError(where + ": option \"" + option.name + "\" has unsupported value \"" +
                             found->second + "\"");
    }
    if (e->validate) return e->validate(m);
    return Ok{};
}

MaterialValue evaluateMaterial(const MaterialDesc& m, const SurfaceHit& hit,
                               const MaterialInputs& inputs) {
    const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
    if (!e) return {glm::dvec3(std::numeric_limits<double>::quiet_NaN()), 0};
    return e->evaluate(m, hit, inputs);
}

glm::dvec3 materialAlbedo(const MaterialDesc& m, const SurfaceHit& hit,
                          const MaterialInputs& inputs) {
    return evaluateMaterial(m, hit, inputs).albedo;
}

uint32_t materialRegion(const MaterialDesc& m, const SurfaceHit& hit,
                        const MaterialInputs& inputs) {
    return evaluateMaterial(m, hit, inputs).region;
}

glm::dvec3 materialAlbedo(const MaterialDesc& m, const glm::dvec3& objectPoint) {
    return materialAlbedo(m, SurfaceHit{objectPoint}, MaterialInputs{});
}

uint32_t materialRegion(const MaterialDesc& m, const glm::dvec3& objectPoint) {
    return materialRegion(m, SurfaceHit{objectPoint}, MaterialInputs{});
}

FractalParams noiseFractalParams(const MaterialDesc& m) {
    FractalParams f;
    f.octaves = int(m.scalar("octaves"));
    f.lacunarity = m.scalar("lacunarity");
    f.gain = m.scalar("gain");
    f.weight = m.option("weight") == "quintic" ? NoiseWeight::Quintic : NoiseWeight::Hermite;
    return f;
}

double noiseField(const MaterialDesc& m, const NoiseTables& tables, const glm::dvec3& q,
                  double footprint) {
    const FractalParams f = noiseFractalParams(m);
    const std::string& field = m.option("field");
    if (field == "noise") return perlinNoise(tables, q, f.weight);
    if (field == "fbm") return fbm(tables, q, f, footprint);
    if (field == "turbulence") return turbulence(tables, q, f, footprint);
    return std::numeric_limits<double>::quiet_NaN();
}

double BakedField::texel(int64_t i, int64_t j, int64_t k) const {
    const int64_t last = domain.resolution - 1;
    i = std::clamp<int64_t>(i, 0, last);
    j = std::clamp<int64_t>(j, 0, last);
    k = std::clamp<int64_t>(k, 0, last);
    const size_t n = size_t(domain.resolution);
    return values[(size_t(k) * n + size_t(j)) * n + size_t(i)];
}

double BakedField::sample(const glm::dvec3& q) const {
    const double n = domain.resolution;
    const glm::dvec3 x = (q - domain.origin) / domain.extent * n - 0.5;
    if (!(std::abs(x.x) < 0x1.0p52 && std::abs(x.y) < 0x1.0p52 && std::abs(x.z) < 0x1.0p52))
        return std::numeric_limits<double>::quiet_NaN();  // NaN, or far outside any index range
    const glm::dvec3 cell = glm::floor(x), a = x - cell;
    const int64_t i = int64_t(cell.x), j = int64_t(cell.y), k = int64_t(cell.z);
    // Blend in x, then y, then z (the order changes only rounding).
    double layer[2];
    for (int dk = 0; dk < 2; ++dk) {
        double row[2];
        for (int dj = 0; dj < 2; ++dj)
            row[dj] = (1.0 - a.x) * texel(i, j + dj, k + dk) + a.x * texel(i + 1, j + dj, k + dk);
        layer[dk] = (1.0 - a.y) * row[0] + a.y * row[1];
    }
    return (1.0 - a.z) * layer[0] + a.z * layer[1];
}

BakedField bakeNoiseField(const MaterialDesc& m, const NoiseTables& tables,
                          const BakeDomain& domain, int threads) {
    BakedField baked;
    baked.domain = domain;
    const int n = domain.resolution;
    baked.values.assign(size_t(n) * n * n, 0.0);
    const double footprint = domain.texelFootprint();
    // One slice k per task; every value depends only on its own (i, j, k).
    parallelFor(n, threads, [&](int k) {
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const glm::dvec3 centre =
                    domain.origin + (glm::dvec3(i, j, k) + 0.5) / double(n) * domain.extent;
                baked.values[(size_t(k) * n + j) * n + i] =
                    noiseField(m, tables, centre, footprint);
            }
    });
    return baked;
}

SamplerState referenceSampler(const SamplerSpec& spec) {
    SamplerState s;
    s.magFilter = s.minFilter =
        spec.filter == TextureFilter::Nearest ? Filter::Nearest : Filter::Linear;
    s.mipmapMode = !spec.mipmaps                             ? MipmapMode::None
                   : spec.filter == TextureFilter::Trilinear ? MipmapMode::Linear
                                                             : MipmapMode::Nearest;
    auto wrap = [](TextureWrap w) {
        switch (w) {
            case TextureWrap::Repeat:
                return Wrap::Repeat;
            case TextureWrap::Mirror:
                return Wrap::MirroredRepeat;
            case TextureWrap::Clamp:
                return Wrap::ClampToEdge;
            case TextureWrap::Border:
                return Wrap::ClampToBorder;
            case TextureWrap::MirrorClamp:
                return Wrap::MirrorClampToEdge;
        }
        return Wrap::Repeat;
    };
    s.wrapU = wrap(spec.wrap[0]);
    s.wrapV = wrap(spec.wrap[1]);
    s.wrapW = wrap(spec.wrap[2]);
    s.lodBias = spec.lodBias;
    return s;
}

TextureLookup materialTextureLookup(const MaterialDesc& m, const SurfaceHit& hit,
                                    const MaterialInputs& inputs) {
    const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
    return e && e->lookup ? e->lookup(m, hit, inputs) : TextureLookup{};
}

double materialCoordinateError(const MaterialDesc& m) {
    const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
    return e && e->coordinateError ? e->coordinateError(m) : 0.0;
}

glm::dvec3 materialTexelScale(const MaterialDesc& m) {
    const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
    return e && e->texelScale ? e->texelScale(m) : glm::dvec3(1.0);
}

namespace {

// The GPU's mip chain (engine/gpu/resources.cpp): level l+1 is a linear blit of level l, which
// samples level l bilinearly (texel centres, clamp to edge) at the destination texel centres
// scaled into it; sRGB texels are filtered in linear space; each level is stored in 8 bits.
Texture blitMipChain(TextureLevel level0, Texture::Kind kind, bool srgb, bool eightBit) {
    auto store = [&](glm::dvec4 v) {
        if (!eightBit) return v;
        for (int c = 0; c < 4; ++c) {
            const bool encoded = srgb && c < 3;
            const double e =
                encoded ? linearToSrgb(std::clamp(v[c], 0.0, 1.0)) : std::clamp(v[c], 0.0, 1.0);
            const double q = std::round(e * 255.0) / 255.0;
            v[c] = encoded ? srgbToLinear(q) : q;
        }
        return v;
    };
    Texture t;
    t.kind = kind;
    t.levels.push_back(std::move(level0));
    while (true) {
        const TextureLevel& src = t.levels.back();
        if (src.width == 1 && src.height == 1 && src.depth == 1) break;
        TextureLevel dst;
        dst.width = std::max(1, src.width / 2);
        dst.height = std::max(1, src.height / 2);
        dst.depth = std::max(1, src.depth / 2);
        dst.texels.resize(size_t(dst.width) * dst.height * dst.depth);
        auto at = [&](int x, int y, int z) {
            x = std::clamp(x, 0, src.width - 1);
            y = std::clamp(y, 0, src.height - 1);
            z = std::clamp(z, 0, src.depth - 1);
            return src.texels[(size_t(z) * src.height + y) * src.width + x];
        };
        for (int z = 0; z < dst.depth; ++z)
            for (int y = 0; y < dst.height; ++y)
                for (int x = 0; x < dst.width; ++x) {
                    const double u = (x + 0.5) * src.width / dst.width - 0.5;
                    const double v = (y + 0.5) * src.height / dst.height - 0.5;
                    const double w = kind == Texture::Kind::Image3D
                                         ? (z + 0.5) * src.depth / dst.depth - 0.5
                                         : 0.0;
                    const int i = int(std::floor(u)), j = int(std::floor(v)),
                              k = int(std::floor(w));
                    const double a = u - i, b = v - j, c = w - k;
                    glm::dvec4 sum(0.0);
                    for (int dz = 0; dz <= (kind == Texture::Kind::Image3D ? 1 : 0); ++dz)
                        for (int dy = 0; dy <= 1; ++dy)
                            for (int dx = 0; dx <= 1; ++dx) {
                                const double weight =
                                    (dx ? a : 1 - a) * (dy ? b : 1 - b) *
                                    (kind == Texture::Kind::Image3D ? (dz ? c : 1 - c) : 1.0);
                                sum += weight * at(i + dx, j + dy, k + dz);
                            }
                    dst.texels[(size_t(z) * dst.height + y) * dst.width + x] = store(sum);
                }
        t.levels.push_back(std::move(dst));
    }
    return t;
}

}  // namespace

std::shared_ptr<const Texture> loadDeclaredTexture(const TextureNeed& need, std::string& error) {
    auto image = need.texels();
    if (!image) {
        error = image.error().message;
        return nullptr;
    }
    TextureLevel level;
    level.width = image->width;
    level.height = image->height;
    level.depth = image->depth;
    const bool srgb = image->format == TexelFormat::Rgba8Srgb;
    const bool eightBit = image->format != TexelFormat::Rgba32Float;
    const size_t count = size_t(level.width) * level.height * level.depth;
    level.texels.reserve(count);
    if (eightBit) {
        for (size_t i = 0; i < count * 4; i += 4) {
            glm::dvec4 t;
            for (int c = 0; c < 4; ++c) {
                const double v = image->texels[i + size_t(c)] / 255.0;
                t[c] = srgb && c < 3 ? srgbToLinear(v) : v;
            }
            level.texels.push_back(t);
        }
    } else {
        const auto* f = reinterpret_cast<const float*>(image->texels.data());
        for (size_t i = 0; i < count; ++i)
            level.texels.push_back(glm::dvec4(f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]));
    }
    const Texture::Kind kind = need.shape == TextureShape::Image3D ? Texture::Kind::Image3D
                               : need.shape == TextureShape::Cube  ? Texture::Kind::Cube
                                                                   : Texture::Kind::Image2D;
    if (!need.sampler.mipmaps) {
        Texture t;
        t.kind = kind;
        t.levels.push_back(std::move(level));
        return std::make_shared<const Texture>(std::move(t));
    }
    return std::make_shared<const Texture>(blitMipChain(std::move(level), kind, srgb, eightBit));
}

MaterialContext MaterialContext::create(const Scene& scene, int threads) {
    MaterialContext context;
    const SceneNeeds needs = deriveNeeds(scene);
    const size_t n = scene.materials.size();
    context.baked.resize(n);
    context.textures.resize(n);
    context.samplers.resize(n);
    context.anisotropy.assign(n, 1);
    context.bounds.resize(n);
    for (size_t i = 0; i < n; ++i) context.bounds[i] = materialObjectBounds(scene, i);
    bool needNoise = false;
    for (size_t i = 0; i < n; ++i) {
        const MaterialNeeds& need = needs.materials[i];
        needNoise = needNoise || need.noiseTables;
        // The kind's own texture (a bump map is the surface options', reference/bump.h).
        const TextureNeed* own = nullptr;
        for (const TextureNeed& t : need.textures)
            if (!own && !isBumpTexture(t)) own = &t;
        if (!own || !context.error.empty()) continue;
        context.textures[i] = loadDeclaredTexture(*own, context.error);
        context.samplers[i] = referenceSampler(own->sampler);
        context.anisotropy[i] = own->sampler.anisotropy;
    }
    if (!needNoise) return context;
    context.noise = std::make_shared<const NoiseTables>(makeNoiseTables(scene.noiseSeed));
    for (size_t i = 0; i < n; ++i)
        if (const auto& bake = needs.materials[i].bakedField)
            context.baked[i] = std::make_shared<const BakedField>(
                bakeNoiseField(scene.materials[i], *context.noise, bake->domain, threads));
    return context;
}

MaterialInputs MaterialContext::inputs(size_t material) const {
    MaterialInputs in;
    in.noise = noise.get();
    if (material < baked.size()) in.baked = baked[material].get();
    if (material < bounds.size()) in.bounds = &bounds[material];
    if (material < textures.size() && textures[material]) {
        in.texture = textures[material].get();
        in.sampler = &samplers[material];
        in.anisotropy = anisotropy[material];
    }
    return in;
}

}  // namespace texmap::reference
