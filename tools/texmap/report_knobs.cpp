// The knob table of `texmap bench report`. Adding a knob is one entry in allKnobs(): its name, a
// line saying what it is, its truth rule (report_knobs.h, Truth), a function that returns its
// points for a scene (empty where the scene lacks it: look at the scene's materials with
// usedMaterials(), its meshes, or RendererOptions-like switches through KnobPoint::defects), and
// for Truth::Fixed the overrides that give its truth.
#include "report_knobs.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/file_access.h"
#include "core/json_reader.h"

namespace texmap::report {

using nlohmann::json;

Result<SceneSource> readSceneSource(const std::string& path) {
    if (auto why = unreadableFileReason(path))
        return makeError(path + ": cannot open scene file: " + *why);
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(path + ": cannot open scene file");
    std::stringstream text;
    text << in.rdbuf();
    SceneSource s;
    s.path = path;
    s.text = text.str();
    TEXMAP_TRY_ASSIGN(s.document, parseJson(s.text, path));
    return s;
}

const char* truthName(Truth truth) {
    switch (truth) {
        case Truth::Fixed:
            return "fixed";
        case Truth::Finest:
            return "finest";
        case Truth::Own:
            return "own";
        case Truth::SameSamples:
            return "same-samples";
    }
    return "?";
}

std::vector<MaterialTarget> usedMaterials(const SceneSource& scene,
                                          const std::vector<std::string>& kinds) {
    std::vector<MaterialTarget> out;
    const json& doc = scene.document;
    if (!doc.contains("objects") || !doc["objects"].is_array()) return out;
    auto wanted = [&](const json& m) {
        if (!m.is_object() || !m.contains("kind") || !m["kind"].is_string()) return false;
        if (kinds.empty()) return true;
        for (const std::string& k : kinds)
            if (m["kind"].get<std::string>() == k) return true;
        return false;
    };
    auto add = [&](const std::string& key, const json& m) {
        for (const MaterialTarget& t : out)
            if (t.key == key) return;
        if (wanted(m)) out.push_back({key, &m});
    };
    const json& objects = doc["objects"];
    for (size_t i = 0; i < objects.size(); ++i) {
        if (!objects[i].is_object() || !objects[i].contains("material")) continue;
        const json& m = objects[i]["material"];
        if (m.is_object()) {
            add("objects." + std::to_string(i) + ".material", m);
        } else if (m.is_string()) {
            const std::string name = m.get<std::string>();
            // A name with a dot cannot be addressed by a --set key path.
            if (name.find('.') == std::string::npos && doc.contains("materials") &&
                doc["materials"].is_object() && doc["materials"].contains(name))
                add("materials." + name, doc["materials"][name]);
        }
    }
    return out;
}

std::vector<std::string> setOnAll(const std::vector<MaterialTarget>& targets,
                                  const std::string& suffix, const std::string& value) {
    std::vector<std::string> out;
    for (const MaterialTarget& t : targets) out.push_back(t.key + "." + suffix + "=" + value);
    return out;
}

namespace {

std::string text(const json& j, const char* key, const std::string& fallback) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : fallback;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& more) {
    to.insert(to.end(), more.begin(), more.end());
}

KnobPoint point(const std::string& label, double x, std::vector<std::string> overrides) {
    KnobPoint p;
    p.label = label;
    p.x = x;
    p.overrides = std::move(overrides);
    return p;
}

std::string numberText(double v) {
    return json(v).dump();
}

// --- targets -------------------------------------------------------------------------------

std::vector<MaterialTarget> textureMaterials(const SceneSource& s) {
    return usedMaterials(s, {"image", "volume"});
}

// Image materials with a mip chain (the default), where LOD bias and anisotropy act.
std::vector<MaterialTarget> mipmappedImages(const SceneSource& s) {
    std::vector<MaterialTarget> out;
    for (const MaterialTarget& t : usedMaterials(s, {"image"}))
        if (!(t.json->contains("mipmaps") && (*t.json)["mipmaps"] == false)) out.push_back(t);
    return out;
}

// Image materials the lecture's lookup can draw: REPEAT on both axes (its only wrap mode).
std::vector<MaterialTarget> repeatingImages(const SceneSource& s) {
    std::vector<MaterialTarget> out;
    for (const MaterialTarget& t : usedMaterials(s, {"image"})) {
        const json& j = *t.json;
        bool repeat = !j.contains("wrap") || j["wrap"] == "repeat";
        if (j.contains("wrap") && j["wrap"].is_array()) {
            repeat = true;
            for (const json& w : j["wrap"]) repeat = repeat && w == "repeat";
        }
        if (repeat) out.push_back(t);
    }
    return out;
}

const std::vector<std::string> kNoiseFamily = {"noise", "marble", "wood", "mottled"};

// Noise-family materials with a fractal sum (octaves and the footprint clamp act): marble, wood
// and mottled always; a noise material unless its field is the single-octave "noise".
std::vector<MaterialTarget> fractalMaterials(const SceneSource& s) {
    std::vector<MaterialTarget> out;
    for (const MaterialTarget& t : usedMaterials(s, kNoiseFamily))
        if (!(text(*t.json, "kind", "") == "noise" && text(*t.json, "field", "fbm") == "noise"))
            out.push_back(t);
    return out;
}

// The material JSON of an object (inline or named), or null.
const json* objectMaterial(const json& doc, const json& object) {
    if (!object.contains("material")) return nullptr;
    const json& m = object["material"];
    if (m.is_object()) return &m;
    if (m.is_string() && doc.contains("materials") && doc["materials"].is_object() &&
        doc["materials"].contains(m.get<std::string>()))
        return &doc["materials"][m.get<std::string>()];
    return nullptr;
}

// Whether the object is displaced (a "displacement" object on it or on its material).
bool displaced(const json& doc, const json& object) {
    const json* m = objectMaterial(doc, object);
    return object.contains("displacement") || (m && m->is_object() && m->contains("displacement"));
}

// "objects.I.mesh" of every sphere that is not displaced: a displaced sphere is refined by the
// tessellation knob, and its base mesh times the tessellation is what costs (128 x 256 at level
// 8 is 4M triangles: a minute per reference).
std::vector<std::string> sphereMeshes(const SceneSource& s) {
    std::vector<std::string> out;
    const json& doc = s.document;
    if (!doc.contains("objects") || !doc["objects"].is_array()) return out;
    for (size_t i = 0; i < doc["objects"].size(); ++i) {
        const json& o = doc["objects"][i];
        if (!o.is_object() || !o.contains("mesh") || displaced(doc, o)) continue;
        const json& m = o["mesh"];
        if (m == "sphere" || (m.is_object() && text(m, "type", "") == "sphere"))
            out.push_back("objects." + std::to_string(i) + ".mesh");
    }
    return out;
}

// --- the knobs' points -----------------------------------------------------------------------

std::vector<KnobPoint> sppPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    if (!s.document.contains("objects")) return out;
    for (int k : {1, 2, 4, 8}) {
        KnobPoint p = point(std::to_string(k * k) + " spp", k * k, {});
        p.samplesPerAxis = k;
        out.push_back(p);
    }
    return out;
}

