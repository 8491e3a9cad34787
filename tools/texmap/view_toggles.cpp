#include "view_toggles.h"

#include <functional>

namespace texmap {

namespace {

constexpr int kAnisotropyOn = 8;

// The override path of a material: "materials.NAME" or, inline, "objects.I.material" (the
// scene names those "objects[I].material"); empty for names that are neither.
std::string overridePath(const MaterialDesc& m) {
    const std::string prefix = "objects[";
    if (m.name.rfind(prefix, 0) == 0) {
        const size_t close = m.name.find(']');
        if (close == std::string::npos || m.name.substr(close) != "].material") return "";
        return "objects." + m.name.substr(prefix.size(), close - prefix.size()) + ".material";
    }
    if (m.name.find_first_of(".[]") != std::string::npos) return "";
    return "materials." + m.name;
}

// One material as a toggle sees it: as the scene has it now (the overrides applied), and whether
// the bump and environment toggles turned its bump or its reflection off.
struct Toggled {
    const MaterialDesc& m;
    bool bumpOff = false;
    bool reflectionOff = false;
};

bool isTexture(const Toggled& t) {
    return t.m.kind == "image" || t.m.kind == "volume";
}
bool isImage(const Toggled& t) {
    return t.m.kind == "image";
}
bool isNoise(const Toggled& t) {
    return t.m.options.count("strategy") > 0;
}
bool hasBump(const Toggled& t) {
    return t.m.surface.bump.source != BumpSource::None;
}
bool reflects(const Toggled& t) {
    return t.m.surface.reflectance > 0.0;
}
// Gouraud lights the vertices, where there is no bump and no reflection vector: a bumped or
// reflecting material is Phong only (core/surface_options.h), so the shading toggle leaves it
// alone while its bump or reflection is on.
bool canBeGouraud(const Toggled& t) {
    return !hasBump(t) && !reflects(t);
}

std::string option(const MaterialDesc& m, const std::string& key) {
    auto it = m.options.find(key);
    return it == m.options.end() ? "" : it->second;
}

std::string bumpName(BumpSource source) {
    switch (source) {
        case BumpSource::Map:
            return "map";
        case BumpSource::Height:
            return "height";
        case BumpSource::Noise:
            return "noise";
        case BumpSource::None:
            break;
    }
    return "none";
}

std::string shadingName(const MaterialDesc& m) {
    return m.surface.shading == ShadingRate::PerVertex ? "gouraud" : "phong";
}

struct ToggleRule {
    char key;
    const char* name;
    bool (*applies)(const Toggled&);
    std::string (*state)(const Toggled&);
};

const ToggleRule kRules[] = {
    {'F', "texture filter", isTexture, [](const Toggled& t) { return option(t.m, "filter"); }},
    {'M', "mipmaps", isImage, [](const Toggled& t) { return option(t.m, "mipmaps"); }},
    {'A', "anisotropy", isTexture,
     [](const Toggled& t) {
         return std::to_string(
                    int(t.m.scalars.count("anisotropy") ? t.m.scalar("anisotropy") : 1)) +
                "x";
     }},
    {'L', "lookup", isImage, [](const Toggled& t) { return option(t.m, "lookup"); }},
    {'S', "noise strategy", isNoise, [](const Toggled& t) { return option(t.m, "strategy"); }},
    {'U', "bump", [](const Toggled& t) { return hasBump(t) || t.bumpOff; },
     [](const Toggled& t) {
         return t.bumpOff ? std::string("off") : bumpName(t.m.surface.bump.source);
     }},
    {'G', "Gouraud / Phong", canBeGouraud, [](const Toggled& t) { return shadingName(t.m); }},
    {'E', "environment reflection", [](const Toggled& t) { return reflects(t) || t.reflectionOff; },
     [](const Toggled& t) { return t.reflectionOff ? std::string("off") : std::string("on"); }},
};

// The next value of a toggle for one material, as overrides (path suffix -> value; none: remove
// the override, which gives the scene's own value back).
using NextValues = std::map<std::string, std::optional<std::string>>;

NextValues nextValues(char key, const Toggled& t) {
    const MaterialDesc& m = t.m;
    switch (key) {
        case 'F': {
            const std::string f = option(m, "filter");
            const std::string next = f == "nearest"    ? "bilinear"
                                     : f == "bilinear" ? "trilinear"
                                                       : "nearest";
            // Anisotropy needs a linear filter: it goes off with nearest.
            if (next == "nearest") return {{"filter", next}, {"anisotropy", "1"}};
            return {{"filter", next}};
        }
        case 'M':
            return {{"mipmaps", option(m, "mipmaps") == "true" ? "false" : "true"}};
        case 'A': {
            const bool on = m.scalars.count("anisotropy") && m.scalar("anisotropy") > 1;
            if (on) return {{"anisotropy", "1"}};
            NextValues v{{"anisotropy", std::to_string(kAnisotropyOn)}};
            if (option(m, "filter") == "nearest") v["filter"] = "bilinear";
            return v;
        }
        case 'L':
            // The lecture's lookup in a scene takes level 0 with nearest or bilinear
            // (texture_materials.cpp), so switching to it also sets those.
            if (option(m, "lookup") == "lecture") return {{"lookup", "hardware"}};
            return {{"lookup", "lecture"},
                    {"mipmaps", "false"},
                    {"anisotropy", "1"},
                    {"filter", option(m, "filter") == "nearest" ? "nearest" : "bilinear"}};
        case 'S':
            return {{"strategy", option(m, "strategy") == "baked" ? "per-fragment" : "baked"}};
        case 'U':
            // Off: the whole bump object replaced by source none (which takes no other key).
            // On: the scene's own bump, and its own shading, which a bump requires to be Phong
            // (the G toggle may have made the unbumped material Gouraud meanwhile).
            if (t.bumpOff) return {{"bump", std::nullopt}, {"shading", std::nullopt}};
            return {{"bump", R"({"source": "none"})"}};
        case 'E':
            // Off: reflectance 0 (with no material reflecting, the scene builds no cube and the
            // background is the lat-long image again). On: the scene's own reflectance, and its
            // own shading (a reflection requires Phong).
            if (t.reflectionOff) return {{"reflectance", std::nullopt}, {"shading", std::nullopt}};
            return {{"reflectance", "0"}};
        case 'G':
            // Each material flipped, so that a scene with both (phong.json) swaps them, and a
            // second press gives the scene's own frame back.
            return {{"shading", m.surface.shading == ShadingRate::PerVertex ? "phong" : "gouraud"}};
    }
    return {};
}

}  // namespace

std::vector<ToggleInfo> SceneToggles::available(const Scene& scene) const {
    std::vector<ToggleInfo> out;
    for (const ToggleRule& rule : kRules) {
        std::string state;
        for (const MaterialDesc& m : scene.materials) {
            const std::string path = overridePath(m);
            const Toggled t{m, bumpOff(path), reflectionOff(path)};
            if (path.empty() || !rule.applies(t)) continue;
            const std::string s = rule.state(t);
            if (state.find(s) == std::string::npos) state += (state.empty() ? "" : ", ") + s;
        }
        if (!state.empty()) out.push_back({rule.key, rule.name, state});
    }
    return out;
}

bool SceneToggles::press(char key, const Scene& scene) {
    const ToggleRule* rule = nullptr;
    for (const ToggleRule& r : kRules)
        if (r.key == key) rule = &r;
    if (!rule) return false;
    bool any = false;
    for (const MaterialDesc& m : scene.materials) {
        const std::string path = overridePath(m);
        const Toggled t{m, bumpOff(path), reflectionOff(path)};
        if (path.empty() || !rule->applies(t)) continue;
        for (const auto& [suffix, value] : nextValues(key, t)) {
            if (value)
                overrides_[path + "." + suffix] = *value;
            else
                overrides_.erase(path + "." + suffix);
        }
        any = true;
    }
    return any;
}

std::vector<std::string> SceneToggles::overrides() const {
    std::vector<std::string> out;
    for (const auto& [path, value] : overrides_) out.push_back(path + "=" + value);
    return out;
}

}  // namespace texmap
