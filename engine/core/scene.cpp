#include "scene.h"

#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <sstream>

namespace texmap {

namespace {

using nlohmann::json;

// "file:line:column" for a byte offset (nlohmann reports the offset of the failing byte).
std::string locate(const std::string& text, size_t byte) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

Status applyOverride(json& document, const std::string& override, const std::string& file) {
    size_t eq = override.find('=');
    if (eq == std::string::npos || eq == 0)
        return makeError(file + ": --set \"" + override + "\": expected key.path=value");
    std::string key = override.substr(0, eq), text = override.substr(eq + 1);
    std::string pointer;
    std::stringstream parts(key);
    for (std::string part; std::getline(parts, part, '.');) pointer += "/" + part;
    json value = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (value.is_discarded()) value = text;  // a bare word is a string
    try {
        document[json::json_pointer(pointer)] = value;
    } catch (const json::exception& e) {
        return makeError(file + ": --set \"" + override + "\": " + e.what());
    }
    return Ok{};
}

Result<Camera> parseCamera(const JsonReader& r) {
    TEXMAP_TRY(r.allowOnlyKeys({"position", "target", "up", "fov", "near", "far"}));
    Camera c;
    TEXMAP_TRY_ASSIGN(c.position, r.vec3("position"));
    TEXMAP_TRY_ASSIGN(c.target, r.vec3("target", glm::dvec3(0.0)));
    TEXMAP_TRY_ASSIGN(c.up, r.vec3("up", glm::dvec3(0.0, 1.0, 0.0)));
    TEXMAP_TRY_ASSIGN(c.fovYDegrees, r.number("fov", 45.0));
    TEXMAP_TRY_ASSIGN(c.nearPlane, r.number("near", 0.05));
    TEXMAP_TRY_ASSIGN(c.farPlane, r.number("far", 1000.0));
    if (!(c.fovYDegrees > 0.0 && c.fovYDegrees < 180.0))
        return r.errorAt("fov", "vertical field of view must be in (0, 180) degrees");
    if (!(c.nearPlane > 0.0 && c.farPlane > c.nearPlane)) return r.error("need 0 < near < far");
    glm::dvec3 forward = c.target - c.position;
    if (glm::length(forward) < 1e-12) return r.error("position and target coincide");
    if (glm::length(glm::cross(forward, c.up)) < 1e-9 * glm::length(forward) * glm::length(c.up))
        return r.errorAt("up", "is parallel to the viewing direction (or zero)");
    return c;
}

Result<std::shared_ptr<const Mesh>> parseMesh(
    const JsonReader& owner, std::map<std::string, std::shared_ptr<const Mesh>>& cache) {
    if (!owner.has("mesh"))
        return owner.errorAt("mesh", "missing (plane | cube | sphere or an object)");
    JsonReader r = owner.child("mesh");
    std::string type;
    int rings = 32, segments = 64, divisions = 1;
    if (r.json().is_string()) {
        TEXMAP_TRY_ASSIGN(type, owner.choice("mesh", {"plane", "cube", "sphere"}));
    } else {
        TEXMAP_TRY(r.allowOnlyKeys({"type", "rings", "segments", "divisions"}));
        TEXMAP_TRY_ASSIGN(type, r.choice("type", {"plane", "cube", "sphere"}));
        TEXMAP_TRY_ASSIGN(rings, r.integer("rings", rings, 2, 4096));
        TEXMAP_TRY_ASSIGN(segments, r.integer("segments", segments, 3, 8192));
        TEXMAP_TRY_ASSIGN(divisions, r.integer("divisions", divisions, 1, 4096));
    }
    std::string key = type == "sphere"
                          ? "sphere/" + std::to_string(rings) + "/" + std::to_string(segments)
                      : type == "plane" ? "plane/" + std::to_string(divisions)
                                        : type;
    auto& slot = cache[key];
    if (!slot) {
        if (type == "plane") slot = std::make_shared<Mesh>(makePlane(divisions));
        if (type == "cube") slot = std::make_shared<Mesh>(makeCube());
        if (type == "sphere") slot = std::make_shared<Mesh>(makeUvSphere(rings, segments));
    }
    return slot;
}

// model = translate * rotateZ * rotateY * rotateX * scale (rotation angles in degrees).
Result<glm::dmat4> parseTransform(const JsonReader& owner) {
    if (!owner.has("transform")) return glm::dmat4(1.0);
    JsonReader r = owner.child("transform");
    TEXMAP_TRY(r.allowOnlyKeys({"translate", "rotate", "scale"}));
    glm::dvec3 translate, rotate, scale(1.0);
    TEXMAP_TRY_ASSIGN(translate, r.vec3("translate", glm::dvec3(0.0)));
    TEXMAP_TRY_ASSIGN(rotate, r.vec3("rotate", glm::dvec3(0.0)));
    if (r.has("scale") && r.json().at("scale").is_number()) {
        double s;
        TEXMAP_TRY_ASSIGN(s, r.number("scale"));
        scale = glm::dvec3(s);
    } else {
        TEXMAP_TRY_ASSIGN(scale, r.vec3("scale", glm::dvec3(1.0)));
    }
    if (scale.x == 0.0 || scale.y == 0.0 || scale.z == 0.0)
        return r.errorAt("scale", "must not be zero (the transform would not be invertible)");
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
    m = glm::rotate(m, glm::radians(rotate.z), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate.y), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate.x), glm::dvec3(1, 0, 0));
    return glm::scale(m, scale);
}

