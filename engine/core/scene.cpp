#include "scene.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>
#include <map>
#include <new>
#include <optional>

#include "file_access.h"
#include "scene_meshes.h"

namespace texmap {

namespace {

using nlohmann::json;

// Whether `part` of a --set key is an array index: decimal digits, no leading zero.
bool isIndex(const std::string& part) {
    if (part.empty() || part.size() > 18 || (part.size() > 1 && part[0] == '0')) return false;
    for (char c : part)
        if (c < '0' || c > '9') return false;
    return true;
}

// Applies "key.path=value". The value is JSON where it parses (a bare word that does not is a
// string); the dotted key walks the document from the root, creating missing object keys (a
// missing value followed by an index becomes an array). An index may be at most the array's size
// (the size, or "-", appends), so a typo cannot allocate a huge array of nulls.
Status applyOverride(json& document, const std::string& override, const std::string& file) {
    const std::string where = file + ": --set \"" + override + "\": ";
    // "file: --set "KEY=VALUE": key.path: message"
    auto fail = [&](const std::string& path, const std::string& message) {
        return makeError(where + (path.empty() ? std::string("(top level)") : path) + ": " +
                         message);
    };
    const size_t eq = override.find('=');
    if (eq == std::string::npos || eq == 0) return makeError(where + "expected key.path=value");
    const std::string key = override.substr(0, eq), text = override.substr(eq + 1);

    std::vector<std::string> parts;
    for (size_t begin = 0;;) {
        const size_t dot = key.find('.', begin);
        parts.push_back(key.substr(begin, dot == std::string::npos ? dot : dot - begin));
        if (dot == std::string::npos) break;
        begin = dot + 1;
    }
    json* at = &document;
    std::string path;
    for (const std::string& part : parts) {
        if (part.empty()) return makeError(where + "empty key in \"" + key + "\"");
        if (at->is_null()) *at = isIndex(part) ? json::array() : json::object();
        if (at->is_object()) {
            path = jsonKeyPath(path, part);
            at = &(*at)[part];
        } else if (at->is_array()) {
            if (part != "-" && !isIndex(part))
                return fail(path, "is an array; \"" + part + "\" is not an index");
            const size_t index = part == "-" ? at->size() : size_t(std::stoull(part));
            if (index > at->size())
                return fail(jsonIndexPath(path, index),
                            "index out of range (the array has " + std::to_string(at->size()) +
                                " elements; index " + std::to_string(at->size()) +
                                " or \"-\" appends one)");
            if (index == at->size()) at->push_back(nullptr);
            path = jsonIndexPath(path, index);
            at = &(*at)[index];
        } else {
            const std::string type = at->type_name();
            return fail(path, (type[0] == 'a' || type[0] == 'o' ? "is an " : "is a ") + type +
                                  ", so it has no key \"" + part + "\"");
        }
    }

    json value;
    JsonParseFailure failure;
    if (!parseJsonText(text, value, failure, path)) {
        // A number out of range (or a duplicate key) is an error, not a bare word.
        if (!failure.syntax) return fail(failure.path, failure.message);
        value = text;
    }
    *at = std::move(value);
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
    if (!(c.fovYDegrees > 0.0 && c.fovYDegrees < 180.0))
        return r.errorAt("fov", "vertical field of view must be in (0, 180) degrees");
    if (!(c.nearPlane > 0.0)) return r.errorAt("near", "need 0 < near < far");
    // Without "far" the far plane is at infinity (Camera::farPlane's default).
    if (r.has("far")) {
        TEXMAP_TRY_ASSIGN(c.farPlane, r.number("far"));
        if (!(c.farPlane > c.nearPlane))
            return r.errorAt("far", "need 0 < near < far (leave far out for no far plane)");
    }
    glm::dvec3 forward = c.target - c.position;
    if (glm::length(forward) < 1e-12) return r.error("position and target coincide");
    if (glm::length(glm::cross(forward, c.up)) < 1e-9 * glm::length(forward) * glm::length(c.up))
        return r.errorAt("up", "is parallel to the viewing direction (or zero)");
    return c;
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

// Why a matrix the GPU gets as float32 is unusable there, or "": an entry beyond float32's
// range, or a linear part that is singular after rounding to float32 with denormals flushed to
// zero (GPUs may flush them) or whose inverse (the normal matrix) is beyond float32's range.
std::string float32MatrixProblem(const glm::dmat4& m) {
    glm::dmat3 linear;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            // (Checked before the conversion: a double beyond float's range does not convert.)
            if (!(std::abs(m[c][r]) <= double(FLT_MAX))) return "is not finite in float32";
            const float f = float(m[c][r]);
            if (c < 3 && r < 3) linear[c][r] = std::fpclassify(f) == FP_SUBNORMAL ? 0.0 : f;
        }
    const double det = glm::determinant(linear);
    if (!(det != 0.0) || !std::isfinite(det)) return "is not invertible in float32";
    const glm::dmat3 inverse = glm::inverse(linear);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!(std::abs(inverse[c][r]) <= double(FLT_MAX)))
                return "is not invertible in float32 (its inverse is out of float32's range)";
    return "";
}

// The GPU draws with float32 copies of view * model (camera-relative drawing, README "How it is
// built") and of its inverse transpose; the reference uses model and its inverse.
Status checkTransform(const JsonReader& object, const glm::dmat4& model, const Camera& camera) {
    if (std::string problem = float32MatrixProblem(model); !problem.empty())
        return object.errorAt("transform", "the model matrix " + problem);
    const glm::dmat4 view = glm::lookAt(camera.position, camera.target, camera.up);
    if (std::string problem = float32MatrixProblem(view * model); !problem.empty())
        return object.errorAt("transform", "the camera-relative matrix (view * model) " + problem +
                                               ": the object is too far from the camera");
    return Ok{};
}

// "environment.cube": {"size": N, "source": "panorama" | "surroundings", "center": [x, y, z] or
// an object's name}.
Result<EnvironmentCube> parseEnvironmentCube(const JsonReader& r) {
    TEXMAP_TRY(r.requireObject());
    TEXMAP_TRY(r.allowOnlyKeys({"size", "source", "center"}));
    EnvironmentCube cube;
    TEXMAP_TRY_ASSIGN(cube.size, r.integer("size", cube.size, 1, 4096));
    if ((cube.size & (cube.size - 1)) != 0)
        return r.errorAt("size", "must be a power of two (each mip level halves the face)");
    TEXMAP_TRY_ASSIGN(std::string source,
                      r.choice("source", {"panorama", "surroundings"}, "panorama"));
    cube.source = source == "surroundings" ? CubeSource::Surroundings : CubeSource::Panorama;
    if (r.has("center")) {
        if (cube.source != CubeSource::Surroundings)
            return r.errorAt("center", "only for \"source\": \"surroundings\"");
        if (r.child("center").json().is_string()) {
            TEXMAP_TRY_ASSIGN(cube.centerObject, r.string("center"));
        } else {
            TEXMAP_TRY_ASSIGN(cube.center, r.vec3("center"));
        }
    }
    return cube;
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
    // The options every kind has are read here; the kind sees the object without them.
    TEXMAP_TRY_ASSIGN(SurfaceOptions surface, parseSurfaceOptions(r));
    const json rest = withoutSurfaceKeys(r.json());
    TEXMAP_TRY_ASSIGN(MaterialDesc m, kind->parse(JsonReader(rest, r.file(), r.path())));
    m.kind = kindName;
    m.name = name;
    m.surface = std::move(surface);
    return m;
}

// The scene material an object names ("material": a name in "materials", or an inline object),
// or none: every part of a glTF mesh then takes its own material from the model ("material" left
// out, or "model").
Result<std::optional<size_t>> parseObjectMaterial(const JsonReader& o, const ObjectMeshes& meshes,
                                                  const std::map<std::string, size_t>& named,
                                                  Scene& scene) {
    const bool gltf = meshes.model != nullptr;
    if (!o.has("material")) {
        if (gltf) return std::optional<size_t>{};
        return o.errorAt("material", "missing (a material name or object)");
    }
    const json& m = o.json().at("material");
    if (m.is_string()) {
        const std::string name = m.get<std::string>();
        if (gltf && name == "model") return std::optional<size_t>{};
        auto found = named.find(name);
        if (found == named.end())
            return o.errorAt("material",
                             "no material named \"" + name + "\" in \"materials\"" +
                                 (name == "model" ? " (\"model\" means a glTF mesh's own "
                                                    "materials, and this mesh is not a glTF model)"
                                                  : ""));
        return std::optional<size_t>(found->second);
    }
    TEXMAP_TRY_ASSIGN(MaterialDesc desc,
                      parseMaterial(o.child("material"), o.path() + ".material"));
    scene.materials.push_back(std::move(desc));
    return std::optional<size_t>(scene.materials.size() - 1);
}

// One entry of "objects": a SceneObject per part of its mesh (one, or a glTF model's drawn
// primitives), placed by the object's transform times the part's (the glTF node's).
Status parseObject(const JsonReader& o, size_t index, SceneMeshes& meshes,
                   const std::map<std::string, size_t>& named, Scene& scene) {
    TEXMAP_TRY(o.allowOnlyKeys({"name", "mesh", "transform", "material"}));
    std::string name;
    TEXMAP_TRY_ASSIGN(name, o.string("name", "object" + std::to_string(index)));
    TEXMAP_TRY_ASSIGN(ObjectMeshes parts, meshes.parse(o));
    TEXMAP_TRY_ASSIGN(glm::dmat4 model, parseTransform(o));
    TEXMAP_TRY_ASSIGN(std::optional<size_t> material, parseObjectMaterial(o, parts, named, scene));
    for (const MeshPart& part : parts.parts) {
        SceneObject object;
        object.name = part.name.empty() ? name : name + " " + part.name;
        object.mesh = part.mesh;
        object.model = model * part.local;
        if (Status checked = checkTransform(o, object.model, scene.camera); !checked)
            return part.name.empty() ? checked.error()
                                     : makeError(checked.error().message + " (" + part.name +
                                                 ", placed by its glTF node)");
        object.material =
            material ? *material
                     : meshes.modelMaterial(scene, *parts.model, size_t(part.modelMaterial));
        scene.objects.push_back(std::move(object));
    }
    return Ok{};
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
    if (!(std::max({light.radiance.x, light.radiance.y, light.radiance.z}) <= double(FLT_MAX)))
        return r.errorAt("intensity", "color * intensity is out of range for float32");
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

Result<Scene> parseSceneText(const std::string& text, const std::string& path,
                             const std::vector<std::string>& overrides) {
    TEXMAP_TRY_ASSIGN(json document, parseJson(text, path));
    for (const std::string& o : overrides) TEXMAP_TRY(applyOverride(document, o, path));

    JsonReader root(document, path, "");
    TEXMAP_TRY(root.allowOnlyKeys(
        {"camera", "materials", "objects", "lights", "ambient", "environment", "noise"}));
    Scene scene;
    scene.path = path;
    scene.name = std::filesystem::path(path).stem().string();
    const std::filesystem::path base = std::filesystem::path(path).parent_path();

    // Meshes and the glTF models they come from (engine/core/scene_meshes.h); a camera may come
    // from a model too.
    SceneMeshes meshes;
    if (!root.has("camera")) return root.errorAt("camera", "missing");
    if (root.child("camera").has("gltf")) {
        TEXMAP_TRY_ASSIGN(scene.camera, meshes.camera(root.child("camera")));
    } else {
        TEXMAP_TRY_ASSIGN(scene.camera, parseCamera(root.child("camera")));
    }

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
    for (size_t i = 0; i < objects.size(); ++i)
        TEXMAP_TRY(parseObject(objects.element(i), i, meshes, namedMaterials, scene));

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
        TEXMAP_TRY(env.allowOnlyKeys({"color", "image", "intensity", "cube"}));
        TEXMAP_TRY_ASSIGN(scene.environment.color, env.color("color", glm::dvec3(0.0)));
        TEXMAP_TRY_ASSIGN(scene.environment.intensity, env.number("intensity", 1.0));
        const glm::dvec3 background =
            scene.environment.color * std::abs(scene.environment.intensity);
        if (!(std::max({background.x, background.y, background.z}) <= double(FLT_MAX)))
            return env.errorAt("intensity", "color * intensity is out of range for float32");
        std::string image;
        TEXMAP_TRY_ASSIGN(image, env.string("image", ""));
        if (!image.empty()) {
            std::filesystem::path p(image);
            if (p.is_relative()) p = base / p;
            if (auto why = unreadableFileReason(p))
                return env.errorAt("image", *why + ": " + p.string());
            scene.environment.image = p.string();
        }
        if (env.has("cube")) {
            TEXMAP_TRY_ASSIGN(scene.environment.cube, parseEnvironmentCube(env.child("cube")));
        }
    }
    if (sceneReflects(scene)) {
        if (scene.environment.cube.source == CubeSource::Panorama &&
            scene.environment.image.empty())
            return root.error(
                "a material reflects (reflectance > 0): the environment cube is made from "
                "environment.image, which the scene does not have");
    }
    scene.notes = meshes.notes();
    return scene;
}

}  // namespace