// The sampler settings every filter point pins, so that only the knob's own setting varies.
std::vector<std::string> plainSampler(const SceneSource& s, const std::string& filter) {
    std::vector<std::string> o = setOnAll(textureMaterials(s), "filter", filter);
    append(o, setOnAll(textureMaterials(s), "anisotropy", "1"));
    append(o, setOnAll(usedMaterials(s, {"image"}), "lookup", "hardware"));
    return o;
}

std::vector<KnobPoint> filterPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    if (textureMaterials(s).empty()) return out;
    int x = 0;
    for (const char* f : {"nearest", "bilinear", "trilinear"})
        out.push_back(point(f, x++, plainSampler(s, f)));
    return out;
}

// The textured materials' truth: trilinear over the GPU's mip chain, no bias, isotropic, the
// hardware sampler's rules (the reference models those; anisotropy is implementation-defined).
std::vector<std::string> textureTruth(const SceneSource& s) {
    std::vector<std::string> o = plainSampler(s, "trilinear");
    append(o, setOnAll(mipmappedImages(s), "lodBias", "0"));
    return o;
}

std::vector<KnobPoint> anisotropyPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto images = mipmappedImages(s);
    if (images.empty()) return out;
    // Isotropic and 16x only: lavapipe gives the same picture for 2x, 4x, 8x and 16x (README,
    // "Filtering"; 9.00/255 at each on degenerate.json), and one anisotropic frame of
    // filtering.json takes seconds even at 40x22, so each point more costs minutes.
    for (int a : {1, 16}) {
        std::vector<std::string> o = plainSampler(s, "trilinear");
        append(o, setOnAll(images, "anisotropy", std::to_string(a)));
        out.push_back(point(a == 1 ? "isotropic" : std::to_string(a) + "x", a, o));
    }
    return out;
}

