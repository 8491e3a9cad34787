#include "materials.h"

#include "parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "core/json_reader.h"
#include "core/materials/texture_materials.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "core/texture_image.h"

namespace texmap::reference {

namespace {

// Stripes (engine/core/materials/stripes.cpp): s = dot(p, axis),
//   hard:   colour = sin(pi s / width) > 0 ? color1 : color0
//   smooth: t = (1 + sin(pi s / width)) / 2, colour = (1 - t) color0 + t color1
glm::dvec3 stripesAlbedo(const MaterialDesc& m, const glm::dvec3& p) {
    const double s = glm::dot(p, m.vector("axis"));
    const double wave = std::sin(std::numbers::pi * s / m.scalar("width"));
    const glm::dvec3 c0 = m.vector("color0"), c1 = m.vector("color1");
    if (m.option("blend") == "hard") return wave > 0.0 ? c1 : c0;
    const double t = 0.5 * (1.0 + wave);
    return (1.0 - t) * c0 + t * c1;
}

// Hard stripes jump at s = k * width, so the cell index floor(s / width) labels the stripes;
// smooth stripes are continuous everywhere.
uint32_t stripesRegion(const MaterialDesc& m, const glm::dvec3& p) {
    if (m.option("blend") != "hard") return 0;
    const double s = glm::dot(p, m.vector("axis"));
    return foldToUint32(int64_t(std::floor(s / m.scalar("width"))));
}

// The integer cell (floor(px/size), floor(py/size), floor(pz/size)) of the tiles.
struct Cell {
    int64_t x, y, z;
};

Cell tileCell(const MaterialDesc& m, const glm::dvec3& p) {
    const double size = m.scalar("size");
    return {int64_t(std::floor(p.x / size)), int64_t(std::floor(p.y / size)),
            int64_t(std::floor(p.z / size))};
}

// Tiles (engine/core/materials/tiles.cpp): c = floor(px/size) + floor(py/size) + floor(pz/size),
// even -> color0, odd -> color1.
glm::dvec3 tilesAlbedo(const MaterialDesc& m, const glm::dvec3& p) {
    const Cell cell = tileCell(m, p);
    const int64_t c = cell.x + cell.y + cell.z;
    return c % 2 == 0 ? m.vector("color0") : m.vector("color1");  // c % 2 is -1 for odd c < 0
}

uint32_t tilesRegion(const MaterialDesc& m, const glm::dvec3& p) {
    const Cell cell = tileCell(m, p);
    return uint32_t(hashValues({uint64_t(cell.x), uint64_t(cell.y), uint64_t(cell.z)}));
}

// Adapters for the kinds that read only the point.
template <glm::dvec3 (*Albedo)(const MaterialDesc&, const glm::dvec3&),
          uint32_t (*Region)(const MaterialDesc&, const glm::dvec3&)>
MaterialValue pointEvaluate(const MaterialDesc& m, const SurfaceHit& hit, const MaterialInputs&) {
    return {Albedo(m, hit.objectPoint), Region(m, hit.objectPoint)};
}

// --- the noise family (engine/core/materials/noise_family.h) --------------------------------

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// GLSL mix(a, b, t).
glm::dvec3 blend(const glm::dvec3& a, const glm::dvec3& b, double t) {
    return (1.0 - t) * a + t * b;
}

// f at the hit. Per fragment: q = scale p + offset with the offset as given (the noise has
// period 256, so this equals the GPU's reduced offset exactly; with "rebase": false the GPU uses
// the naive float offset on purpose and the reference stays exact), footprint
// scale * max(|dP/dx|, |dP/dy|). Baked: the trilinear lookup of the baked grid at
// q = scale p + gpuNoiseOffset(m), the q of the GPU's bake domain (noiseBakeDomain).
double familyField(const MaterialDesc& m, const SurfaceHit& hit, const MaterialInputs& in) {
    const double scale = m.scalar("scale");
    if (isBaked(m)) {
        if (!in.baked) return kNaN;
        return in.baked->sample(scale * hit.objectPoint + gpuNoiseOffset(m));
    }
    if (!in.noise) return kNaN;
    // "antialias": false keeps every octave (the footprint clamp off), for the aliasing test.
    const double clamp = m.option("antialias") == "true" ? 1.0 : 0.0;
    const double footprint = clamp * scale * std::max(glm::length(hit.dPdx), glm::length(hit.dPdy));
    return noiseField(m, *in.noise, scale * hit.objectPoint + m.vector("offset"), footprint);
}

// noise: t = 0.5 + 0.5 f (noise, fbm) or t = f (turbulence), colour = mix(c0, c1, clamp(t, 0, 1)).
MaterialValue noiseEvaluate(const MaterialDesc& m, const SurfaceHit& hit,
                            const MaterialInputs& in) {
    const double f = familyField(m, hit, in);
    const double t = m.option("field") == "turbulence" ? f : 0.5 + 0.5 * f;
    return {blend(m.vector("color0"), m.vector("color1"), std::clamp(t, 0.0, 1.0)), 0};
}

// marble: v = sin(frequency dot(p, axis) + amplitude f), t = (1 + v) / 2, ramp through the
// colours evenly spaced: two: mix(c0, c1, t); three: [0, 1/2] c0 -> c1, [1/2, 1] c1 -> c2.
MaterialValue marbleEvaluate(const MaterialDesc& m, const SurfaceHit& hit,
                             const MaterialInputs& in) {
    const double f = familyField(m, hit, in);
    const double t =
        0.5 * (1.0 + std::sin(m.scalar("frequency") * glm::dot(hit.objectPoint, m.vector("axis")) +
                              m.scalar("amplitude") * f));
    const glm::dvec3 c0 = m.vector("color0"), c1 = m.vector("color1"), c2 = m.vector("color2");
    const bool three = m.scalar("colorCount") == 3.0;
    const glm::dvec3 ramp = !three     ? blend(c0, c1, t)
                            : t <= 0.5 ? blend(c0, c1, 2.0 * t)
                                       : blend(c1, c2, 2.0 * t - 1.0);
    // Above Nyquist the stripes fade to the ramp's mean colour over a uniformly distributed phase
    // phi: t = (1 + sin phi)/2, so P(t < 1/2) = 1/2, E[2t | t < 1/2] = 1 - 2/pi and
    // E[2t - 1 | t >= 1/2] = 2/pi, giving c0/pi + (1 - 2/pi) c1 + c2/pi (two colours: the
    // midpoint). With the object-space footprint w = max(|dP/dx|, |dP/dy|) (0 with "antialias":
    // false) and x = frequency w, the stripes keep full contrast below pi/2 and none above pi, with
    // s(u) = u^2 (3 - 2u) between.
    const double pi = std::numbers::pi;
    const glm::dvec3 mean = !three ? 0.5 * (c0 + c1) : (c0 + c2) / pi + (1.0 - 2.0 / pi) * c1;
    const double antialias = m.option("antialias") == "true" ? 1.0 : 0.0;
    const double w = antialias * std::max(glm::length(hit.dPdx), glm::length(hit.dPdy));
    const double x = m.scalar("frequency") * w;
    const double u = std::isnan(x) ? 1.0 : std::clamp((x - pi / 2) / (pi / 2), 0.0, 1.0);
    const double contrast = 1.0 - u * u * (3.0 - 2.0 * u);
    return {mean + contrast * (ramp - mean), 0};
}

// wood: r = |p - dot(p, axis) axis|, x = frequency r + amplitude f, t = fract(x) = x - floor(x),
// colour = mix(c0, c1, t); the ring index floor(x) is the region (t jumps from 1 to 0 there).
MaterialValue woodEvaluate(const MaterialDesc& m, const SurfaceHit& hit, const MaterialInputs& in) {
    const double f = familyField(m, hit, in);
    const glm::dvec3 axis = m.vector("axis"), p = hit.objectPoint;
    const double r = glm::length(p - glm::dot(p, axis) * axis);
    const double x = m.scalar("frequency") * r + m.scalar("amplitude") * f;
    const double ring = std::floor(x);
    // A double outside the int64 range (or NaN) has no integer to convert to.
    const uint32_t region = std::abs(ring) < 0x1.0p62 ? foldToUint32(int64_t(ring)) : 0u;
    return {blend(m.vector("color0"), m.vector("color1"), x - ring), region};
}

// mottled: t = smoothstep(threshold - softness, threshold + softness, f) with smoothstep(a, b, x) =
// s^2 (3 - 2s), s = clamp((x - a) / (b - a), 0, 1); softness 0: t = f > threshold ? 1 : 0, and
// that bit is the region (the only discontinuity).
MaterialValue mottledEvaluate(const MaterialDesc& m, const SurfaceHit& hit,
                              const MaterialInputs& in) {
    const double f = familyField(m, hit, in);
    const double threshold = m.scalar("threshold"), softness = m.scalar("softness");
    const glm::dvec3 c0 = m.vector("color0"), c1 = m.vector("color1");
    if (std::isnan(f)) return {glm::dvec3(kNaN), 0};
    if (softness == 0.0) {
        const bool above = f > threshold;
        return {above ? c1 : c0, above ? 1u : 0u};
    }
    const double a = threshold - softness, b = threshold + softness;
    const double s = std::clamp((f - a) / (b - a), 0.0, 1.0);
    return {blend(c0, c1, s * s * (3.0 - 2.0 * s)), 0};
}

Status validateNoiseFamily(const MaterialDesc& m) {
    const std::string where = "material \"" + m.name + "\" (kind \"" + m.kind + "\")";
    const double octaves = m.scalar("octaves");
    if (!(octaves >= 1.0 && octaves <= 64.0 && octaves == std::floor(octaves)))
        return makeError(where + ": octaves must be an integer in [1, 64]");
    if (!(m.scalar("scale") > 0.0) || !std::isfinite(m.scalar("scale")))
        return makeError(where + ": scale must be positive and finite");
    if (isBaked(m)) {
        const double n = m.scalar("bakeResolution");
        if (!(n >= 1.0 && n <= 512.0 && n == std::floor(n)))
            return makeError(where + ": bakeResolution must be an integer in [1, 512]");
    }
    if (m.kind == "marble" && m.scalar("colorCount") != 2.0 && m.scalar("colorCount") != 3.0)
        return makeError(where + ": colorCount must be 2 or 3");
    if (m.kind == "mottled" && !(m.scalar("softness") >= 0.0))
        return makeError(where + ": softness must be >= 0");
    return Ok{};
}

// What every noise-family evaluator reads, plus `scalars` and `vectors` of the kind.
MaterialEvaluator noiseFamilyEvaluator(
    std::string_view kind, std::vector<std::string> scalars, std::vector<std::string> vectors,
    MaterialValue (*evaluate)(const MaterialDesc&, const SurfaceHit&, const MaterialInputs&)) {
    MaterialEvaluator e;
    e.kind = kind;
    e.scalars = {"scale", "octaves", "lacunarity", "gain", "bakeResolution"};
    e.scalars.insert(e.scalars.end(), scalars.begin(), scalars.end());
    e.vectors = {"offset", "color0", "color1"};
    e.vectors.insert(e.vectors.end(), vectors.begin(), vectors.end());
    e.options = {{"field", {"noise", "fbm", "turbulence"}},
                 {"weight", {"hermite", "quintic"}},
                 {"strategy", {"per-fragment", "baked"}},
                 {"rebase", {"true", "false"}},
                 {"antialias", {"true", "false"}}};
    e.evaluate = evaluate;
    e.usesNoise = true;
    e.validate = validateNoiseFamily;
    return e;
}

// Image and volume materials (engine/core/materials/texture_materials.h).
TextureLookup imageLookup(const MaterialDesc& m, const SurfaceHit& hit) {
    const glm::dvec2 scale(m.scalar("uvScaleU"), m.scalar("uvScaleV"));
    return {glm::dvec3(hit.uv * scale, 0.0), glm::dvec3(hit.dUVdx * scale, 0.0),
            glm::dvec3(hit.dUVdy * scale, 0.0)};
}

TextureLookup volumeLookup(const MaterialDesc& m, const SurfaceHit& hit) {
    const double k = 0.5 * m.scalar("scale");  // the box [-1,1]^3 fills [0,1]^3 at scale 1
    return {hit.objectPoint * k + 0.5, hit.dPdx * k, hit.dPdy * k};
}

MaterialValue textureEvaluate(const MaterialDesc& m, const SurfaceHit& hit,
                              const MaterialInputs& in) {
    if (!in.texture) return {glm::dvec3(std::numeric_limits<double>::quiet_NaN()), 0};
    const TextureLookup l = materialTextureLookup(m, hit);
    return {glm::dvec3(sampleGrad(*in.texture, materialSampler(m), l.coord, l.dx, l.dy)), 0};
}

// The table: one entry per kind.
const std::vector<MaterialEvaluator>& evaluators() {
    static const std::vector<MaterialEvaluator> table = {
        {"stripes",
         {"width"},
         {"axis", "color0", "color1"},
         {{"blend", {"hard", "smooth"}}},
         pointEvaluate<stripesAlbedo, stripesRegion>},
        {"tiles", {"size"}, {"color0", "color1"}, {}, pointEvaluate<tilesAlbedo, tilesRegion>},
        noiseFamilyEvaluator("noise", {}, {}, noiseEvaluate),
        noiseFamilyEvaluator("marble", {"colorCount", "frequency", "amplitude"}, {"color2", "axis"},
                             marbleEvaluate),
        noiseFamilyEvaluator("wood", {"frequency", "amplitude"}, {"axis"}, woodEvaluate),
        noiseFamilyEvaluator("mottled", {"threshold", "softness"}, {}, mottledEvaluate),
        {"image", {"uvScaleU", "uvScaleV", "lodBias", "anisotropy"}, {}, {}, textureEvaluate},
        {"volume",
         {"scale", "resolution", "lodBias", "anisotropy"},
         {"color0", "color1"},
         {},
         textureEvaluate},
    };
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

SamplerState materialSampler(const MaterialDesc& m) {
    SamplerState s;
    const std::string& filter = m.option("filter");
    s.magFilter = s.minFilter = filter == "nearest" ? Filter::Nearest : Filter::Linear;
    s.mipmapMode = m.option("mipmaps") != "true" ? MipmapMode::None
                   : filter == "trilinear"       ? MipmapMode::Linear
                                                 : MipmapMode::Nearest;
    auto wrap = [](const std::string& w) {
        return w == "mirror"         ? Wrap::MirroredRepeat
               : w == "clamp"        ? Wrap::ClampToEdge
               : w == "border"       ? Wrap::ClampToBorder
               : w == "mirror-clamp" ? Wrap::MirrorClampToEdge
                                     : Wrap::Repeat;
    };
    s.wrapU = wrap(m.option("wrapU"));
    s.wrapV = wrap(m.option("wrapV"));
    s.wrapW = wrap(m.option("wrapW"));
    s.lodBias = m.scalar("lodBias");
    return s;
}

TextureLookup materialTextureLookup(const MaterialDesc& m, const SurfaceHit& hit) {
    return m.kind == "image" ? imageLookup(m, hit) : volumeLookup(m, hit);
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

std::shared_ptr<const Texture> loadMaterialTexture(const MaterialDesc& m, std::string& error) {
    TextureLevel level;
    bool srgb = true, eightBit = true;
    Texture::Kind kind = Texture::Kind::Image2D;
    if (m.kind == "image") {
        auto image =
            loadTextureImage(m.option("file"),
                             m.option("colorspace") == "srgb" ? ColorRole::Color : ColorRole::Data);
        if (!image) {
            error = image.error().message;
            return nullptr;
        }
        const Frame f = textureToLinearFrame(*image);
        level.width = f.width;
        level.height = f.height;
        for (const glm::vec4& v : f.rgba) level.texels.push_back(glm::dvec4(v));
        srgb = image->format == TexelFormat::Rgba8Srgb;
        eightBit = image->format != TexelFormat::Rgba32Float;
    } else {
        kind = Texture::Kind::Image3D;
        const int n = int(m.scalar("resolution"));
        level.width = level.height = level.depth = n;
        const std::vector<uint8_t> bytes = generateVolume(m);
        for (size_t i = 0; i < bytes.size(); i += 4)
            level.texels.push_back(
                glm::dvec4(srgbToLinear(bytes[i] / 255.0), srgbToLinear(bytes[i + 1] / 255.0),
                           srgbToLinear(bytes[i + 2] / 255.0), bytes[i + 3] / 255.0));
    }
    if (m.option("mipmaps") != "true") {
        Texture t;
        t.kind = kind;
        t.levels.push_back(std::move(level));
        return std::make_shared<const Texture>(std::move(t));
    }
    return std::make_shared<const Texture>(blitMipChain(std::move(level), kind, srgb, eightBit));
}

}  // namespace

MaterialContext MaterialContext::create(const Scene& scene, int threads) {
    MaterialContext context;
    context.baked.resize(scene.materials.size());
    context.textures.resize(scene.materials.size());
    {
        std::vector<bool> usedByObject(scene.materials.size(), false);
        for (const SceneObject& o : scene.objects)
            if (o.material < usedByObject.size()) usedByObject[o.material] = true;
        for (size_t i = 0; i < scene.materials.size(); ++i)
            if (usedByObject[i] && usesTexture(scene.materials[i]) && context.error.empty())
                context.textures[i] = loadMaterialTexture(scene.materials[i], context.error);
    }
    std::vector<bool> used(scene.materials.size(), false);
    for (const SceneObject& o : scene.objects)
        if (o.material < used.size()) used[o.material] = true;
    bool needNoise = false;
    for (size_t i = 0; i < used.size(); ++i) {
        const MaterialEvaluator* e = findMaterialEvaluator(scene.materials[i].kind);
        needNoise = needNoise || (used[i] && e && e->usesNoise);
    }
    if (!needNoise) return context;
    context.noise = std::make_shared<const NoiseTables>(makeNoiseTables(scene.noiseSeed));
    for (size_t i = 0; i < used.size(); ++i) {
        const MaterialDesc& m = scene.materials[i];
        const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
        if (!used[i] || !e || !e->usesNoise || !isBaked(m)) continue;
        context.baked[i] = std::make_shared<const BakedField>(
            bakeNoiseField(m, *context.noise, noiseBakeDomain(scene, i), threads));
    }
    return context;
}

MaterialInputs MaterialContext::inputs(size_t material) const {
    MaterialInputs in;
    in.noise = noise.get();
    if (material < baked.size()) in.baked = baked[material].get();
    if (material < textures.size()) in.texture = textures[material].get();
    return in;
}

}  // namespace texmap::reference
