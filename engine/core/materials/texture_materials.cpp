#include "texture_materials.h"

#include <cmath>
#include <filesystem>

#include "../file_access.h"
#include "../json_reader.h"
#include "../object_bounds.h"
#include "../scene.h"
#include "two_colors.h"

namespace texmap {

namespace {

Status readSampler(const JsonReader& r, MaterialDesc& m, int axes) {
    TEXMAP_TRY_ASSIGN(m.options["filter"],
                      r.choice("filter", {"nearest", "bilinear", "trilinear"}, "trilinear"));
    bool mipmaps;
    TEXMAP_TRY_ASSIGN(mipmaps, r.boolean("mipmaps", axes == 2));
    m.options["mipmaps"] = mipmaps ? "true" : "false";
    TEXMAP_TRY_ASSIGN(m.scalars["lodBias"], r.number("lodBias", 0.0));
    int anisotropy;
    TEXMAP_TRY_ASSIGN(anisotropy, r.integer("anisotropy", 1, 1, 16));
    m.scalars["anisotropy"] = anisotropy;
    if (anisotropy > 1 && m.options["filter"] == "nearest")
        return r.errorAt("anisotropy",
                         "needs filter bilinear or trilinear (anisotropy with nearest filtering "
                         "stalls lavapipe and is not what a user wants)");
    const char* axisNames[3] = {"wrapU", "wrapV", "wrapW"};
    std::vector<std::string> wraps(3, "repeat");
    if (r.has("wrap")) {
        const JsonReader w = r.child("wrap");
        if (w.json().is_string()) {
            TEXMAP_TRY_ASSIGN(wraps[0], r.choice("wrap", {"repeat", "mirror", "clamp", "border",
                                                          "mirror-clamp"}));
            wraps[1] = wraps[2] = wraps[0];
        } else {
            TEXMAP_TRY(w.requireArray());
            if (int(w.size()) != axes)
                return w.error("expected " + std::to_string(axes) + " wrap modes, one per axis");
            for (int i = 0; i < axes; ++i) {
                nlohmann::json wrapper = {{"mode", w.json()[size_t(i)]}};
                JsonReader one(wrapper, r.file(), w.path() + "[" + std::to_string(i) + "]");
                TEXMAP_TRY_ASSIGN(wraps[size_t(i)], one.choice("mode", {"repeat", "mirror", "clamp",
                                                                        "border", "mirror-clamp"}));
            }
        }
    }
    for (int i = 0; i < 3; ++i) m.options[axisNames[i]] = wraps[size_t(i)];
    return Ok{};
}

// [a, b], two finite numbers, as (a, b, 1).
Result<glm::dvec3> readPair(const JsonReader& r, const char* key) {
    const JsonReader s = r.child(key);
    if (!s.json().is_array() || s.size() != 2 || !s.json()[0].is_number() ||
        !s.json()[1].is_number())
        return s.error("expected [u, v], two numbers");
    const glm::dvec3 v(s.json()[0].get<double>(), s.json()[1].get<double>(), 1.0);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || std::abs(v.x) > 1e30 || std::abs(v.y) > 1e30)
        return s.error("number out of range");
    return v;
}

uint32_t mappingCode(const MaterialDesc& m) {
    const std::string& mapping = m.option("mapping");
    return mapping == "spherical"     ? gpu::kMappingSpherical
           : mapping == "cylindrical" ? gpu::kMappingCylindrical
           : mapping == "planar"      ? gpu::kMappingPlanar
                                      : gpu::kMappingUv;
}

uint32_t filterCode(const MaterialDesc& m) {
    const std::string& f = m.option("filter");
    return f == "nearest" ? 0u : f == "bilinear" ? 1u : 2u;
}

}  // namespace

SamplerSpec textureSamplerSpec(const MaterialDesc& m) {
    SamplerSpec s;
    parseTextureFilter(m.option("filter"), s.filter);
    s.mipmaps = m.option("mipmaps") == "true";
    parseTextureWrap(m.option("wrapU"), s.wrap[0]);
    parseTextureWrap(m.option("wrapV"), s.wrap[1]);
    parseTextureWrap(m.option("wrapW"), s.wrap[2]);
    s.lodBias = m.scalar("lodBias");
    s.anisotropy = int(m.scalar("anisotropy"));
    return s;
}

std::string_view ImageMaterialKind::name() const {
    return "image";
}

