#include "materials.h"

#include <cmath>
#include <limits>
#include <numbers>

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

// The table: one entry per kind.
const std::vector<MaterialEvaluator>& evaluators() {
    static const std::vector<MaterialEvaluator> table = {
        {"stripes",
         {"width"},
         {"axis", "color0", "color1"},
         {{"blend", {"hard", "smooth"}}},
         stripesAlbedo,
         stripesRegion},
        {"tiles", {"size"}, {"color0", "color1"}, {}, tilesAlbedo, tilesRegion},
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
    return Ok{};
}

glm::dvec3 materialAlbedo(const MaterialDesc& m, const glm::dvec3& objectPoint) {
    const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
    if (!e) return glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    return e->albedo(m, objectPoint);
}

uint32_t materialRegion(const MaterialDesc& m, const glm::dvec3& objectPoint) {
    const MaterialEvaluator* e = findMaterialEvaluator(m.kind);
    if (!e) return 0;
    return e->region(m, objectPoint);
}

}  // namespace texmap::reference