std::vector<KnobPoint> lodBiasPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto images = mipmappedImages(s);
    if (images.empty()) return out;
    for (double b : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
        std::vector<std::string> o = plainSampler(s, "trilinear");
        append(o, setOnAll(images, "lodBias", numberText(b)));
        out.push_back(point("bias " + numberText(b), b, o));
    }
    return out;
}

// The lecture's lookup needs a scene without mip chains (texture_materials.cpp), so both sides
// of the comparison draw level 0 only.
std::vector<KnobPoint> lookupPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto images = repeatingImages(s);
    if (images.empty()) return out;
    for (const char* lookup : {"hardware", "lecture"}) {
        int x = 0;
        for (const char* filter : {"nearest", "bilinear"}) {
            std::vector<std::string> o = setOnAll(images, "lookup", lookup);
            append(o, setOnAll(images, "filter", filter));
            append(o, setOnAll(images, "mipmaps", "false"));
            append(o, setOnAll(images, "anisotropy", "1"));
            KnobPoint p = point(std::string(lookup) + " " + filter, x++, o);
            p.group = lookup;
            out.push_back(p);
        }
    }
    return out;
}

std::vector<KnobPoint> octaveClampPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto targets = fractalMaterials(s);
    if (targets.empty()) return out;
    out.push_back(point("clamp off", 0, setOnAll(targets, "antialias", "false")));
    out.push_back(point("clamp on", 1, setOnAll(targets, "antialias", "true")));
    return out;
}

// The noise family's truth: the field evaluated per sample (not baked), octaves faded at the
// reference's own (1/k pixel) footprint.
std::vector<std::string> noiseTruth(const SceneSource& s) {
    std::vector<std::string> o = setOnAll(fractalMaterials(s), "antialias", "true");
    append(o, setOnAll(usedMaterials(s, kNoiseFamily), "strategy", "per-fragment"));
    return o;
}

std::vector<KnobPoint> octavePoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto targets = fractalMaterials(s);
    if (targets.empty()) return out;
    for (int o : {1, 2, 4, 6, 8})
        out.push_back(point(std::to_string(o) + " octaves", o,
                            setOnAll(targets, "octaves", std::to_string(o))));
    return out;
}

std::vector<KnobPoint> weightPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto targets = usedMaterials(s, kNoiseFamily);
    if (targets.empty()) return out;
    out.push_back(point("hermite", 0, setOnAll(targets, "weight", "hermite")));
    out.push_back(point("quintic", 1, setOnAll(targets, "weight", "quintic")));
    return out;
}

std::vector<KnobPoint> bakePoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto targets = usedMaterials(s, kNoiseFamily);
    if (targets.empty()) return out;
    out.push_back(point("per-fragment", 0, setOnAll(targets, "strategy", "per-fragment")));
    for (int r : {32, 64, 128}) {
        std::vector<std::string> o = setOnAll(targets, "strategy", "baked");
        append(o, setOnAll(targets, "bakeResolution", std::to_string(r)));
        out.push_back(point("baked " + std::to_string(r) + "^3", r, o));
    }
    return out;
}

