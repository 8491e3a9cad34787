#include "surface_options.h"

#include "displacement.h"
#include "file_access.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace texmap {

const char* const kSurfaceOptionKeys[8] = {"lighting", "specular",    "shininess", "shading",
                                           "bump",     "reflectance", "roughness", "displacement"};

namespace {

Result<glm::dvec2> readUvScale(const JsonReader& r) {
    if (!r.has("uvScale")) return glm::dvec2(1.0);
    const JsonReader s = r.child("uvScale");
    if (!s.json().is_array() || s.size() != 2 || !s.json()[0].is_number() ||
        !s.json()[1].is_number())
        return s.error("expected [su, sv], two numbers");
    const glm::dvec2 v(s.json()[0].get<double>(), s.json()[1].get<double>());
    for (int i = 0; i < 2; ++i) {
        if (std::string problem = float32Problem(v[i]); !problem.empty()) return s.error(problem);
        if (!(std::abs(v[i]) <= 1e6)) return s.error("must be within [-1e6, 1e6]");
    }
    return v;
}

Result<std::string> readImageFile(const JsonReader& r) {
    TEXMAP_TRY_ASSIGN(std::string file, r.string("file"));
    std::filesystem::path path(file);
    if (path.is_relative()) path = std::filesystem::path(r.file()).parent_path() / path;
    if (auto why = unreadableFileReason(path))
        return r.errorAt("file", *why + ": " + path.string());
    return path.string();
}

Result<BumpOptions> parseBump(const JsonReader& r) {
    TEXMAP_TRY(r.requireObject());
    BumpOptions b;
    TEXMAP_TRY_ASSIGN(std::string source, r.choice("source", {"map", "height", "noise", "none"}));
    if (source == "none") {
        TEXMAP_TRY(r.allowOnlyKeys({"source"}));
        return b;
    }
    if (source == "map") {
        TEXMAP_TRY(r.allowOnlyKeys({"source", "file", "strength", "encoding", "uvScale"}));
        b.source = BumpSource::Map;
        TEXMAP_TRY_ASSIGN(std::string encoding, r.choice("encoding", {"signed", "raw"}, "signed"));
        b.rawVectors = encoding == "raw";
    } else if (source == "height") {
        TEXMAP_TRY(r.allowOnlyKeys({"source", "file", "strength", "uvScale"}));
        b.source = BumpSource::Height;
    } else {
        TEXMAP_TRY(r.allowOnlyKeys({"source", "strength", "scale", "offset"}));
        b.source = BumpSource::Noise;
        TEXMAP_TRY_ASSIGN(b.scale, r.number("scale", 1.0));
        TEXMAP_TRY_ASSIGN(b.offset, r.vec3("offset", glm::dvec3(0.0)));
        if (!(std::abs(b.scale) <= 1e6)) return r.errorAt("scale", "must be within [-1e6, 1e6]");
    }
    if (b.source != BumpSource::Noise) {
        TEXMAP_TRY_ASSIGN(b.file, readImageFile(r));
        TEXMAP_TRY_ASSIGN(b.uvScale, readUvScale(r));
    }
    TEXMAP_TRY_ASSIGN(b.strength, r.number("strength", 1.0));
    if (b.strength < 0.0) return r.errorAt("strength", "must be >= 0");
    return b;
}

Result<DisplacementOptions> parseDisplacement(const JsonReader& r) {
    TEXMAP_TRY(r.requireObject());
    TEXMAP_TRY(r.allowOnlyKeys({"amount", "level", "method"}));
    DisplacementOptions d;
    d.enabled = true;
    TEXMAP_TRY_ASSIGN(d.amount, r.number("amount", d.amount));
    if (!(std::abs(d.amount) <= 1e3)) return r.errorAt("amount", "must be within [-1e3, 1e3]");
    // Any number: displacementLevel() clamps it as the spec's equal spacing does (a level of 0
    // or above 64 is drawn at 1 or 64, never as a hole).
    TEXMAP_TRY_ASSIGN(d.level, r.number("level", d.level));
    TEXMAP_TRY_ASSIGN(std::string method,
                      r.choice("method", {"tessellation", "compute"}, "tessellation"));
    d.method = method == "compute" ? DisplacementMethod::Compute : DisplacementMethod::Tessellation;
    return d;
}

}  // namespace