Result<MaterialDesc> ImageMaterialKind::parse(const JsonReader& r) const {
    TEXMAP_TRY(r.allowOnlyKeys({"kind", "file", "colorspace", "uvScale", "uvOffset", "mapping",
                                "filter", "mipmaps", "lodBias", "anisotropy", "wrap", "lookup"}));
    MaterialDesc m;
    std::string file;
    TEXMAP_TRY_ASSIGN(file, r.string("file"));
    std::filesystem::path path(file);
    if (path.is_relative()) path = std::filesystem::path(r.file()).parent_path() / path;
    if (auto why = unreadableFileReason(path))
        return r.errorAt("file", *why + ": " + path.string());
    m.options["file"] = path.string();
    TEXMAP_TRY_ASSIGN(m.options["colorspace"], r.choice("colorspace", {"srgb", "linear"}, "srgb"));
    glm::dvec3 scale(1.0);
    if (r.has("uvScale")) {
        TEXMAP_TRY_ASSIGN(scale, readPair(r, "uvScale"));
    }
    m.scalars["uvScaleU"] = scale.x;
    m.scalars["uvScaleV"] = scale.y;
    glm::dvec3 offset(0.0);
    if (r.has("uvOffset")) {
        TEXMAP_TRY_ASSIGN(offset, readPair(r, "uvOffset"));
    }
    m.scalars["uvOffsetU"] = offset.x;
    m.scalars["uvOffsetV"] = offset.y;
    TEXMAP_TRY_ASSIGN(m.options["mapping"],
                      r.choice("mapping", {"uv", "spherical", "cylindrical", "planar"}, "uv"));
    TEXMAP_TRY(readSampler(r, m, 2));
    TEXMAP_TRY_ASSIGN(m.options["lookup"], r.choice("lookup", {"hardware", "lecture"}, "hardware"));
    if (m.option("lookup") == "lecture") {
        if (m.option("wrapU") != "repeat" || m.option("wrapV") != "repeat")
            return r.errorAt("lookup", "the lecture's lookup implements REPEAT wrapping only");
        if (m.scalar("anisotropy") > 1)
            return r.errorAt("lookup", "the lecture's lookup has no anisotropic filter");
        // In the fragment pass on lavapipe (Mesa 22.3.6) the written-out lookup over a mip chain
        // came out black (all zero) at a few pixels where the 2x2 quads' level differs inside a
        // subgroup, in the loop that reaches a per-pixel level with a uniform counter (the same
        // code is correct in the compute probe). Until that is understood, the scene path takes
        // level 0 only; the mip-mapped lecture lookups are tested in texture_probe_test.cpp.
        if (m.option("mipmaps") == "true" || m.option("filter") == "trilinear")
            return r.errorAt(
                "lookup",
                "the lecture's lookup in a scene needs \"mipmaps\": false and filter "
                "nearest or bilinear (see engine/core/materials/texture_materials.cpp)");
    }
    return m;
}

MaterialNeeds ImageMaterialKind::needs(const Scene& scene, size_t material) const {
    const MaterialDesc& m = scene.materials[material];
    MaterialNeeds n;
    TextureNeed t;
    t.binding = gpu::kBindingMaterialTexture;
    t.shape = TextureShape::Image2D;
    t.label = m.option("file");
    t.sampler = textureSamplerSpec(m);
    const std::string file = m.option("file");
    const ColorRole role = m.option("colorspace") == "srgb" ? ColorRole::Color : ColorRole::Data;
    t.texels = [file, role] { return loadTextureImage(file, role); };
    n.textures.push_back(std::move(t));
    return n;
}

gpu::MaterialParams ImageMaterialKind::pack(const MaterialDesc& m, const PackInputs& in) const {
    gpu::MaterialParams p{};
    p.scalars = gpu::vec4(float(m.scalar("uvScaleU")), float(m.scalar("uvScaleV")),
                          float(m.scalar("lodBias")), 0.0f);
    p.colorA = gpu::vec4(float(m.scalar("uvOffsetU")), float(m.scalar("uvOffsetV")), 0.0f, 0.0f);
    // y: the texture's mip levels (the lecture's lookup loops over them).
    const uint32_t levels = in.textureLevels.empty() ? 1u : in.textureLevels[0];
    p.integers = gpu::uvec4(filterCode(m), levels, mappingCode(m), 0u);
    // The mapping's frame, from the object's box (core/object_bounds.h): centre and radius, and
    // the box for the cylinder's height and the plane's extents.
    if (in.scene) {
        const ObjectBounds b = materialObjectBounds(*in.scene, in.material);
        p.vectorA = gpu::vec4(glm::vec3(b.centre()), float(b.radius()));
        p.vectorB = gpu::vec4(glm::vec3(b.lo), 0.0f);
        p.scalarsB = gpu::vec4(glm::vec3(b.hi), 0.0f);
    }
    return p;
}