Result<MaterialDesc> parseMaterial(const JsonReader& r, const std::string& name) {
    TEXMAP_TRY(r.requireObject());
    std::string kindName;
    TEXMAP_TRY_ASSIGN(kindName, r.string("kind"));
    const MaterialKind* kind = findMaterialKind(kindName);
    if (!kind) {
        std::string known;
        for (const MaterialKind* k : allMaterialKinds())
            known += (known.empty() ? "" : " | ") + std::string(k->name());
        return r.errorAt("kind",
                         "unknown material kind \"" + kindName + "\" (known: " + known + ")");
    }
    TEXMAP_TRY_ASSIGN(MaterialDesc m, kind->parse(r));
    m.kind = kindName;
    m.name = name;
    return m;
}

Result<Light> parseLight(const JsonReader& r) {
    TEXMAP_TRY(r.allowOnlyKeys({"type", "direction", "position", "color", "intensity"}));
    Light light;
    std::string type;
    TEXMAP_TRY_ASSIGN(type, r.choice("type", {"directional", "point"}));
    glm::dvec3 color;
    double intensity;
    TEXMAP_TRY_ASSIGN(color, r.color("color", glm::dvec3(1.0)));
    TEXMAP_TRY_ASSIGN(intensity, r.number("intensity", 1.0));
    if (intensity < 0.0) return r.errorAt("intensity", "must be >= 0");
    light.radiance = color * intensity;
    if (type == "directional") {
        light.kind = LightKind::Directional;
        TEXMAP_TRY_ASSIGN(light.vector, r.vec3("direction"));
        if (glm::length(light.vector) < 1e-12) return r.errorAt("direction", "must not be zero");
        light.vector = glm::normalize(light.vector);
        if (r.has("position")) return r.errorAt("position", "a directional light has no position");
    } else {
        light.kind = LightKind::Point;
        TEXMAP_TRY_ASSIGN(light.vector, r.vec3("position"));
        if (r.has("direction")) return r.errorAt("direction", "a point light has no direction");
    }
    return light;
}

}  // namespace