Result<SurfaceOptions> parseSurfaceOptions(const JsonReader& r) {
    TEXMAP_TRY(r.requireObject());
    SurfaceOptions o;
    TEXMAP_TRY_ASSIGN(std::string lighting,
                      r.choice("lighting", {"lambert", "blinn-phong"}, "lambert"));
    o.lighting = lighting == "blinn-phong" ? LightingModel::BlinnPhong : LightingModel::Lambert;
    if (o.lighting == LightingModel::Lambert) {
        for (const char* key : {"specular", "shininess"})
            if (r.has(key))
                return r.errorAt(key,
                                 "needs \"lighting\": \"blinn-phong\" (Lambert has no "
                                 "specular term)");
    }
    TEXMAP_TRY_ASSIGN(o.specular, r.color("specular", o.specular));
    TEXMAP_TRY_ASSIGN(o.shininess, r.number("shininess", o.shininess));
    // pow(x, y) on the GPU is exp2(y log2 x); its error grows with y (3 + 2|y log2 x| ULP), and
    // above a few thousand the highlight is narrower than a pixel anyway.
    if (!(o.shininess > 0.0 && o.shininess <= 4096.0))
        return r.errorAt("shininess", "must be in (0, 4096]");
    TEXMAP_TRY_ASSIGN(std::string shading, r.choice("shading", {"phong", "gouraud"}, "phong"));
    o.shading = shading == "gouraud" ? ShadingRate::PerVertex : ShadingRate::PerFragment;
    if (r.has("bump")) {
        TEXMAP_TRY_ASSIGN(o.bump, parseBump(r.child("bump")));
    }
    if (o.bump.source != BumpSource::None && o.shading == ShadingRate::PerVertex)
        return r.errorAt("bump",
                         "needs \"shading\": \"phong\" (Gouraud lights the vertices, where a "
                         "bump map has no effect)");
    TEXMAP_TRY_ASSIGN(o.reflectance, r.number("reflectance", 0.0));
    if (!(o.reflectance >= 0.0 && o.reflectance <= 1.0))
        return r.errorAt("reflectance", "must be in [0, 1]");
    TEXMAP_TRY_ASSIGN(o.roughness, r.number("roughness", 0.0));
    if (!(o.roughness >= 0.0 && o.roughness <= 1.0))
        return r.errorAt("roughness", "must be in [0, 1]");
    if (o.reflectance > 0.0 && o.shading == ShadingRate::PerVertex)
        return r.errorAt("reflectance",
                         "needs \"shading\": \"phong\" (the reflection is looked up per "
                         "fragment)");
    if (r.has("displacement")) {
        TEXMAP_TRY_ASSIGN(o.displacement, parseDisplacement(r.child("displacement")));
        if (o.bump.source != BumpSource::Height && o.bump.source != BumpSource::Noise)
            return r.errorAt("displacement",
                             "needs a \"bump\" with \"source\": \"height\" or \"noise\" (it "
                             "moves the surface by that height field)");
    }
    return o;
}

nlohmann::json withoutSurfaceKeys(const nlohmann::json& material) {
    nlohmann::json rest = material;
    if (!rest.is_object()) return rest;
    for (const char* key : kSurfaceOptionKeys) rest.erase(key);
    return rest;
}

uint32_t shadingVariant(const SurfaceOptions& o) {
    uint32_t v = 0;
    if (o.lighting == LightingModel::BlinnPhong) v |= gpu::kShadingBlinnPhong;
    if (o.shading == ShadingRate::PerVertex) v |= gpu::kShadingGouraud;
    const uint32_t bump = o.bump.source == BumpSource::Map      ? gpu::kBumpMap
                          : o.bump.source == BumpSource::Height ? gpu::kBumpHeight
                          : o.bump.source == BumpSource::Noise  ? gpu::kBumpNoise
                                                                : gpu::kBumpNone;
    if (o.reflectance > 0.0) v |= gpu::kShadingReflect;
    if (o.displacement.enabled && o.displacement.method == DisplacementMethod::Tessellation)
        v |= gpu::kShadingTessellated;
    return v | (bump << gpu::kShadingBumpShift);
}