// Stripes and tiles that show a pattern: two different colours (several example scenes use a
// stripes material of one colour as a plain lit surface for their bump or reflection; there is
// nothing to antialias or to lose far from the origin).
std::vector<MaterialTarget> patterned(const SceneSource& s, const char* kind) {
    std::vector<MaterialTarget> out;
    for (const MaterialTarget& t : usedMaterials(s, {kind})) {
        const json& j = *t.json;
        const bool plain = j.contains("colors") && j["colors"].is_array() &&
                           j["colors"].size() == 2 && j["colors"][0] == j["colors"][1];
        if (!plain) out.push_back(t);
    }
    return out;
}

std::vector<KnobPoint> antialiasPoints(const SceneSource& s, const char* kind) {
    std::vector<KnobPoint> out;
    const auto targets = patterned(s, kind);
    if (targets.empty()) return out;
    out.push_back(point("point-sampled", 0, setOnAll(targets, "antialias", "false")));
    out.push_back(point("box-filtered", 1, setOnAll(targets, "antialias", "true")));
    return out;
}
std::vector<KnobPoint> stripesAntialiasPoints(const SceneSource& s) {
    return antialiasPoints(s, "stripes");
}
std::vector<KnobPoint> tilesAntialiasPoints(const SceneSource& s) {
    return antialiasPoints(s, "tiles");
}
std::vector<std::string> stripesTruth(const SceneSource& s) {
    return setOnAll(usedMaterials(s, {"stripes"}), "antialias", "true");
}
std::vector<std::string> tilesTruth(const SceneSource& s) {
    return setOnAll(usedMaterials(s, {"tiles"}), "antialias", "true");
}

// Sets rings and segments of every sphere (a "sphere" string becomes an object).
std::vector<KnobPoint> spherePoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto meshes = sphereMeshes(s);
    if (meshes.empty()) return out;
    for (int rings : {8, 16, 32, 64, 128}) {
        std::vector<std::string> o;
        for (const std::string& m : meshes)
            o.push_back(m + "={\"type\": \"sphere\", \"rings\": " + std::to_string(rings) +
                        ", \"segments\": " + std::to_string(2 * rings) + "}");
        out.push_back(point(std::to_string(rings) + " x " + std::to_string(2 * rings), rings, o));
    }
    return out;
}

// Gouraud (per-vertex lighting) against Phong (per-fragment, the truth): every used material
// that may be drawn either way, i.e. without a bump and without a reflection (both need
// per-fragment shading: core/surface_options.h, "gouraud" with either is an error) and without a
// displacement.
std::vector<MaterialTarget> gouraudCapableMaterials(const SceneSource& s) {
    std::vector<MaterialTarget> out;
    for (const MaterialTarget& t : usedMaterials(s, {})) {
        const json& j = *t.json;
        const bool bumped = j.contains("bump") &&
                            !(j["bump"].is_object() && text(j["bump"], "source", "") == "none");
        const bool reflects =
            j.contains("reflectance") && j["reflectance"].is_number() && j["reflectance"] > 0;
        // A displaced surface is left out too: its shading follows the displaced normal.
        if (!bumped && !reflects && !j.contains("displacement")) out.push_back(t);
    }
    return out;
}

std::vector<KnobPoint> shadingPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto targets = gouraudCapableMaterials(s);
    if (targets.empty()) return out;
    out.push_back(point("gouraud", 0, setOnAll(targets, "shading", "gouraud")));
    out.push_back(point("phong", 1, setOnAll(targets, "shading", "phong")));
    return out;
}

std::vector<std::string> shadingTruth(const SceneSource& s) {
    return setOnAll(gouraudCapableMaterials(s), "shading", "phong");
}

// The environment cube's face size, where the scene has an "environment.cube" object and some
// material reflects (only then is the cube built: core/scene.h, sceneReflects).
bool sceneHasReflectingCube(const SceneSource& s) {
    const json& doc = s.document;
    if (!doc.contains("environment") || !doc["environment"].is_object() ||
        !doc["environment"].contains("cube") || !doc["environment"]["cube"].is_object())
        return false;
    for (const MaterialTarget& t : usedMaterials(s, {})) {
        const json& j = *t.json;
        if (j.contains("reflectance") && j["reflectance"].is_number() && j["reflectance"] > 0)
            return true;
    }
    return false;
}