Result<Scene> parseScene(const std::string& text, const std::string& path,
                         const std::vector<std::string>& overrides) {
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        // Drop nlohmann's "[json.exception.parse_error.101] parse error at line L, column C: ".
        size_t colon = what.find(": ");
        std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
        return makeError(path + ":" + locate(text, e.byte == 0 ? 0 : e.byte - 1) +
                         ": invalid JSON: " + detail);
    }
    for (const std::string& o : overrides) TEXMAP_TRY(applyOverride(document, o, path));

    JsonReader root(document, path, "");
    TEXMAP_TRY(root.allowOnlyKeys(
        {"camera", "materials", "objects", "lights", "ambient", "environment", "noise"}));
    Scene scene;
    scene.path = path;
    scene.name = std::filesystem::path(path).stem().string();
    const std::filesystem::path base = std::filesystem::path(path).parent_path();

    if (!root.has("camera")) return root.errorAt("camera", "missing");
    TEXMAP_TRY_ASSIGN(scene.camera, parseCamera(root.child("camera")));

    std::map<std::string, size_t> namedMaterials;
    if (root.has("materials")) {
        JsonReader materials = root.child("materials");
        TEXMAP_TRY(materials.requireObject());
        for (const auto& item : materials.json().items()) {
            TEXMAP_TRY_ASSIGN(MaterialDesc m,
                              parseMaterial(materials.child(item.key().c_str()), item.key()));
            namedMaterials[item.key()] = scene.materials.size();
            scene.materials.push_back(std::move(m));
        }
    }

    if (!root.has("objects")) return root.errorAt("objects", "missing (an array of objects)");
    JsonReader objects = root.child("objects");
    TEXMAP_TRY(objects.requireArray());
    std::map<std::string, std::shared_ptr<const Mesh>> meshes;
    for (size_t i = 0; i < objects.size(); ++i) {
        JsonReader o = objects.element(i);
        TEXMAP_TRY(o.allowOnlyKeys({"name", "mesh", "transform", "material"}));
        SceneObject object;
        TEXMAP_TRY_ASSIGN(object.name, o.string("name", "object" + std::to_string(i)));
        TEXMAP_TRY_ASSIGN(object.mesh, parseMesh(o, meshes));
        TEXMAP_TRY_ASSIGN(object.model, parseTransform(o));
        if (!o.has("material")) return o.errorAt("material", "missing (a material name or object)");
        const json& m = o.json().at("material");
        if (m.is_string()) {
            auto found = namedMaterials.find(m.get<std::string>());
            if (found == namedMaterials.end())
                return o.errorAt("material", "no material named \"" + m.get<std::string>() +
                                                 "\" in \"materials\"");
            object.material = found->second;
        } else {
            TEXMAP_TRY_ASSIGN(MaterialDesc desc,
                              parseMaterial(o.child("material"), o.path() + ".material"));
            object.material = scene.materials.size();
            scene.materials.push_back(std::move(desc));
        }
        scene.objects.push_back(std::move(object));
    }

    if (root.has("lights")) {
        JsonReader lights = root.child("lights");
        TEXMAP_TRY(lights.requireArray());
        if (lights.size() > gpu::kMaxLights)
            return lights.error("at most " + std::to_string(gpu::kMaxLights) + " lights, got " +
                                std::to_string(lights.size()));
        for (size_t i = 0; i < lights.size(); ++i) {
            TEXMAP_TRY_ASSIGN(Light light, parseLight(lights.element(i)));
            scene.lights.push_back(light);
        }
    }
    TEXMAP_TRY_ASSIGN(scene.ambient, root.color("ambient", glm::dvec3(0.0)));
    if (root.has("noise")) {
        JsonReader noise = root.child("noise");
        TEXMAP_TRY(noise.allowOnlyKeys({"seed"}));
        int seed;
        TEXMAP_TRY_ASSIGN(seed, noise.integer("seed", 0, 0, 1 << 30));
        scene.noiseSeed = uint64_t(seed);
    }

    if (root.has("environment")) {
        JsonReader env = root.child("environment");
        TEXMAP_TRY(env.allowOnlyKeys({"color", "image", "intensity"}));
        TEXMAP_TRY_ASSIGN(scene.environment.color, env.color("color", glm::dvec3(0.0)));
        TEXMAP_TRY_ASSIGN(scene.environment.intensity, env.number("intensity", 1.0));
        std::string image;
        TEXMAP_TRY_ASSIGN(image, env.string("image", ""));
        if (!image.empty()) {
            std::filesystem::path p(image);
            if (p.is_relative()) p = base / p;
            if (!std::filesystem::is_regular_file(p))
                return env.errorAt("image", "file not found: " + p.string());
            scene.environment.image = p.string();
        }
    }
    return scene;
}

Result<Scene> loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return makeError(
            path + ": cannot open scene file: " +
            (std::filesystem::exists(path) ? "permission denied or not a file" : "no such file"));
    std::stringstream text;
    text << in.rdbuf();
    return parseScene(text.str(), path, overrides);
}

SceneFeatures deriveFeatures(const Scene& scene) {
    SceneFeatures features;
    std::vector<bool> used(scene.materials.size(), false);
    for (const SceneObject& o : scene.objects) used[o.material] = true;
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        if (!used[i]) continue;  // a material no object uses costs nothing
        const MaterialDesc& m = scene.materials[i];
        const MaterialKind* kind = findMaterialKind(m.kind);
        features.surfaceVariants[m.kind].insert(kind->variant(m));
        kind->addFeatures(m, features);
    }
    features.environmentImage = !scene.environment.image.empty();
    return features;
}

}  // namespace texmap