bool sceneReflects(const Scene& scene) {
    for (const SceneObject& o : scene.objects)
        if (scene.materials[o.material].surface.reflectance > 0.0) return true;
    return false;
}

Result<Scene> parseScene(const std::string& text, const std::string& path,
                         const std::vector<std::string>& overrides) {
    // Every failure the loader knows is a Result; this is the net under code it calls (material
    // kinds, the standard library, nlohmann), so that a scene can never abort the program. The
    // fuzz build (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, the usual libFuzzer convention) lets
    // the exception through, so that it counts as a crash; the replay tests look for the message.
    try {
        return parseSceneText(text, path, overrides);
    } catch (const std::bad_alloc&) {
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
        throw;
#endif
        return makeError(path + ": out of memory while reading the scene");
    } catch (const std::exception& e) {
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
        throw;
#endif
        return makeError(path + ": internal error while reading the scene: " + e.what());
    } catch (...) {
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
        throw;
#endif
        return makeError(path + ": internal error while reading the scene");
    }
}

Result<Scene> loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    if (auto why = unreadableFileReason(path))
        return makeError(path + ": cannot open scene file: " + *why);
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(path + ": cannot open scene file: is not readable");
    std::string text;
    try {
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::bad_alloc&) {
        return makeError(path + ": cannot read scene file: out of memory (is it a scene?)");
    }
    if (in.bad()) return makeError(path + ": cannot read scene file: read error");
    return parseScene(text, path, overrides);
}

}  // namespace texmap