std::vector<KnobPoint> cubeSizePoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    if (!sceneHasReflectingCube(s)) return out;
    for (int size : {32, 64, 128, 256, 512})
        out.push_back(point(std::to_string(size) + "^2 faces", size,
                            {"environment.cube.size=" + std::to_string(size)}));
    return out;
}

// The "displacement" objects the tessellation level acts on: "objects.I.displacement" of every
// object that has one, and "KEY.displacement" of every used material that has one (the lead's
// assets/scenes/displacement.json puts it in the material).
std::vector<std::string> displacementTargets(const SceneSource& s) {
    std::vector<std::string> out;
    const json& doc = s.document;
    if (!doc.contains("objects") || !doc["objects"].is_array()) return out;
    for (size_t i = 0; i < doc["objects"].size(); ++i) {
        const json& o = doc["objects"][i];
        if (o.is_object() && o.contains("displacement") && o["displacement"].is_object())
            out.push_back("objects." + std::to_string(i) + ".displacement");
    }
    for (const MaterialTarget& t : usedMaterials(s, {}))
        if (t.json->contains("displacement") && (*t.json)["displacement"].is_object())
            out.push_back(t.key + ".displacement");
    return out;
}

std::vector<KnobPoint> tessellationPoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto targets = displacementTargets(s);
    if (targets.empty()) return out;
    for (int level : {1, 4, 16, 64}) {
        std::vector<std::string> o;
        for (const std::string& key : targets) o.push_back(key + ".level=" + std::to_string(level));
        out.push_back(point("level " + std::to_string(level), level, o));
    }
    return out;
}

const double kDistances[] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7};

std::string distanceLabel(double d) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "1e%d", int(std::lround(std::log10(d))));
    return buffer;
}

// The noise's point q = scale p + offset at offset (d, 0, 0): rebased (the host reduces the offset
// mod 256 in double, the default) or naive ("rebase": false, the offset in float32).
std::vector<KnobPoint> noiseDistancePoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const auto targets = usedMaterials(s, {"noise"});
    if (targets.empty()) return out;
    for (const char* group : {"rebased", "naive"})
        for (double d : kDistances) {
            std::vector<std::string> o =
                setOnAll(targets, "offset", "[" + numberText(d) + ", 0, 0]");
            append(o, setOnAll(targets, "rebase", group[0] == 'r' ? "true" : "false"));
            KnobPoint p = point(std::string(group) + " " + distanceLabel(d), d, o);
            p.group = group;
            out.push_back(p);
        }
    return out;
}

json vec3At(const json& j, const char* key, const json& fallback) {
    return j.is_object() && j.contains(key) && j[key].is_array() && j[key].size() == 3 ? j[key]
                                                                                       : fallback;
}

// The whole scene (objects, camera, point lights) moved by d along x, so the exact picture is the
// same at every distance: drawn camera-relative (the default) or with the stripes' point through
// float32 world space (the stripes-world-space defect).
std::vector<KnobPoint> stripesDistancePoints(const SceneSource& s) {
    std::vector<KnobPoint> out;
    const json& doc = s.document;
    if (patterned(s, "stripes").empty() || !doc.contains("camera") ||
        !doc["camera"].contains("position"))
        return out;
    const json zero = json::array({0.0, 0.0, 0.0});
    auto moved = [](json v, double d) {
        v[0] = v[0].get<double>() + d;
        return v.dump();
    };
    for (const char* group : {"rebased", "naive"})
        for (double d : kDistances) {
            std::vector<std::string> o;
            o.push_back("camera.position=" + moved(doc["camera"]["position"], d));
            o.push_back("camera.target=" + moved(vec3At(doc["camera"], "target", zero), d));
            for (size_t i = 0; i < doc["objects"].size(); ++i) {
                const json& t = doc["objects"][i].contains("transform")
                                    ? doc["objects"][i]["transform"]
                                    : json::object();
                o.push_back("objects." + std::to_string(i) +
                            ".transform.translate=" + moved(vec3At(t, "translate", zero), d));
            }
            if (doc.contains("lights"))
                for (size_t i = 0; i < doc["lights"].size(); ++i)
                    if (doc["lights"][i].contains("position"))
                        o.push_back("lights." + std::to_string(i) +
                                    ".position=" + moved(doc["lights"][i]["position"], d));
            KnobPoint p = point(std::string(group) + " " + distanceLabel(d), d, o);
            p.group = group;
            if (group[0] == 'n') p.defects.insert("stripes-world-space");
            out.push_back(p);
        }
    return out;
}

}  // namespace