std::string shadingVariantName(uint32_t variant) {
    static const char* const bumps[4] = {"no bump", "bump map", "height-map bump", "noise bump"};
    return std::string(variant & gpu::kShadingBlinnPhong ? "blinn-phong" : "lambert") + ", " +
           (variant & gpu::kShadingGouraud ? "gouraud" : "phong") + ", " +
           bumps[(variant >> gpu::kShadingBumpShift) & gpu::kShadingBumpMask] +
           (variant & gpu::kShadingReflect ? ", reflects" : "") +
           (variant & gpu::kShadingTessellated ? ", tessellated" : "");
}

std::map<std::string, std::string> shadingDefines(uint32_t variant) {
    std::map<std::string, std::string> defines;
    const uint32_t bump = (variant >> gpu::kShadingBumpShift) & gpu::kShadingBumpMask;
    if (bump == gpu::kBumpMap || bump == gpu::kBumpHeight) defines["TEXMAP_BUMP_TEXTURE"] = "1";
    if (bump == gpu::kBumpNoise) defines["TEXMAP_BUMP_NOISE"] = "1";
    // The environment cube's binding (kBindingEnvironmentCube) exists only where something
    // reflects.
    if (variant & gpu::kShadingReflect) defines["TEXMAP_REFLECT"] = "1";
    return defines;
}

std::string surfaceOptionsKey(const SurfaceOptions& o) {
    char text[512];
    const BumpOptions& b = o.bump;
    std::snprintf(text, sizeof text,
                  "%d|%.17g,%.17g,%.17g|%.17g|%d|%d|%.17g|%d|%.17g,%.17g|%.17g|%.17g,%.17g,%.17g|",
                  int(o.lighting), o.specular.x, o.specular.y, o.specular.z, o.shininess,
                  int(o.shading), int(b.source), b.strength, int(b.rawVectors), b.uvScale.x,
                  b.uvScale.y, b.scale, b.offset.x, b.offset.y, b.offset.z);
    char reflect[160];
    const DisplacementOptions& d = o.displacement;
    std::snprintf(reflect, sizeof reflect, "|%.17g|%.17g|%d,%.17g,%.17g,%d", o.reflectance,
                  o.roughness, int(d.enabled), d.amount, d.level, int(d.method));
    return text + b.file + reflect;
}

void packSurfaceOptions(const SurfaceOptions& o, gpu::MaterialParams& p) {
    p.surfaceSpecular = gpu::vec4(glm::vec3(o.specular), float(o.shininess));
    const BumpOptions& b = o.bump;
    if (b.source == BumpSource::Noise) {
        p.surfaceBump = gpu::vec4(float(b.strength), 0.0f, float(b.scale), 0.0f);
        // n has period 256 in each axis, so the offset is reduced in double: the GPU then adds a
        // small float to scale * p (README, "rebase").
        p.surfaceBumpOffset =
            gpu::vec4(float(std::fmod(b.offset.x, 256.0)), float(std::fmod(b.offset.y, 256.0)),
                      float(std::fmod(b.offset.z, 256.0)), 0.0f);
    } else {
        p.surfaceBump = gpu::vec4(float(b.strength), b.rawVectors ? 1.0f : 0.0f, float(b.uvScale.x),
                                  float(b.uvScale.y));
        p.surfaceBumpOffset = gpu::vec4(0.0f);
    }
    p.surfaceReflect = gpu::vec4(float(o.reflectance), float(o.roughness), 0.0f, 0.0f);
    const DisplacementOptions& d = o.displacement;
    p.surfaceDisplace =
        d.enabled ? gpu::vec4(float(d.amount), float(displacementLevel(d.level)), 0.0f, 0.0f)
                  : gpu::vec4(0.0f);
}

}  // namespace texmap