uint32_t ImageMaterialKind::variant(const MaterialDesc& m) const {
    return (m.option("lookup") == "lecture" ? kLecture : kHardware) |
           (mappingCode(m) << gpu::kImageMappingShift);
}

std::string ImageMaterialKind::variantName(uint32_t variant) const {
    static const char* const mappings[4] = {"mesh uv", "spherical", "cylindrical", "planar"};
    return std::string(variant & kLecture ? "lecture's lookup over texelFetch"
                                          : "hardware sampler") +
           ", " + mappings[(variant >> gpu::kImageMappingShift) & 3u] + " mapping";
}

std::string_view VolumeMaterialKind::name() const {
    return "volume";
}

Result<MaterialDesc> VolumeMaterialKind::parse(const JsonReader& r) const {
    TEXMAP_TRY(r.allowOnlyKeys({"kind", "generate", "resolution", "cells", "colors", "scale",
                                "filter", "mipmaps", "lodBias", "anisotropy", "wrap"}));
    MaterialDesc m;
    TEXMAP_TRY_ASSIGN(m.options["generate"], r.choice("generate", {"checker", "rings"}, "checker"));
    int resolution, cells;
    TEXMAP_TRY_ASSIGN(resolution, r.integer("resolution", 32, 1, 512));
    TEXMAP_TRY_ASSIGN(cells, r.integer("cells", 4, 1, 512));
    m.scalars["resolution"] = resolution;
    m.scalars["cells"] = cells;
    if (r.has("colors")) {
        TEXMAP_TRY(readTwoColors(r, m));
    } else {
        m.vectors["color0"] = glm::dvec3(0.05);
        m.vectors["color1"] = glm::dvec3(0.9, 0.6, 0.2);
    }
    TEXMAP_TRY_ASSIGN(m.scalars["scale"], r.number("scale", 1.0));
    TEXMAP_TRY(readSampler(r, m, 3));
    return m;
}

MaterialNeeds VolumeMaterialKind::needs(const Scene& scene, size_t material) const {
    const MaterialDesc m = scene.materials[material];
    MaterialNeeds n;
    TextureNeed t;
    t.binding = gpu::kBindingMaterialTexture;
    t.shape = TextureShape::Image3D;
    t.label = "volume of " + m.name;
    t.sampler = textureSamplerSpec(m);
    t.texels = [m]() -> Result<TextureImage> {
        TextureImage image;
        image.source = m.option("generate") + " volume of " + m.name;
        image.width = image.height = image.depth = int(m.scalar("resolution"));
        image.format = TexelFormat::Rgba8Srgb;
        image.texels = generateVolume(m);
        return image;
    };
    n.textures.push_back(std::move(t));
    return n;
}

gpu::MaterialParams VolumeMaterialKind::pack(const MaterialDesc& m, const PackInputs&) const {
    gpu::MaterialParams p{};
    p.scalars = gpu::vec4(float(m.scalar("scale")), 0.0f, float(m.scalar("lodBias")), 0.0f);
    p.integers = gpu::uvec4(filterCode(m), 0u, 0u, 0u);
    return p;
}

std::vector<uint8_t> generateVolume(const MaterialDesc& m) {
    const int n = int(m.scalar("resolution")), cells = int(m.scalar("cells"));
    std::vector<uint8_t> texels(size_t(n) * n * n * 4);
    uint8_t c[2][3];
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 3; ++i)
            c[k][i] = uint8_t(
                std::lround(255.0 * linearToSrgb(m.vector(k == 0 ? "color0" : "color1")[i])));
    const bool rings = m.option("generate") == "rings";
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                int which;
                if (rings) {
                    const double dx = (x + 0.5) / n - 0.5, dy = (y + 0.5) / n - 0.5,
                                 dz = (z + 0.5) / n - 0.5;
                    which =
                        int(std::floor(2.0 * cells * std::sqrt(dx * dx + dy * dy + dz * dz))) & 1;
                } else {
                    which = ((x * cells / n) + (y * cells / n) + (z * cells / n)) & 1;
                }
                uint8_t* t = &texels[((size_t(z) * n + y) * n + x) * 4];
                t[0] = c[which][0];
                t[1] = c[which][1];
                t[2] = c[which][2];
                t[3] = 255;
            }
    return texels;
}

}  // namespace texmap