const std::vector<Knob>& allKnobs() {
    static const std::vector<Knob> table = {
        {"spp", "supersampling: 1, 4, 16, 64 samples per pixel (CaptureOptions::samplesPerAxis)",
         Truth::Fixed, sppPoints},
        {"filter", "texture filter: nearest, bilinear, trilinear (image and volume materials)",
         Truth::Fixed, filterPoints, textureTruth},
        {"anisotropy",
         "anisotropic filtering 16x against isotropic trilinear (mipmapped images; measured at "
         "1/8 of the size per axis and without 2x-8x: one frame of filtering.json takes 7 s at "
         "40x22 on lavapipe, which gives the same picture at 2x to 16x)",
         Truth::Fixed, anisotropyPoints, textureTruth, 8},
        {"lod bias", "LOD bias -1 to 1 (mipmapped images)", Truth::Fixed, lodBiasPoints,
         textureTruth},
        {"lookup",
         "the lecture's lookup over texelFetch vs the hardware sampler, level 0 (REPEAT "
         "images)",
         Truth::Fixed, lookupPoints, textureTruth},
        {"octave clamp", "the noise's footprint clamp (\"antialias\") off and on", Truth::Fixed,
         octaveClampPoints, noiseTruth},
        {"octaves", "fractal octaves 1 to 8 (noise family)", Truth::Finest, octavePoints},
        {"weight", "Hermite vs quintic noise weights", Truth::Own, weightPoints},
        {"bake", "per-fragment noise vs baked into a 3D texture of 32^3 to 128^3", Truth::Fixed,
         bakePoints, noiseTruth},
        {"stripes antialias",
         "stripes point-sampled vs box-filtered over the footprint (two-colour stripes)",
         Truth::Fixed, stripesAntialiasPoints, stripesTruth},
        {"tiles antialias", "tiles point-sampled vs box-filtered over the footprint (two colours)",
         Truth::Fixed, tilesAntialiasPoints, tilesTruth},
        {"sphere mesh",
         "sphere rings x segments, 8 x 16 to 128 x 256 (spheres that are not displaced)",
         Truth::Finest, spherePoints},
        {"shading",
         "Gouraud (per-vertex lighting) vs Phong (per-fragment, the truth); materials without "
         "bump, reflection or displacement",
         Truth::Fixed, shadingPoints, shadingTruth},
        {"cube size",
         "environment cube faces of 32^2 to 512^2 texels (reflecting scenes with "
         "environment.cube); truth: the reference's own 512^2 cube",
         Truth::Finest, cubeSizePoints},
        {"tessellation",
         "displacement tessellation level 1, 4, 16, 64 (objects or materials with a "
         "displacement)",
         Truth::Finest, tessellationPoints},
        {"noise distance", "noise offset 1 to 1e7 from the origin, rebased vs naive (float32)",
         Truth::SameSamples, noiseDistancePoints},
        {"stripes distance",
         "the scene moved 1 to 1e7 from the origin, camera-relative vs the stripes' point in "
         "float32 world space (two-colour stripes)",
         Truth::SameSamples, stripesDistancePoints},
    };
    return table;
}

const Knob* findKnob(const std::string& name) {
    for (const Knob& k : allKnobs())
        if (name == k.name) return &k;
    return nullptr;
}

std::vector<std::string> fixedTruthOverrides(const SceneSource& scene) {
    std::vector<std::string> out;
    for (const Knob& k : allKnobs()) {
        if (k.truth != Truth::Fixed || !k.truthOverrides || k.points(scene).empty()) continue;
        for (const std::string& o : k.truthOverrides(scene)) {
            bool seen = false;
            for (const std::string& e : out) seen = seen || e == o;
            if (!seen) out.push_back(o);
        }
    }
    return out;
}

}  // namespace texmap::report
