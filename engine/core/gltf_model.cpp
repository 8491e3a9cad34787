#include "gltf_model.h"

// Debian's libtinygltf is a shared library built with TINYGLTF_IMPLEMENTATION, stb_image and
// nlohmann JSON; only the declarations are included here.
#include <tiny_gltf.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>

#include "file_access.h"
#include "json_reader.h"

namespace texmap {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian and are read with memcpy");

// glTF 2.0 enumerations (§5, Properties Reference).
constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123,
              kUnsignedInt = 5125, kFloat = 5126;
constexpr int kNearest = 9728, kLinear = 9729, kNearestMipmapNearest = 9984,
              kLinearMipmapNearest = 9985, kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071, kMirroredRepeat = 33648, kRepeat = 10497;
constexpr int kModeTriangles = 4, kModeTriangleStrip = 5, kModeTriangleFan = 6;

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;     // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;      // "BIN\0"
constexpr uint64_t kMaxFileBytes = 1ull << 31;  // TinyGLTF 2.7 takes lengths as unsigned int

const char* kSupportedExtensions[] = {"KHR_texture_transform", "KHR_mesh_quantization"};

const char* componentTypeName(int t) {
    switch (t) {
        case kByte:
            return "BYTE";
        case kUnsignedByte:
            return "UNSIGNED_BYTE";
        case kShort:
            return "SHORT";
        case kUnsignedShort:
            return "UNSIGNED_SHORT";
        case kUnsignedInt:
            return "UNSIGNED_INT";
        case kFloat:
            return "FLOAT";
    }
    return "unknown";
}

size_t componentSize(int t) {
    switch (t) {
        case kByte:
        case kUnsignedByte:
            return 1;
        case kShort:
        case kUnsignedShort:
            return 2;
        case kUnsignedInt:
        case kFloat:
            return 4;
    }
    return 0;
}

const char* modeName(int mode) {
    static const char* names[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                  "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    return mode >= 0 && mode < 7 ? names[mode] : "unknown";
}

const char* accessorTypeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
    }
    return "unknown";
}

std::string idx(const char* array, size_t i) {
    return jsonIndexPath(array, i);
}

std::string num(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

// TinyGLTF's messages can quote a whole data: URI; keep errors readable.
std::string clip(std::string s, size_t limit = 400) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (char& c : s)
        if (c == '\n') c = ';';
    if (s.size() > limit) s = s.substr(0, limit) + "...";
    return s;
}

uint32_t readU32(const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// ---------------------------------------------------------------------------------------------
// GLB container (glTF 2.0 §4.4): a 12-byte header, a JSON chunk, an optional BIN chunk, then
// chunks of unknown types, which a client must ignore.

struct GlbLayout {
    size_t length = 0;     // bytes handed to TinyGLTF
    bool patched = false;  // the length field must be rewritten to `length`
    size_t jsonOffset = 20, jsonLength = 0;
};

Result<GlbLayout> checkGlb(std::span<const uint8_t> bytes, const std::string& file,
                           std::vector<std::string>& notes) {
    auto fail = [&](const std::string& m) { return makeError(file + ": GLB: " + m); };
    if (bytes.size() < 12)
        return fail("too short for the 12-byte header (" + std::to_string(bytes.size()) +
                    " bytes)");
    const uint32_t version = readU32(bytes.data() + 4), length = readU32(bytes.data() + 8);
    if (version != 2)
        return fail("container version " + std::to_string(version) +
                    " is not supported (glTF 2.0 uses version 2)");
    if (length > bytes.size())
        return fail("the header gives a length of " + std::to_string(length) +
                    " bytes but the file has " + std::to_string(bytes.size()));
    if (length < 20) return fail("no room for the JSON chunk header");
    const uint32_t jsonLength = readU32(bytes.data() + 12), jsonType = readU32(bytes.data() + 16);
    if (jsonType != kChunkJson) return fail("the first chunk is not JSON");
    if (jsonLength == 0) return fail("the JSON chunk is empty");
    if (uint64_t(20) + jsonLength > length)
        return fail("the JSON chunk (" + std::to_string(jsonLength) +
                    " bytes) runs past the end of the file (" + std::to_string(length) + " bytes)");
    // §4.4: chunks start and end on 4-byte boundaries. TinyGLTF reads on regardless.
    if (jsonLength % 4 != 0) notes.push_back("GLB: the JSON chunk is not padded to 4 bytes");
    GlbLayout layout;
    layout.length = length;
    layout.jsonLength = jsonLength;
    const uint64_t binHeader = uint64_t(20) + jsonLength;
    if (binHeader < length) {
        if (binHeader + 8 > length)
            return fail("a chunk header is cut off at byte " + std::to_string(binHeader));
        const uint32_t binLength = readU32(bytes.data() + binHeader);
        const uint32_t binType = readU32(bytes.data() + binHeader + 4);
        if (binType == kChunkBin) {
            // TinyGLTF 2.7 compares chunk length + JSON end with the file length and forgets
            // the 8-byte chunk header, so this is checked here.
            if (binHeader + 8 + uint64_t(binLength) > length)
                return fail("the BIN chunk (" + std::to_string(binLength) +
                            " bytes) runs past the end of the file (" + std::to_string(length) +
                            " bytes)");
            if (binLength % 4 != 0)
                return fail("the BIN chunk length " + std::to_string(binLength) +
                            " is not a multiple of 4 (glTF 2.0 §4.4)");
            if (binLength == 0) {
                // TinyGLTF refuses an empty BIN chunk; it carries nothing, so drop it.
                layout.length = size_t(binHeader);
                layout.patched = true;
            }
        } else {
            // Not a BIN chunk: ignore it and everything after it, as the spec asks; TinyGLTF
            // would refuse it.
            notes.push_back("GLB: chunk of unknown type after the JSON chunk ignored");
            layout.length = size_t(binHeader);
            layout.patched = true;
        }
    }
    return layout;
}

// ---------------------------------------------------------------------------------------------
// Schema check of the JSON document. TinyGLTF ignores properties of the wrong type and stores
// many indices unchecked; every property the loader uses is checked here, with its key path.

class SchemaCheck {
  public:
    SchemaCheck(const json& root, const std::string& file, bool glb, const GltfLoadOptions& options)
        : root_(root), file_(file), glb_(glb), options_(options) {}

    Status run();

  private:
    Error fail(const std::string& path, const std::string& message) const {
        return makeError(jsonError(file_, path, message));
    }
    static const json* find(const json& obj, const char* key) {
        auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }
    size_t count(const char* array) const {
        const json* a = find(root_, array);
        return a && a->is_array() ? a->size() : 0;
    }
    Status topArray(const char* key);
    Status object(const json& v, const std::string& path) const;
    Result<std::optional<int64_t>> integer(const json& obj, const char* key,
                                           const std::string& path, bool required, int64_t min,
                                           int64_t max) const;
    Status index(const json& obj, const char* key, const std::string& path, const char* array,
                 bool required) const;
    Status indexValue(const json& v, const std::string& path, const char* array) const;
    Status number(const json& obj, const char* key, const std::string& path, bool required,
                  double min, double max, bool minExclusive = false) const;
    Status numbers(const json& obj, const char* key, const std::string& path, size_t n, double min,
                   double max) const;
    Status string(const json& obj, const char* key, const std::string& path, bool required) const;
    Status boolean(const json& obj, const char* key, const std::string& path) const;
    Status oneOf(const json& obj, const char* key, const std::string& path,
                 std::initializer_list<int64_t> values) const;
    Status textureInfo(const json& obj, const char* key, const std::string& path,
                       bool normal) const;
    Status accessorRefs(const json& obj, const std::string& path) const;
    Status attributeSets(const json& attributes, const std::string& path) const;

    Status asset();
    Status extensions();
    Status scenes();
    Status nodes();
    Status meshes();
    Status accessors();
    Status bufferViews();
    Status buffers();
    Status materials();
    Status textures();
    Status images();
    Status samplers();
    Status cameras();

    const json& root_;
    const std::string& file_;
    bool glb_;
    const GltfLoadOptions& options_;
};

Status SchemaCheck::object(const json& v, const std::string& path) const {
    if (!v.is_object()) return fail(path, std::string("expected an object, got ") + v.type_name());
    return Ok{};
}

Status SchemaCheck::topArray(const char* key) {
    const json* a = find(root_, key);
    if (!a) return Ok{};
    if (!a->is_array()) return fail(key, std::string("expected an array, got ") + a->type_name());
    for (size_t i = 0; i < a->size(); ++i) TEXMAP_TRY(object((*a)[i], idx(key, i)));
    return Ok{};
}

Result<std::optional<int64_t>> SchemaCheck::integer(const json& obj, const char* key,
                                                    const std::string& path, bool required,
                                                    int64_t min, int64_t max) const {
    const std::string at = jsonKeyPath(path, key);
    const json* v = find(obj, key);
    if (!v) {
        if (required) return fail(at, "required");
        return std::optional<int64_t>{};
    }
    // JSON integers only: TinyGLTF reads "2.0" as absent.
    if (!v->is_number_integer())
        return fail(at, std::string("must be an integer, got ") +
                            (v->is_number() ? v->dump() : v->type_name()));
    if (v->is_number_unsigned()) {
        const uint64_t u = v->get<uint64_t>();
        if (u > uint64_t(max))
            return fail(
                at, "must be at most " + std::to_string(max) + " (got " + std::to_string(u) + ")");
        if (int64_t(u) < min)
            return fail(
                at, "must be at least " + std::to_string(min) + " (got " + std::to_string(u) + ")");
        return std::optional<int64_t>(int64_t(u));
    }
    const int64_t s = v->get<int64_t>();
    if (s < min || s > max)
        return fail(at, "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                            "] (got " + std::to_string(s) + ")");
    return std::optional<int64_t>(s);
}

Status SchemaCheck::indexValue(const json& v, const std::string& path, const char* array) const {
    const size_t n = count(array);
    if (!v.is_number_integer())
        return fail(path, std::string("must be an index into ") + array + ", got " +
                              (v.is_number() ? v.dump() : v.type_name()));
    const bool negative = !v.is_number_unsigned() && v.get<int64_t>() < 0;
    if (negative || v.get<uint64_t>() >= n)
        return fail(path, v.dump() + " is not a valid index (the file has " + std::to_string(n) +
                              " " + array + ")");
    return Ok{};
}

Status SchemaCheck::index(const json& obj, const char* key, const std::string& path,
                          const char* array, bool required) const {
    const json* v = find(obj, key);
    if (!v) {
        if (required) return fail(jsonKeyPath(path, key), "required");
        return Ok{};
    }
    return indexValue(*v, jsonKeyPath(path, key), array);
}

Status SchemaCheck::number(const json& obj, const char* key, const std::string& path, bool required,
                           double min, double max, bool minExclusive) const {
    const std::string at = jsonKeyPath(path, key);
    const json* v = find(obj, key);
    if (!v) {
        if (required) return fail(at, "required");
        return Ok{};
    }
    if (!v->is_number()) return fail(at, std::string("must be a number, got ") + v->type_name());
    const double d = v->get<double>();
    if (d > max || d < min || (minExclusive && d == min))
        return fail(at, "must be " + std::string(minExclusive ? "> " : ">= ") + num(min) +
                            (max < std::numeric_limits<double>::max() ? " and <= " + num(max)
                                                                      : std::string()) +
                            " (got " + num(d) + ")");
    return Ok{};
}

Status SchemaCheck::numbers(const json& obj, const char* key, const std::string& path, size_t n,
                            double min, double max) const {
    const std::string at = jsonKeyPath(path, key);
    const json* v = find(obj, key);
    if (!v) return Ok{};
    if (!v->is_array() || v->size() != n)
        return fail(at, "must be an array of " + std::to_string(n) + " numbers");
    for (size_t i = 0; i < n; ++i) {
        const json& e = (*v)[i];
        if (!e.is_number())
            return fail(jsonIndexPath(at, i),
                        std::string("must be a number, got ") + e.type_name());
        const double d = e.get<double>();
        if (d < min || d > max)
            return fail(jsonIndexPath(at, i),
                        "must be in [" + num(min) + ", " + num(max) + "] (got " + num(d) + ")");
    }
    return Ok{};
}

Status SchemaCheck::string(const json& obj, const char* key, const std::string& path,
                           bool required) const {
    const json* v = find(obj, key);
    if (!v) {
        if (required) return fail(jsonKeyPath(path, key), "required");
        return Ok{};
    }
    if (!v->is_string())
        return fail(jsonKeyPath(path, key), std::string("must be a string, got ") + v->type_name());
    return Ok{};
}

Status SchemaCheck::boolean(const json& obj, const char* key, const std::string& path) const {
    const json* v = find(obj, key);
    if (v && !v->is_boolean())
        return fail(jsonKeyPath(path, key),
                    std::string("must be true or false, got ") + v->type_name());
    return Ok{};
}

Status SchemaCheck::oneOf(const json& obj, const char* key, const std::string& path,
                          std::initializer_list<int64_t> values) const {
    TEXMAP_TRY_ASSIGN(auto v, integer(obj, key, path, false, std::numeric_limits<int64_t>::min(),
                                      std::numeric_limits<int64_t>::max()));
    if (!v) return Ok{};
    if (std::find(values.begin(), values.end(), *v) == values.end()) {
        std::string list;
        for (int64_t x : values) list += (list.empty() ? "" : ", ") + std::to_string(x);
        return fail(jsonKeyPath(path, key),
                    std::to_string(*v) + " is not one of the allowed values (" + list + ")");
    }
    return Ok{};
}

Status SchemaCheck::asset() {
    const json* a = find(root_, "asset");
    if (!a) return fail("asset", "required (glTF 2.0 §3.2)");
    TEXMAP_TRY(object(*a, "asset"));
    TEXMAP_TRY(string(*a, "version", "asset", true));
    // "<major>.<minor>"; only major version 2 is this format (§3.2).
    auto major = [](const std::string& v) -> int {
        const size_t dot = v.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == v.size()) return -1;
        for (size_t i = 0; i < v.size(); ++i)
            if (i != dot && (v[i] < '0' || v[i] > '9')) return -1;
        return std::atoi(v.substr(0, dot).c_str());
    };
    const std::string version = (*a)["version"].get<std::string>();
    if (major(version) != 2)
        return fail("asset.version", "\"" + version + "\" is not a glTF 2.x version");
    if (const json* mv = find(*a, "minVersion")) {
        if (!mv->is_string() || major(mv->get<std::string>()) != 2 ||
            mv->get<std::string>() != "2.0")
            return fail("asset.minVersion", mv->dump() + ": this loader reads glTF 2.0");
    }
    return Ok{};
}

Status SchemaCheck::extensions() {
    std::set<std::string> used;
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
        const json* list = find(root_, key);
        if (!list) continue;
        if (!list->is_array()) return fail(key, "must be an array of strings");
        for (size_t i = 0; i < list->size(); ++i) {
            const json& e = (*list)[i];
            if (!e.is_string()) return fail(jsonIndexPath(key, i), "must be a string");
            const std::string name = e.get<std::string>();
            if (std::string(key) == "extensionsUsed") {
                used.insert(name);
                continue;
            }
            const bool supported =
                std::any_of(std::begin(kSupportedExtensions), std::end(kSupportedExtensions),
                            [&](const char* s) { return name == s; });
            if (!supported)
                return fail(jsonIndexPath(key, i),
                            "the file requires extension " + name +
                                ", which this loader does not support (supported: "
                                "KHR_texture_transform, KHR_mesh_quantization)");
            if (!used.count(name))
                return fail(jsonIndexPath(key, i),
                            name + " is required but not listed in extensionsUsed");
        }
    }
    return Ok{};
}

Status SchemaCheck::scenes() {
    TEXMAP_TRY(topArray("scenes"));
    TEXMAP_TRY(index(root_, "scene", "", "scenes", false));
    const size_t n = count("scenes");
    for (size_t s = 0; s < n; ++s) {
        const json& scene = root_["scenes"][s];
        const std::string path = idx("scenes", s);
        TEXMAP_TRY(string(scene, "name", path, false));
        const json* nodes = find(scene, "nodes");
        if (!nodes) continue;
        if (!nodes->is_array()) return fail(jsonKeyPath(path, "nodes"), "must be an array");
        std::set<uint64_t> seen;
        for (size_t i = 0; i < nodes->size(); ++i) {
            const std::string at = jsonIndexPath(jsonKeyPath(path, "nodes"), i);
            TEXMAP_TRY(indexValue((*nodes)[i], at, "nodes"));
            if (!seen.insert((*nodes)[i].get<uint64_t>()).second)
                return fail(at, "node " + (*nodes)[i].dump() + " is listed twice");
        }
    }
    if (options_.scene >= 0 && size_t(options_.scene) >= n)
        return fail("scenes", "scene " + std::to_string(options_.scene) +
                                  " was asked for but the file has " + std::to_string(n));
    return Ok{};
}

Status SchemaCheck::nodes() {
    TEXMAP_TRY(topArray("nodes"));
    const size_t n = count("nodes");
    for (size_t i = 0; i < n; ++i) {
        const json& node = root_["nodes"][i];
        const std::string path = idx("nodes", i);
        TEXMAP_TRY(string(node, "name", path, false));
        TEXMAP_TRY(index(node, "mesh", path, "meshes", false));
        TEXMAP_TRY(index(node, "camera", path, "cameras", false));
        TEXMAP_TRY(index(node, "skin", path, "skins", false));
        const double big = std::numeric_limits<double>::max();
        TEXMAP_TRY(numbers(node, "matrix", path, 16, -big, big));
        TEXMAP_TRY(numbers(node, "translation", path, 3, -big, big));
        TEXMAP_TRY(numbers(node, "rotation", path, 4, -1.0, 1.0));
        TEXMAP_TRY(numbers(node, "scale", path, 3, -big, big));
        // §3.5.3: a node has either a matrix or TRS properties.
        if (find(node, "matrix") &&
            (find(node, "translation") || find(node, "rotation") || find(node, "scale")))
            return fail(path, "has both matrix and translation/rotation/scale (glTF 2.0 §3.5.3)");
        if (const json* w = find(node, "weights")) {
            if (!w->is_array()) return fail(jsonKeyPath(path, "weights"), "must be an array");
            for (size_t k = 0; k < w->size(); ++k)
                if (!(*w)[k].is_number())
                    return fail(jsonIndexPath(jsonKeyPath(path, "weights"), k), "must be a number");
        }
        if (const json* children = find(node, "children")) {
            const std::string at = jsonKeyPath(path, "children");
            if (!children->is_array()) return fail(at, "must be an array");
            std::set<uint64_t> seen;
            for (size_t k = 0; k < children->size(); ++k) {
                TEXMAP_TRY(indexValue((*children)[k], jsonIndexPath(at, k), "nodes"));
                if (!seen.insert((*children)[k].get<uint64_t>()).second)
                    return fail(jsonIndexPath(at, k),
                                "node " + (*children)[k].dump() + " is listed twice");
            }
        }
    }
    return Ok{};
}

Status SchemaCheck::accessorRefs(const json& obj, const std::string& path) const {
    TEXMAP_TRY(object(obj, path));
    for (auto it = obj.begin(); it != obj.end(); ++it)
        TEXMAP_TRY(indexValue(it.value(), jsonKeyPath(path, it.key()), "accessors"));
    return Ok{};
}

// glTF 2.0 §3.7.2.1: "TEXCOORD_n, COLOR_n, JOINTS_n, and WEIGHTS_n attribute semantic property
// names MUST be of the form [semantic]_[set_index]" and "All indices for indexed attribute
// semantics MUST start with 0 and be consecutive positive integers: TEXCOORD_0, TEXCOORD_1, etc.
// Indices MUST NOT use leading zeroes to pad the number of digits". A MUST broken is an invalid
// file, refused like every other (docs/input-rules.md): TEXCOORD_1 without TEXCOORD_0 would
// otherwise draw with UVs of 0 where the author meant set 1.
Status SchemaCheck::attributeSets(const json& attributes, const std::string& path) const {
    static const char* const kIndexed[] = {"TEXCOORD", "COLOR", "JOINTS", "WEIGHTS"};
    for (const char* semantic : kIndexed) {
        const std::string prefix = std::string(semantic) + "_";
        std::set<uint64_t> sets;
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            const std::string& name = it.key();
            if (name == semantic)
                return fail(jsonKeyPath(path, name),
                            "must be " + prefix + "<set index> (glTF 2.0 §3.7.2.1)");
            if (name.compare(0, prefix.size(), prefix) != 0) continue;
            const std::string digits = name.substr(prefix.size());
            const bool decimal = !digits.empty() && digits.size() <= 9 &&
                                 std::all_of(digits.begin(), digits.end(),
                                             [](char c) { return c >= '0' && c <= '9'; });
            if (!decimal || (digits.size() > 1 && digits[0] == '0'))
                return fail(jsonKeyPath(path, name),
                            "the set index must be a decimal number without leading zeroes (glTF "
                            "2.0 §3.7.2.1)");
            sets.insert(std::stoull(digits));
        }
        // The sets are 0..k-1 exactly when the largest is one less than their count.
        if (sets.empty() || *sets.rbegin() + 1 == sets.size()) continue;
        uint64_t missing = 0;
        while (sets.count(missing)) ++missing;
        const std::string present = prefix + std::to_string(*sets.upper_bound(missing));
        return fail(jsonKeyPath(path, present),
                    "there is no " + prefix + std::to_string(missing) +
                        ": the sets of an indexed attribute MUST start at 0 and be consecutive "
                        "(glTF 2.0 §3.7.2.1)");
    }
    return Ok{};
}

Status SchemaCheck::meshes() {
    TEXMAP_TRY(topArray("meshes"));
    const size_t n = count("meshes");
    for (size_t m = 0; m < n; ++m) {
        const json& mesh = root_["meshes"][m];
        const std::string path = idx("meshes", m);
        TEXMAP_TRY(string(mesh, "name", path, false));
        const json* prims = find(mesh, "primitives");
        if (!prims) return fail(jsonKeyPath(path, "primitives"), "required");
        if (!prims->is_array() || prims->empty())
            return fail(jsonKeyPath(path, "primitives"), "must be a non-empty array");
        if (const json* w = find(mesh, "weights")) {
            if (!w->is_array()) return fail(jsonKeyPath(path, "weights"), "must be an array");
            for (size_t k = 0; k < w->size(); ++k)
                if (!(*w)[k].is_number())
                    return fail(jsonIndexPath(jsonKeyPath(path, "weights"), k), "must be a number");
        }
        for (size_t p = 0; p < prims->size(); ++p) {
            const json& prim = (*prims)[p];
            const std::string at = jsonIndexPath(jsonKeyPath(path, "primitives"), p);
            TEXMAP_TRY(object(prim, at));
            const json* attributes = find(prim, "attributes");
            if (!attributes) return fail(jsonKeyPath(at, "attributes"), "required");
            TEXMAP_TRY(accessorRefs(*attributes, jsonKeyPath(at, "attributes")));
            TEXMAP_TRY(attributeSets(*attributes, jsonKeyPath(at, "attributes")));
            TEXMAP_TRY(index(prim, "indices", at, "accessors", false));
            TEXMAP_TRY(index(prim, "material", at, "materials", false));
            TEXMAP_TRY(oneOf(prim, "mode", at, {0, 1, 2, 3, 4, 5, 6}));
            if (const json* targets = find(prim, "targets")) {
                if (!targets->is_array())
                    return fail(jsonKeyPath(at, "targets"), "must be an array");
                for (size_t t = 0; t < targets->size(); ++t)
                    TEXMAP_TRY(
                        accessorRefs((*targets)[t], jsonIndexPath(jsonKeyPath(at, "targets"), t)));
            }
        }
    }
    return Ok{};
}

Status SchemaCheck::accessors() {
    TEXMAP_TRY(topArray("accessors"));
    const size_t n = count("accessors");
    const int64_t maxCount = int64_t(options_.maxElements);
    constexpr int64_t kIntMax = std::numeric_limits<int32_t>::max();
    for (size_t i = 0; i < n; ++i) {
        const json& a = root_["accessors"][i];
        const std::string path = idx("accessors", i);
        TEXMAP_TRY(index(a, "bufferView", path, "bufferViews", false));
        TEXMAP_TRY(integer(a, "byteOffset", path, false, 0, kIntMax));
        TEXMAP_TRY(oneOf(a, "componentType", path,
                         {kByte, kUnsignedByte, kShort, kUnsignedShort, kUnsignedInt, kFloat}));
        if (!find(a, "componentType")) return fail(jsonKeyPath(path, "componentType"), "required");
        TEXMAP_TRY(boolean(a, "normalized", path));
        const int type = a["componentType"].get<int>();
        if (a.value("normalized", false) && (type == kFloat || type == kUnsignedInt))
            return fail(jsonKeyPath(path, "normalized"), std::string("must not be true for ") +
                                                             componentTypeName(type) +
                                                             " components (glTF 2.0 §3.6.2)");
        TEXMAP_TRY_ASSIGN(auto count, integer(a, "count", path, true, 1, kIntMax));
        if (*count > maxCount)
            return fail(jsonKeyPath(path, "count"), std::to_string(*count) +
                                                        " elements exceed the loader's limit of " +
                                                        std::to_string(maxCount));
        TEXMAP_TRY(string(a, "type", path, true));
        static const std::set<std::string> types = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                                    "MAT2",   "MAT3", "MAT4"};
        if (!types.count(a["type"].get<std::string>()))
            return fail(jsonKeyPath(path, "type"), a["type"].dump() + " is not an accessor type");
        if (const json* sparse = find(a, "sparse")) {
            const std::string sp = jsonKeyPath(path, "sparse");
            TEXMAP_TRY(object(*sparse, sp));
            TEXMAP_TRY_ASSIGN(auto sparseCount, integer(*sparse, "count", sp, true, 1, kIntMax));
            if (*sparseCount > *count)
                return fail(jsonKeyPath(sp, "count"), std::to_string(*sparseCount) +
                                                          " exceeds the accessor's count " +
                                                          std::to_string(*count));
            for (const char* part : {"indices", "values"}) {
                const json* p = find(*sparse, part);
                const std::string pp = jsonKeyPath(sp, part);
                if (!p) return fail(pp, "required");
                TEXMAP_TRY(object(*p, pp));
                TEXMAP_TRY(index(*p, "bufferView", pp, "bufferViews", true));
                // TinyGLTF 2.7 stores these offsets as int.
                TEXMAP_TRY(integer(*p, "byteOffset", pp, false, 0, kIntMax));
            }
            const json& ind = (*sparse)["indices"];
            if (!find(ind, "componentType"))
                return fail(jsonKeyPath(jsonKeyPath(sp, "indices"), "componentType"), "required");
            TEXMAP_TRY(oneOf(ind, "componentType", jsonKeyPath(sp, "indices"),
                             {kUnsignedByte, kUnsignedShort, kUnsignedInt}));
        }
    }
    return Ok{};
}

Status SchemaCheck::bufferViews() {
    TEXMAP_TRY(topArray("bufferViews"));
    const size_t n = count("bufferViews");
    for (size_t i = 0; i < n; ++i) {
        const json& v = root_["bufferViews"][i];
        const std::string path = idx("bufferViews", i);
        TEXMAP_TRY(index(v, "buffer", path, "buffers", true));
        TEXMAP_TRY_ASSIGN(auto offset,
                          integer(v, "byteOffset", path, false, 0, int64_t(kMaxFileBytes)));
        TEXMAP_TRY_ASSIGN(auto length,
                          integer(v, "byteLength", path, true, 1, int64_t(kMaxFileBytes)));
        TEXMAP_TRY_ASSIGN(auto stride, integer(v, "byteStride", path, false, 4, 252));
        if (stride && *stride % 4 != 0)
            return fail(jsonKeyPath(path, "byteStride"),
                        "must be a multiple of 4 (got " + std::to_string(*stride) + ")");
        TEXMAP_TRY(oneOf(v, "target", path, {34962, 34963}));
        // The view must lie within its buffer's declared length (the buffer's data is checked
        // against that length when it is loaded).
        const json& buffer = root_["buffers"][v["buffer"].get<size_t>()];
        const json* bl = find(buffer, "byteLength");
        if (bl && bl->is_number_unsigned()) {
            const uint64_t end = uint64_t(offset.value_or(0)) + uint64_t(*length);
            if (end > bl->get<uint64_t>())
                return fail(path, "bytes " + std::to_string(offset.value_or(0)) + ".." +
                                      std::to_string(end) + " lie outside buffers[" +
                                      v["buffer"].dump() + "] (" + bl->dump() + " bytes)");
        }
    }
    return Ok{};
}

Status SchemaCheck::buffers() {
    TEXMAP_TRY(topArray("buffers"));
    const size_t n = count("buffers");
    for (size_t i = 0; i < n; ++i) {
        const json& b = root_["buffers"][i];
        const std::string path = idx("buffers", i);
        TEXMAP_TRY(integer(b, "byteLength", path, true, 1, int64_t(kMaxFileBytes)));
        TEXMAP_TRY(string(b, "uri", path, false));
        const json* uri = find(b, "uri");
        // §4.4: only the first buffer may refer to the GLB BIN chunk (no uri).
        if (!uri && !(glb_ && i == 0))
            return fail(jsonKeyPath(path, "uri"),
                        glb_ ? "required (only buffers[0] can use the GLB BIN chunk)"
                             : "required in a .gltf file");
        if (uri && !options_.allowExternalFiles && uri->get<std::string>().rfind("data:", 0) != 0)
            return fail(jsonKeyPath(path, "uri"), "external files are not allowed here");
    }
    return Ok{};
}

Status SchemaCheck::textureInfo(const json& obj, const char* key, const std::string& path,
                                bool normal) const {
    const json* t = find(obj, key);
    if (!t) return Ok{};
    const std::string at = jsonKeyPath(path, key);
    TEXMAP_TRY(object(*t, at));
    TEXMAP_TRY(index(*t, "index", at, "textures", true));
    TEXMAP_TRY(integer(*t, "texCoord", at, false, 0, 1 << 20));
    if (normal)
        TEXMAP_TRY(number(*t, "scale", at, false, std::numeric_limits<double>::lowest(),
                          std::numeric_limits<double>::max()));
    if (const json* ext = find(*t, "extensions")) {
        TEXMAP_TRY(object(*ext, jsonKeyPath(at, "extensions")));
        if (const json* tt = find(*ext, "KHR_texture_transform")) {
            const std::string tp =
                jsonKeyPath(jsonKeyPath(at, "extensions"), "KHR_texture_transform");
            TEXMAP_TRY(object(*tt, tp));
            const double big = std::numeric_limits<double>::max();
            TEXMAP_TRY(numbers(*tt, "offset", tp, 2, -big, big));
            TEXMAP_TRY(numbers(*tt, "scale", tp, 2, -big, big));
            TEXMAP_TRY(number(*tt, "rotation", tp, false, -big, big));
            TEXMAP_TRY(integer(*tt, "texCoord", tp, false, 0, 1 << 20));
        }
    }
    return Ok{};
}

Status SchemaCheck::materials() {
    TEXMAP_TRY(topArray("materials"));
    const size_t n = count("materials");
    for (size_t i = 0; i < n; ++i) {
        const json& m = root_["materials"][i];
        const std::string path = idx("materials", i);
        TEXMAP_TRY(string(m, "name", path, false));
        TEXMAP_TRY(boolean(m, "doubleSided", path));
        TEXMAP_TRY(string(m, "alphaMode", path, false));
        if (const json* mode = find(m, "alphaMode")) {
            const std::string s = mode->get<std::string>();
            if (s != "OPAQUE" && s != "MASK" && s != "BLEND")
                return fail(jsonKeyPath(path, "alphaMode"),
                            mode->dump() + " is not OPAQUE, MASK or BLEND");
        }
        TEXMAP_TRY(number(m, "alphaCutoff", path, false, 0.0, std::numeric_limits<double>::max()));
        TEXMAP_TRY(textureInfo(m, "normalTexture", path, true));
        if (const json* pbr = find(m, "pbrMetallicRoughness")) {
            const std::string pp = jsonKeyPath(path, "pbrMetallicRoughness");
            TEXMAP_TRY(object(*pbr, pp));
            TEXMAP_TRY(numbers(*pbr, "baseColorFactor", pp, 4, 0.0, 1.0));
            TEXMAP_TRY(textureInfo(*pbr, "baseColorTexture", pp, false));
        }
    }
    return Ok{};
}

Status SchemaCheck::textures() {
    TEXMAP_TRY(topArray("textures"));
    for (size_t i = 0; i < count("textures"); ++i) {
        const json& t = root_["textures"][i];
        TEXMAP_TRY(index(t, "sampler", idx("textures", i), "samplers", false));
        TEXMAP_TRY(index(t, "source", idx("textures", i), "images", false));
    }
    return Ok{};
}

Status SchemaCheck::images() {
    TEXMAP_TRY(topArray("images"));
    for (size_t i = 0; i < count("images"); ++i) {
        const json& im = root_["images"][i];
        const std::string path = idx("images", i);
        TEXMAP_TRY(string(im, "uri", path, false));
        TEXMAP_TRY(string(im, "mimeType", path, false));
        TEXMAP_TRY(index(im, "bufferView", path, "bufferViews", false));
        // §3.8.3: exactly one of uri and bufferView.
        if (bool(find(im, "uri")) == bool(find(im, "bufferView")))
            return fail(path, "must have exactly one of uri and bufferView (glTF 2.0 §3.8.3)");
        if (find(im, "bufferView") && !find(im, "mimeType"))
            return fail(jsonKeyPath(path, "mimeType"),
                        "required with bufferView (glTF 2.0 §3.8.3)");
    }
    return Ok{};
}

Status SchemaCheck::samplers() {
    TEXMAP_TRY(topArray("samplers"));
    for (size_t i = 0; i < count("samplers"); ++i) {
        const json& s = root_["samplers"][i];
        const std::string path = idx("samplers", i);
        TEXMAP_TRY(oneOf(s, "magFilter", path, {kNearest, kLinear}));
        TEXMAP_TRY(oneOf(s, "minFilter", path,
                         {kNearest, kLinear, kNearestMipmapNearest, kLinearMipmapNearest,
                          kNearestMipmapLinear, kLinearMipmapLinear}));
        TEXMAP_TRY(oneOf(s, "wrapS", path, {kClampToEdge, kMirroredRepeat, kRepeat}));
        TEXMAP_TRY(oneOf(s, "wrapT", path, {kClampToEdge, kMirroredRepeat, kRepeat}));
    }
    return Ok{};
}

Status SchemaCheck::cameras() {
    TEXMAP_TRY(topArray("cameras"));
    const double big = std::numeric_limits<double>::max();
    for (size_t i = 0; i < count("cameras"); ++i) {
        const json& c = root_["cameras"][i];
        const std::string path = idx("cameras", i);
        TEXMAP_TRY(string(c, "type", path, true));
        const std::string type = c["type"].get<std::string>();
        if (type != "perspective" && type != "orthographic")
            return fail(jsonKeyPath(path, "type"),
                        c["type"].dump() + " is not perspective or orthographic");
        const json* p = find(c, type.c_str());
        const std::string pp = jsonKeyPath(path, type.c_str());
        if (!p) return fail(pp, "required for a camera of type " + type);
        TEXMAP_TRY(object(*p, pp));
        if (type == "perspective") {
            TEXMAP_TRY(number(*p, "yfov", pp, true, 0.0, big, true));
            TEXMAP_TRY(number(*p, "znear", pp, true, 0.0, big, true));
            TEXMAP_TRY(number(*p, "zfar", pp, false, 0.0, big, true));
            TEXMAP_TRY(number(*p, "aspectRatio", pp, false, 0.0, big, true));
            if (p->contains("zfar") && (*p)["zfar"].get<double>() <= (*p)["znear"].get<double>())
                return fail(jsonKeyPath(pp, "zfar"), "must be greater than znear");
        }
    }
    return Ok{};
}

Status SchemaCheck::run() {
    if (!root_.is_object()) return fail("", "the glTF JSON must be an object");
    TEXMAP_TRY(asset());
    TEXMAP_TRY(extensions());
    // Buffers before views: a view is checked against its buffer's length.
    TEXMAP_TRY(buffers());
    TEXMAP_TRY(bufferViews());
    TEXMAP_TRY(accessors());
    TEXMAP_TRY(samplers());
    TEXMAP_TRY(images());
    TEXMAP_TRY(textures());
    TEXMAP_TRY(materials());
    TEXMAP_TRY(cameras());
    TEXMAP_TRY(topArray("skins"));
    TEXMAP_TRY(meshes());
    TEXMAP_TRY(nodes());
    TEXMAP_TRY(scenes());
    return Ok{};
}

// TinyGLTF 2.7's URI decoding (dlib's urldecode): '+' is a space, %XX a byte.
std::string tinygltfUrlDecode(const std::string& s) {
    auto hex = [](unsigned char c) -> unsigned char {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return 0;
    };
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '+') {
            out += ' ';
        } else if (s[i] == '%' && s.size() > i + 2) {
            out += char((hex(static_cast<unsigned char>(s[i + 1])) << 4) |
                        hex(static_cast<unsigned char>(s[i + 2])));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

// What TinyGLTF would find wrong with each buffer's source, said here with the buffer's path: a
// missing or wrongly sized .bin file, an unsupported or wrongly sized data: URI.
Status checkBufferSources(const json& doc, const std::string& file, const std::string& baseDir) {
    const json* buffers = doc.contains("buffers") ? &doc["buffers"] : nullptr;
    if (!buffers) return Ok{};
    for (size_t i = 0; i < buffers->size(); ++i) {
        const json& b = (*buffers)[i];
        if (!b.contains("uri")) continue;
        const std::string uri = b["uri"].get<std::string>();
        const uint64_t length = b["byteLength"].get<uint64_t>();
        const std::string at = idx("buffers", i) + ".uri";
        if (uri.rfind("data:", 0) == 0) {
            std::string payload;
            for (const char* header :
                 {"data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,"})
                if (uri.rfind(header, 0) == 0) payload = uri.substr(std::strlen(header));
            if (payload.empty())
                return makeError(jsonError(file, at,
                                           "unsupported data URI (expected "
                                           "data:application/octet-stream;base64, or "
                                           "data:application/gltf-buffer;base64,)"));
            // base64: 3 bytes per 4 characters, up to the first '=' or foreign character.
            size_t n = 0;
            while (n < payload.size() && (std::isalnum(static_cast<unsigned char>(payload[n])) ||
                                          payload[n] == '+' || payload[n] == '/'))
                ++n;
            const uint64_t bytes = n / 4 * 3 + (n % 4 ? n % 4 - 1 : 0);
            if (bytes != length)
                return makeError(jsonError(file, at,
                                           "the data URI holds " + std::to_string(bytes) +
                                               " bytes but byteLength is " +
                                               std::to_string(length)));
            continue;
        }
        const std::string name = tinygltfUrlDecode(uri);
        const fs::path path = fs::path(baseDir) / name;
        if (auto why = unreadableFileReason(path))
            return makeError(jsonError(
                file, at,
                "\"" + uri + "\": " + *why + " (next to the model: " + path.string() + ")"));
        std::error_code ec;
        const uint64_t size = fs::file_size(path, ec);
        if (!ec && size != length)
            return makeError(jsonError(file, idx("buffers", i),
                                       "\"" + uri + "\" has " + std::to_string(size) +
                                           " bytes but byteLength is " + std::to_string(length)));
    }
    return Ok{};
}

// ---------------------------------------------------------------------------------------------
// TinyGLTF callbacks.

struct LoadContext {
    std::string baseDir;  // absolute, without a trailing '/' (except for "/")
    bool allowExternal = true;
    std::vector<std::vector<uint8_t>> encodedImages;  // images[i] bytes from a uri
};

bool fileExists(const std::string& path, void* user) {
    const auto* ctx = static_cast<const LoadContext*>(user);
    if (!ctx->allowExternal) return false;
    // TinyGLTF also tries the working directory ("./uri"); only the model's folder counts.
    const std::string prefix = ctx->baseDir.ends_with('/') ? ctx->baseDir : ctx->baseDir + "/";
    if (path.compare(0, prefix.size(), prefix) != 0) return false;
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string expandFilePath(const std::string& path, void*) {
    return path;  // no ~ or $VAR expansion (TinyGLTF dropped wordexp for the same reason)
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    const auto* ctx = static_cast<const LoadContext*>(user);
    if (!ctx->allowExternal) {
        if (err) *err += "external files are not allowed: " + path + "\n";
        return false;
    }
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec || size > kMaxFileBytes) {
        if (err) *err += "cannot read " + path + (ec ? ": " + ec.message() : ": too large") + "\n";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out->resize(size_t(size));
    if (!in || !in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
        if (err) *err += "cannot read " + path + "\n";
        return false;
    }
    return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
    if (err) *err += "writing is disabled\n";
    return false;
}

// Keeps the encoded bytes of images given by a uri (TinyGLTF has read the file or decoded the
// data: URI into memory it owns). Images in a buffer view are read later through a checked view:
// TinyGLTF passes a pointer it formed from the unchecked view offset.
bool keepEncodedImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int,
                      int, const unsigned char* bytes, int size, void* user) {
    auto* ctx = static_cast<LoadContext*>(user);
    if (image->bufferView >= 0) return true;
    if (index < 0 || size < 0 || (size > 0 && !bytes)) {
        if (err) *err += "bad image data\n";
        return false;
    }
    if (size_t(index) >= ctx->encodedImages.size()) ctx->encodedImages.resize(size_t(index) + 1);
    ctx->encodedImages[size_t(index)].assign(bytes, bytes + size);
    return true;
}

// ---------------------------------------------------------------------------------------------
// Conversion.

// Which accessor layouts an attribute accepts: (component type, normalized) pairs.
struct Layout {
    int componentType;
    bool normalized;
};

struct AttributeRule {
    int components;
    std::vector<Layout> core;  // glTF 2.0 §3.7.2 (attributes) / §3.7.2, Morph Targets (targets)
    std::vector<Layout> quantized;  // KHR_mesh_quantization adds these
};

const AttributeRule& ruleFor(const std::string& semantic, bool target) {
    static const AttributeRule position{3,
                                        {{kFloat, false}},
                                        {{kByte, false},
                                         {kByte, true},
                                         {kUnsignedByte, false},
                                         {kUnsignedByte, true},
                                         {kShort, false},
                                         {kShort, true},
                                         {kUnsignedShort, false},
                                         {kUnsignedShort, true}}};
    static const AttributeRule normal{3, {{kFloat, false}}, {{kByte, true}, {kShort, true}}};
    static const AttributeRule tangent{4, {{kFloat, false}}, {{kByte, true}, {kShort, true}}};
    static const AttributeRule texcoord{
        2,
        {{kFloat, false}, {kUnsignedByte, true}, {kUnsignedShort, true}},
        {{kByte, false},
         {kByte, true},
         {kUnsignedByte, false},
         {kShort, false},
         {kShort, true},
         {kUnsignedShort, false}}};
    // Morph target deltas (§3.7.2, Morph Targets): float; TEXCOORD also snorm/unorm 8 and 16.
    static const AttributeRule positionDelta{
        3, {{kFloat, false}}, {{kByte, false}, {kByte, true}, {kShort, false}, {kShort, true}}};
    static const AttributeRule vectorDelta{3, {{kFloat, false}}, {{kByte, true}, {kShort, true}}};
    static const AttributeRule texcoordDelta{2,
                                             {{kFloat, false},
                                              {kByte, true},
                                              {kShort, true},
                                              {kUnsignedByte, true},
                                              {kUnsignedShort, true}},
                                             {{kByte, false}, {kShort, false}}};
    if (semantic == "POSITION") return target ? positionDelta : position;
    if (semantic == "NORMAL") return target ? vectorDelta : normal;
    if (semantic == "TANGENT") return target ? vectorDelta : tangent;
    return target ? texcoordDelta : texcoord;
}

struct Values {
    size_t count = 0;
    int components = 0;
    std::vector<double> v;  // count * components
    double at(size_t i, int c) const { return v[i * size_t(components) + size_t(c)]; }
};

// What one glTF primitive became, shared by the nodes that draw it.
struct BuiltPrimitive {
    std::shared_ptr<const Mesh> mesh;  // null: skipped
    bool normalsComputed = false, uvsMissing = false;
    size_t degenerateTriangles = 0;
};

class Converter {
  public:
    Converter(const std::string& file, const json& doc, tinygltf::Model& model, LoadContext& ctx,
              const GltfLoadOptions& options, GltfModel& out)
        : file_(file), doc_(doc), model_(model), ctx_(ctx), options_(options), out_(out) {
        for (const std::string& e : model_.extensionsUsed)
            if (e == "KHR_mesh_quantization") quantization_ = true;
    }

    Status run();

  private:
    Error fail(const std::string& path, const std::string& message) const {
        return makeError(file_ + ": " + path + ": " + message);
    }
    void note(std::string s) { out_.notes.push_back(std::move(s)); }
    // One note for the primitives whose UVs are zeros though their material has no texture (a
    // textured one has its own note): a scene material mapped by uv reads one point there.
    void noteUntexturedWithoutUvs() {
        std::set<std::pair<size_t, size_t>> without, drawn;
        for (const GltfPrimitive& p : out_.primitives) {
            drawn.insert({p.meshIndex, p.primitiveIndex});
            const GltfMaterial& m = out_.materials.at(p.material);
            if (p.uvsMissing && !m.baseColorTexture && !m.normalTexture)
                without.insert({p.meshIndex, p.primitiveIndex});
        }
        if (without.empty()) return;
        const auto [mesh, prim] = *without.begin();
        note(std::to_string(without.size()) + " of " + std::to_string(drawn.size()) +
             " drawn primitives have no TEXCOORD_0 (the first: " + idx("meshes", mesh) + "." +
             idx("primitives", prim) + "): their UVs are 0");
    }

    Result<std::span<const uint8_t>> viewBytes(int view, const std::string& what) const;
    Result<Values> readAccessor(int accessor, const std::string& what, int components,
                                const std::vector<Layout>& allowed, const char* semantic) const;
    Result<Values> readAttribute(int accessor, const std::string& what, const std::string& semantic,
                                 bool target) const;
    Result<std::vector<uint32_t>> readIndices(int accessor, const std::string& what,
                                              size_t vertexCount) const;
    Result<glm::dmat4> localTransform(size_t node) const;
    Result<BuiltPrimitive> buildPrimitive(size_t meshIndex, size_t primIndex,
                                          const std::vector<double>& weights);
    Result<size_t> material(int gltfMaterial);
    Result<std::optional<GltfTexture>> texture(const json* info, const std::string& path,
                                               ColorRole role);
    Result<TextureImage> decodeImage(size_t image, ColorRole role);
    Status traverse(const std::vector<size_t>& roots, const std::vector<glm::dmat4>& rootWorld);

    const std::string& file_;
    const json& doc_;
    tinygltf::Model& model_;
    LoadContext& ctx_;
    const GltfLoadOptions& options_;
    GltfModel& out_;
    bool quantization_ = false;
    size_t triangles_ = 0;
    std::map<std::tuple<size_t, size_t, std::vector<double>>, BuiltPrimitive> built_;
    std::map<int, size_t> materials_;        // glTF material (-1: default) -> GltfModel::materials
    std::map<size_t, TextureImage> images_;  // decoded images (format set per role on use)
    std::set<std::string> noted_;
};

Result<std::span<const uint8_t>> Converter::viewBytes(int view, const std::string& what) const {
    if (view < 0 || size_t(view) >= model_.bufferViews.size())
        return fail(what, "bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& v = model_.bufferViews[size_t(view)];
    if (v.buffer < 0 || size_t(v.buffer) >= model_.buffers.size())
        return fail(idx("bufferViews", size_t(view)),
                    "buffer " + std::to_string(v.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model_.buffers[size_t(v.buffer)].data;
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
        return fail(idx("bufferViews", size_t(view)),
                    "bytes " + std::to_string(v.byteOffset) + ".." +
                        std::to_string(v.byteOffset + v.byteLength) + " lie outside buffers[" +
                        std::to_string(v.buffer) + "] (" + std::to_string(data.size()) +
                        " bytes loaded)");
    return std::span<const uint8_t>(data.data() + v.byteOffset, v.byteLength);
}

// One component at `p` as a double: normalized integers by the spec's formulas (§3.11,
// "Animations", and KHR_mesh_quantization): c / 255, c / 65535, max(c / 127, -1),
// max(c / 32767, -1).
double readComponent(const uint8_t* p, int type, bool normalized) {
    switch (type) {
        case kByte: {
            int8_t c;
            std::memcpy(&c, p, 1);
            return normalized ? std::max(c / 127.0, -1.0) : double(c);
        }
        case kUnsignedByte:
            return normalized ? *p / 255.0 : double(*p);
        case kShort: {
            int16_t c;
            std::memcpy(&c, p, 2);
            return normalized ? std::max(c / 32767.0, -1.0) : double(c);
        }
        case kUnsignedShort: {
            uint16_t c;
            std::memcpy(&c, p, 2);
            return normalized ? c / 65535.0 : double(c);
        }
        case kUnsignedInt: {
            uint32_t c;
            std::memcpy(&c, p, 4);
            return double(c);
        }
        case kFloat: {
            float c;
            std::memcpy(&c, p, 4);
            return double(c);
        }
    }
    return 0.0;
}

int typeComponents(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
    }
    return 0;  // matrices are never read here
}

Result<Values> Converter::readAccessor(int accessor, const std::string& whatIn, int components,
                                       const std::vector<Layout>& allowed,
                                       const char* semantic) const {
    if (accessor < 0 || size_t(accessor) >= model_.accessors.size())
        return fail(whatIn, "accessor " + std::to_string(accessor) + " does not exist");
    const std::string what = whatIn + " (" + idx("accessors", size_t(accessor)) + ")";
    const tinygltf::Accessor& a = model_.accessors[size_t(accessor)];
    if (typeComponents(a.type) != components) {
        const char* expected = components == 1   ? "SCALAR"
                               : components == 2 ? "VEC2"
                               : components == 3 ? "VEC3"
                                                 : "VEC4";
        return fail(what,
                    std::string("must be ") + expected + " (got " + accessorTypeName(a.type) + ")");
    }
    const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const Layout& l) {
        return l.componentType == a.componentType && l.normalized == a.normalized;
    });
    if (!ok)
        return fail(what, std::string("component type ") + componentTypeName(a.componentType) +
                              (a.normalized ? " (normalized)" : "") + " is not allowed for " +
                              semantic + " (glTF 2.0 §3.7.2" +
                              (quantization_ ? ", KHR_mesh_quantization)" : ")"));
    if (a.count == 0 || a.count > options_.maxElements)
        return fail(what, "count " + std::to_string(a.count) + " is out of range");
    const size_t csize = componentSize(a.componentType);
    const size_t elementSize = csize * size_t(components);
    Values out;
    out.count = a.count;
    out.components = components;
    out.v.assign(a.count * size_t(components), 0.0);  // no bufferView: zeros (§3.6.2)

    if (a.bufferView >= 0) {
        TEXMAP_TRY_ASSIGN(std::span<const uint8_t> view, viewBytes(a.bufferView, what));
        const tinygltf::BufferView& bv = model_.bufferViews[size_t(a.bufferView)];
        const size_t stride = bv.byteStride ? bv.byteStride : elementSize;
        if (stride < elementSize)
            return fail(what, "bufferViews[" + std::to_string(a.bufferView) + "].byteStride " +
                                  std::to_string(stride) + " is smaller than an element (" +
                                  std::to_string(elementSize) + " bytes)");
        // offset + (count - 1) * stride + elementSize <= view length, without overflow.
        const size_t len = view.size();
        if (a.byteOffset > len || len - a.byteOffset < elementSize ||
            (a.count - 1) > (len - a.byteOffset - elementSize) / stride)
            return fail(what,
                        std::to_string(a.count) + " elements of " + std::to_string(elementSize) +
                            " bytes every " + std::to_string(stride) + " bytes from byte " +
                            std::to_string(a.byteOffset) + " do not fit in bufferViews[" +
                            std::to_string(a.bufferView) + "] (" + std::to_string(len) + " bytes)");
        for (size_t i = 0; i < a.count; ++i) {
            const uint8_t* e = view.data() + a.byteOffset + i * stride;
            for (int c = 0; c < components; ++c)
                out.v[i * size_t(components) + size_t(c)] =
                    readComponent(e + size_t(c) * csize, a.componentType, a.normalized);
        }
    }

    if (a.sparse.isSparse) {
        // §3.6.2, Sparse Accessors: count indices (strictly increasing, < accessor count) and as
        // many tightly packed values replace the elements they name.
        const auto& sp = a.sparse;
        const size_t n = size_t(sp.count);
        if (sp.count <= 0 || n > a.count)
            return fail(what, "sparse.count " + std::to_string(sp.count) + " is out of range");
        const int itype = sp.indices.componentType;
        const size_t isize = componentSize(itype);
        if (itype != kUnsignedByte && itype != kUnsignedShort && itype != kUnsignedInt)
            return fail(what, "sparse.indices.componentType must be unsigned");
        TEXMAP_TRY_ASSIGN(std::span<const uint8_t> iview,
                          viewBytes(sp.indices.bufferView, what + ": sparse.indices"));
        TEXMAP_TRY_ASSIGN(std::span<const uint8_t> vview,
                          viewBytes(sp.values.bufferView, what + ": sparse.values"));
        const size_t ioff = size_t(std::max(0, sp.indices.byteOffset));
        const size_t voff = size_t(std::max(0, sp.values.byteOffset));
        if (ioff > iview.size() || (iview.size() - ioff) / isize < n)
            return fail(what, "sparse.indices: " + std::to_string(n) +
                                  " indices do not fit in "
                                  "bufferViews[" +
                                  std::to_string(sp.indices.bufferView) + "]");
        if (voff > vview.size() || (vview.size() - voff) / elementSize < n)
            return fail(what, "sparse.values: " + std::to_string(n) +
                                  " values do not fit in "
                                  "bufferViews[" +
                                  std::to_string(sp.values.bufferView) + "]");
        double previous = -1.0;
        for (size_t k = 0; k < n; ++k) {
            const double target = readComponent(iview.data() + ioff + k * isize, itype, false);
            if (target <= previous || target >= double(a.count))
                return fail(what, "sparse.indices element " + std::to_string(k) + " is " +
                                      num(target) + ": indices must increase and be below " +
                                      std::to_string(a.count));
            previous = target;
            const size_t t = size_t(target);
            for (int c = 0; c < components; ++c)
                out.v[t * size_t(components) + size_t(c)] =
                    readComponent(vview.data() + voff + k * elementSize + size_t(c) * csize,
                                  a.componentType, a.normalized);
        }
    }

    if (a.componentType == kFloat)
        for (size_t i = 0; i < out.v.size(); ++i)
            if (!std::isfinite(out.v[i]))
                return fail(what, "element " + std::to_string(i / size_t(components)) +
                                      " is not finite (" + num(out.v[i]) + ")");
    return out;
}

Result<Values> Converter::readAttribute(int accessor, const std::string& what,
                                        const std::string& semantic, bool target) const {
    const AttributeRule& rule = ruleFor(semantic, target);
    std::vector<Layout> allowed = rule.core;
    if (quantization_) allowed.insert(allowed.end(), rule.quantized.begin(), rule.quantized.end());
    return readAccessor(accessor, what, rule.components, allowed, semantic.c_str());
}

Result<std::vector<uint32_t>> Converter::readIndices(int accessor, const std::string& what,
                                                     size_t vertexCount) const {
    TEXMAP_TRY_ASSIGN(
        Values values,
        readAccessor(accessor, what, 1,
                     {{kUnsignedByte, false}, {kUnsignedShort, false}, {kUnsignedInt, false}},
                     "indices"));
    const int type = model_.accessors[size_t(accessor)].componentType;
    const std::string label = what + " (" + idx("accessors", size_t(accessor)) + ")";
    // §3.7.2: the largest value of the type is the primitive restart value and not allowed.
    const double restart = type == kUnsignedByte    ? 255.0
                           : type == kUnsignedShort ? 65535.0
                                                    : 4294967295.0;
    std::vector<uint32_t> out(values.count);
    for (size_t i = 0; i < values.count; ++i) {
        const double v = values.v[i];
        if (v >= double(vertexCount))
            return fail(label, "element " + std::to_string(i) + ": index " + num(v) +
                                   " out of range (vertex count " + std::to_string(vertexCount) +
                                   ")");
        if (v == restart)
            return fail(label, "element " + std::to_string(i) + ": index " + num(v) +
                                   " is the primitive restart value of " + componentTypeName(type) +
                                   ", which glTF forbids (§3.7.2)");
        out[i] = uint32_t(v);
    }
    return out;
}

Result<glm::dmat4> Converter::localTransform(size_t n) const {
    const tinygltf::Node& node = model_.nodes[n];
    if (node.matrix.size() == 16) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[size_t(c * 4 + r)];  // column-major
        // §3.5.3: the matrix must be decomposable to TRS, so its last row is (0, 0, 0, 1).
        if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
            return fail(idx("nodes", n) + ".matrix",
                        "is not an affine transform (its last row must be 0, 0, 0, 1)");
        return m;
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (node.translation.size() == 3)
        t = glm::translate(glm::dmat4(1.0), glm::dvec3(node.translation[0], node.translation[1],
                                                       node.translation[2]));
    if (node.rotation.size() == 4) {
        // glTF quaternions are (x, y, z, w); glm's constructor takes w first.
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double len = glm::length(q);
        if (!(len > 1e-12)) return fail(idx("nodes", n) + ".rotation", "is a zero quaternion");
        r = glm::mat4_cast(q / len);  // the spec asks for unit quaternions; normalise rounding
    }
    if (node.scale.size() == 3)
        s = glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return t * r * s;  // §3.5.3: T * R * S
}

Result<TextureImage> Converter::decodeImage(size_t image, ColorRole role) {
    const std::string path = idx("images", image);
    auto cached = images_.find(image);
    if (cached == images_.end()) {
        if (image >= model_.images.size()) return fail(path, "does not exist");
        const tinygltf::Image& im = model_.images[image];
        std::span<const uint8_t> bytes;
        if (im.bufferView >= 0) {
            TEXMAP_TRY_ASSIGN(bytes, viewBytes(im.bufferView, path));
        } else if (image < ctx_.encodedImages.size()) {
            bytes = ctx_.encodedImages[image];
        }
        const std::string label =
            path + (im.uri.empty() || im.uri.rfind("data:", 0) == 0 ? "" : " \"" + im.uri + "\"");
        if (bytes.empty()) {
            if (!options_.allowExternalFiles)
                return fail(label, "external files are not allowed here");
            if (!im.uri.empty() && im.uri.rfind("data:", 0) != 0) {
                const fs::path file = fs::path(ctx_.baseDir) / tinygltfUrlDecode(im.uri);
                if (auto why = unreadableFileReason(file))
                    return fail(label, *why + " (next to the model: " + file.string() + ")");
            }
            return fail(label, "the image could not be read");
        }
        // §3.8.3: PNG or JPEG, told apart by their first bytes.
        static const uint8_t png[8] = {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A};
        const char* ext = nullptr;
        if (bytes.size() >= 8 && std::memcmp(bytes.data(), png, 8) == 0)
            ext = ".png";
        else if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
            ext = ".jpg";
        if (!ext) return fail(label, "is neither PNG nor JPEG (glTF 2.0 §3.8.3)");
        OIIO::Filesystem::IOMemReader reader(const_cast<uint8_t*>(bytes.data()), bytes.size());
        void* proxy = &reader;
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha, bytes unchanged
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        const std::string name = "gltf-image" + std::string(ext);  // picks the reader; not a file
        std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(name, &config, &reader);
        if (!in) return fail(label, "cannot decode: " + clip(OIIO::geterror()));
        const OIIO::ImageSpec spec = in->spec();
        if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1)
            return fail(label, "is empty or not a 2D image");
        const uint64_t pixels = uint64_t(spec.width) * uint64_t(spec.height);
        if (pixels > options_.maxImagePixels)
            return fail(label, std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                   " exceeds the loader's limit of " +
                                   std::to_string(options_.maxImagePixels) + " texels");
        const int used = std::min(spec.nchannels, 4);
        std::vector<uint8_t> data(size_t(pixels) * size_t(used));
        // 16-bit PNGs are converted to 8 bits by OIIO (rounded); texmap's glTF textures are RGBA8.
        if (!in->read_image(0, 0, 0, used, OIIO::TypeDesc::UINT8, data.data()))
            return fail(label, "cannot decode: " + clip(in->geterror()));
        // Channels as texture_image.h: grey, grey + alpha, RGB (alpha 255), RGBA; §3.8.3 says
        // grey images have R = G = B = grey.
        TextureImage t;
        t.source = file_ + ": " + label;
        t.width = spec.width;
        t.height = spec.height;
        t.texels.resize(size_t(pixels) * 4);
        for (size_t i = 0; i < size_t(pixels); ++i) {
            const uint8_t* px = &data[i * size_t(used)];
            uint8_t* o = &t.texels[i * 4];
            if (used <= 2) {
                o[0] = o[1] = o[2] = px[0];
                o[3] = used == 2 ? px[1] : 255;
            } else {
                o[0] = px[0], o[1] = px[1], o[2] = px[2];
                o[3] = used == 4 ? px[3] : 255;
            }
        }
        cached = images_.emplace(image, std::move(t)).first;
    }
    TextureImage t = cached->second;
    t.format = role == ColorRole::Color ? TexelFormat::Rgba8Srgb : TexelFormat::Rgba8Unorm;
    return t;
}

GltfSampler makeSampler(const tinygltf::Sampler* s) {
    GltfSampler out;
    if (!s) return out;  // §3.8.2: no sampler: repeat, filters left to the client
    auto wrap = [](int w) {
        return w == kMirroredRepeat ? "mirror" : w == kClampToEdge ? "clamp" : "repeat";
    };
    out.wrapS = wrap(s->wrapS);
    out.wrapT = wrap(s->wrapT);
    out.gltfMagFilter = s->magFilter > 0 ? s->magFilter : 0;
    out.gltfMinFilter = s->minFilter > 0 ? s->minFilter : 0;
    out.magFilter = s->magFilter == kNearest ? "nearest" : "bilinear";
    bool minNearest = false;  // nearest within a level
    switch (s->minFilter) {
        case kNearest:
            out.minFilter = "nearest", out.mipmaps = false, minNearest = true;
            break;
        case kLinear:
            out.minFilter = "bilinear", out.mipmaps = false;
            break;
        case kNearestMipmapNearest:
            out.minFilter = "nearest", out.mipmaps = true, minNearest = true;
            break;
        case kLinearMipmapNearest:
            out.minFilter = "bilinear", out.mipmaps = true;
            break;
        case kNearestMipmapLinear:
            out.minFilter = "trilinear", out.mipmaps = true, out.exact = false;
            minNearest = true;
            break;
        default:  // LINEAR_MIPMAP_LINEAR or undefined
            out.minFilter = "trilinear", out.mipmaps = true;
            break;
    }
    out.filter = out.minFilter;
    if (s->magFilter > 0 && (s->magFilter == kNearest) != minNearest) out.exact = false;
    return out;
}

}  // namespace

glm::dmat3 GltfTextureTransform::matrix() const {
    const double c = std::cos(rotation), s = std::sin(rotation);
    // glm is column-major: m[column][row]. Rows of R: (c, s), (-s, c).
    glm::dmat3 t(1.0), r(1.0), sc(1.0);
    t[2][0] = offset.x;
    t[2][1] = offset.y;
    r[0][0] = c, r[1][0] = s;
    r[0][1] = -s, r[1][1] = c;
    sc[0][0] = scale.x;
    sc[1][1] = scale.y;
    return t * r * sc;
}

namespace {

Result<std::optional<GltfTexture>> Converter::texture(const json* info, const std::string& path,
                                                      ColorRole role) {
    if (!info) return std::optional<GltfTexture>{};
    const size_t tex = (*info)["index"].get<size_t>();  // checked by SchemaCheck
    const tinygltf::Texture& t = model_.textures.at(tex);
    if (t.source < 0) {
        note(path + ": " + idx("textures", tex) +
             " has no source image (an extension's image format?): left out");
        return std::optional<GltfTexture>{};
    }
    GltfTexture out;
    out.imageIndex = size_t(t.source);
    out.sampler = makeSampler(t.sampler >= 0 ? &model_.samplers.at(size_t(t.sampler)) : nullptr);
    out.texCoord = info->value("texCoord", 0);
    const json* ext = info->contains("extensions") ? &(*info)["extensions"] : nullptr;
    if (ext && ext->contains("KHR_texture_transform")) {
        const json& tt = (*ext)["KHR_texture_transform"];
        GltfTextureTransform x;
        if (tt.contains("offset"))
            x.offset = {tt["offset"][0].get<double>(), tt["offset"][1].get<double>()};
        if (tt.contains("scale"))
            x.scale = {tt["scale"][0].get<double>(), tt["scale"][1].get<double>()};
        x.rotation = tt.value("rotation", 0.0);
        if (tt.contains("texCoord")) out.texCoord = tt["texCoord"].get<int>();  // overrides
        out.transform = x;
        out.uvTransform = x.matrix();
    }
    TEXMAP_TRY_ASSIGN(out.image, decodeImage(out.imageIndex, role));
    return std::optional<GltfTexture>(std::move(out));
}

Result<size_t> Converter::material(int gltfMaterial) {
    auto found = materials_.find(gltfMaterial);
    if (found != materials_.end()) return found->second;
    GltfMaterial m;
    if (gltfMaterial < 0) {
        m.name = "(default)";  // §3.9, Default Material
        m.isDefault = true;
    } else {
        const size_t i = size_t(gltfMaterial);
        const std::string path = idx("materials", i);
        const tinygltf::Material& g = model_.materials.at(i);
        m.index = gltfMaterial;
        const json& j = doc_["materials"][i];
        m.name = g.name;
        if (g.pbrMetallicRoughness.baseColorFactor.size() == 4)
            m.baseColorFactor = {g.pbrMetallicRoughness.baseColorFactor[0],
                                 g.pbrMetallicRoughness.baseColorFactor[1],
                                 g.pbrMetallicRoughness.baseColorFactor[2],
                                 g.pbrMetallicRoughness.baseColorFactor[3]};
        m.doubleSided = g.doubleSided;
        m.alphaMode = j.value("alphaMode", std::string("OPAQUE"));
        m.alphaCutoff = j.value("alphaCutoff", 0.5);
        const json* pbr = j.contains("pbrMetallicRoughness") ? &j["pbrMetallicRoughness"] : nullptr;
        const json* base =
            pbr && pbr->contains("baseColorTexture") ? &(*pbr)["baseColorTexture"] : nullptr;
        const json* normal = j.contains("normalTexture") ? &j["normalTexture"] : nullptr;
        TEXMAP_TRY_ASSIGN(
            m.baseColorTexture,
            texture(base, path + ".pbrMetallicRoughness.baseColorTexture", ColorRole::Color));
        TEXMAP_TRY_ASSIGN(m.normalTexture,
                          texture(normal, path + ".normalTexture", ColorRole::Data));
        if (normal) m.normalScale = normal->value("scale", 1.0);
        const int uvSet = m.baseColorTexture ? m.baseColorTexture->texCoord : 0;
        if (m.normalTexture && m.normalTexture->texCoord != uvSet) {
            note(path + ".normalTexture uses TEXCOORD_" +
                 std::to_string(m.normalTexture->texCoord) + " but the mesh keeps TEXCOORD_" +
                 std::to_string(uvSet) + " (one UV set): the normal texture is left out");
            m.normalTexture.reset();
        }
        for (const auto* t : {&m.baseColorTexture, &m.normalTexture}) {
            if (!*t || !(*t)->transform) continue;
            const GltfTextureTransform& x = *(*t)->transform;
            note("KHR_texture_transform: " + path +
                 (t == &m.baseColorTexture ? " base colour" : " normal texture") + ": offset (" +
                 num(x.offset.x) + ", " + num(x.offset.y) + "), rotation " + num(x.rotation) +
                 ", scale (" + num(x.scale.x) + ", " + num(x.scale.y) + ")" +
                 (t == &m.baseColorTexture && options_.applyBaseColorTransform
                      ? ": applied to the mesh UVs"
                      : ": in GltfTexture::uvTransform"));
        }
        if (options_.applyBaseColorTransform && m.baseColorTexture &&
            m.baseColorTexture->transform) {
            const glm::dmat3 b = m.baseColorTexture->uvTransform;
            if (m.normalTexture) {
                if (std::abs(glm::determinant(b)) < 1e-300)
                    return fail(path + ".pbrMetallicRoughness.baseColorTexture",
                                "KHR_texture_transform is not invertible (a zero scale), so "
                                "the normal texture's UVs cannot be kept");
                m.normalTexture->uvTransform = m.normalTexture->uvTransform * glm::inverse(b);
            }
            m.baseColorTexture->uvTransform = glm::dmat3(1.0);
        }
        if (m.baseColorTexture && m.baseColorTexture->texCoord != 0)
            note(path + ": the base-colour texture uses TEXCOORD_" +
                 std::to_string(m.baseColorTexture->texCoord) + ", which becomes the mesh UVs");
    }
    const size_t index = out_.materials.size();
    out_.materials.push_back(std::move(m));
    materials_[gltfMaterial] = index;
    return index;
}

// Union-find over vertex indices: triangles that share a vertex are one group.
std::vector<uint32_t> connectedGroups(const std::vector<uint32_t>& indices, size_t vertices) {
    std::vector<uint32_t> parent(vertices);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t a = find(indices[t]), b = find(indices[t + 1]), c = find(indices[t + 2]);
        parent[b] = a;
        parent[c] = a;
    }
    std::vector<uint32_t> id(vertices, std::numeric_limits<uint32_t>::max());
    std::vector<uint32_t> groups(indices.size() / 3);
    uint32_t next = 0;
    for (size_t t = 0; t < groups.size(); ++t) {
        const uint32_t root = find(indices[3 * t]);
        if (id[root] == std::numeric_limits<uint32_t>::max()) id[root] = next++;
        groups[t] = id[root];
    }
    return groups;
}

Result<BuiltPrimitive> Converter::buildPrimitive(size_t meshIndex, size_t primIndex,
                                                 const std::vector<double>& weights) {
    const auto key = std::make_tuple(meshIndex, primIndex, weights);
    if (auto it = built_.find(key); it != built_.end()) return it->second;

    const tinygltf::Mesh& gmesh = model_.meshes.at(meshIndex);
    const tinygltf::Primitive& prim = gmesh.primitives.at(primIndex);
    const std::string where = idx("meshes", meshIndex) +
                              (gmesh.name.empty() ? "" : " (\"" + gmesh.name + "\")") + "." +
                              idx("primitives", primIndex);
    BuiltPrimitive built;

    const int mode = prim.mode < 0 ? kModeTriangles : prim.mode;
    if (mode != kModeTriangles && mode != kModeTriangleStrip && mode != kModeTriangleFan) {
        const std::string why = std::string("mode ") + modeName(mode) + " (" +
                                std::to_string(mode) +
                                ") is not supported: texmap draws triangles only (TRIANGLES, "
                                "TRIANGLE_STRIP, TRIANGLE_FAN)";
        if (!options_.skipNonTriangles) return fail(where, why);
        note(where + ": " + why + "; skipped");
        built_[key] = built;
        return built;
    }
    auto attribute = [&](const std::string& name) -> int {
        auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    if (prim.extensions.count("KHR_draco_mesh_compression")) {
        // Only reached when the extension is merely used: the uncompressed fallback must exist.
        const int p = attribute("POSITION");
        if (p < 0 || (model_.accessors.at(size_t(p)).bufferView < 0 &&
                      !model_.accessors.at(size_t(p)).sparse.isSparse))
            return fail(where,
                        "is compressed with KHR_draco_mesh_compression, which is not "
                        "supported, and has no uncompressed fallback");
    }
    const int positionAccessor = attribute("POSITION");
    if (positionAccessor < 0) {
        // §3.7.2: "When positions are not specified, client implementations SHOULD skip
        // primitive's rendering".
        note(where + ": no POSITION attribute: skipped");
        built_[key] = built;
        return built;
    }

    TEXMAP_TRY_ASSIGN(const size_t materialIndex, material(prim.material));
    const GltfMaterial& mat = out_.materials[materialIndex];
    const int uvSet = mat.baseColorTexture ? mat.baseColorTexture->texCoord : 0;
    const std::string uvName = "TEXCOORD_" + std::to_string(uvSet);

    const std::string attrs = where + ".attributes.";
    TEXMAP_TRY_ASSIGN(Values positions,
                      readAttribute(positionAccessor, attrs + "POSITION", "POSITION", false));
    const size_t n = positions.count;
    auto sameCount = [&](const Values& v, const std::string& name) -> Status {
        if (v.count != n)
            return fail(attrs + name, "has " + std::to_string(v.count) +
                                          " elements but POSITION has " + std::to_string(n) +
                                          " (glTF 2.0 §3.7.2: all attributes have the same "
                                          "count)");
        return Ok{};
    };
    std::optional<Values> normals, uvs, tangents;
    if (int a = attribute("NORMAL"); a >= 0) {
        TEXMAP_TRY_ASSIGN(normals, readAttribute(a, attrs + "NORMAL", "NORMAL", false));
        TEXMAP_TRY(sameCount(*normals, "NORMAL"));
    }
    if (int a = attribute(uvName); a >= 0) {
        TEXMAP_TRY_ASSIGN(uvs, readAttribute(a, attrs + uvName, "TEXCOORD", false));
        TEXMAP_TRY(sameCount(*uvs, uvName));
    }
    if (int a = attribute("TANGENT"); a >= 0 && normals) {
        // Without normals the spec ignores tangents (§3.7.2).
        TEXMAP_TRY_ASSIGN(tangents, readAttribute(a, attrs + "TANGENT", "TANGENT", false));
        TEXMAP_TRY(sameCount(*tangents, "TANGENT"));
    }

    // Morph targets with the instance's weights (§3.7.2, Morph Targets): A' = A + sum_m w_m dA_m.
    if (!prim.targets.empty()) {
        if (!weights.empty() && weights.size() != prim.targets.size())
            return fail(where, std::to_string(prim.targets.size()) + " morph targets but " +
                                   std::to_string(weights.size()) + " weights");
        for (size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) {
            const double w = weights[t];
            if (w == 0.0) continue;
            for (const auto& [name, acc] : prim.targets[t]) {
                const std::string at = where + ".targets[" + std::to_string(t) + "]." + name;
                if (!prim.attributes.count(name))
                    return fail(
                        at,
                        "is not an attribute of the primitive (glTF 2.0 §3.7.2, Morph Targets)");
                Values* base = name == "POSITION"  ? &positions
                               : name == "NORMAL"  ? (normals ? &*normals : nullptr)
                               : name == "TANGENT" ? (tangents ? &*tangents : nullptr)
                               : name == uvName    ? (uvs ? &*uvs : nullptr)
                                                   : nullptr;
                if (!base) continue;  // an attribute texmap does not keep
                TEXMAP_TRY_ASSIGN(Values d,
                                  readAttribute(acc, at, name == uvName ? "TEXCOORD" : name, true));
                TEXMAP_TRY(sameCount(d, "targets[" + std::to_string(t) + "]." + name));
                const int comps = std::min(d.components, base->components);  // no tangent w
                for (size_t i = 0; i < n; ++i)
                    for (int c = 0; c < comps; ++c)
                        base->v[i * size_t(base->components) + size_t(c)] += w * d.at(i, c);
            }
        }
    }

    auto mesh = std::make_shared<Mesh>();
    mesh->name = file_ + " " + where;
    mesh->positions.resize(n);
    for (size_t i = 0; i < n; ++i)
        mesh->positions[i] = glm::vec3(positions.at(i, 0), positions.at(i, 1), positions.at(i, 2));
    for (const glm::vec3& p : mesh->positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return fail(attrs + "POSITION", "a position overflows float32");
    if (normals) {
        mesh->normals.resize(n);
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 v(normals->at(i, 0), normals->at(i, 1), normals->at(i, 2));
            const double len = glm::length(v);
            if (!(len > 1e-12))
                return fail(attrs + "NORMAL",
                            "vertex " + std::to_string(i) + " has a zero-length normal");
            mesh->normals[i] = glm::vec3(v / len);
        }
    }
    mesh->uvs.assign(n, glm::vec2(0.0f));
    if (uvs) {
        for (size_t i = 0; i < n; ++i) mesh->uvs[i] = glm::vec2(uvs->at(i, 0), uvs->at(i, 1));
    } else {
        built.uvsMissing = true;
        if (mat.baseColorTexture || mat.normalTexture)
            note(where + ": no " + uvName + " although its material has a texture: UVs are 0");
    }
    if (tangents) {
        mesh->tangents.resize(n);
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 v(tangents->at(i, 0), tangents->at(i, 1), tangents->at(i, 2));
            const double len = glm::length(v), w = tangents->at(i, 3);
            if (!(len > 1e-12))
                return fail(attrs + "TANGENT",
                            "vertex " + std::to_string(i) + " has a zero-length tangent");
            if (std::abs(std::abs(w) - 1.0) > 1e-3)
                return fail(attrs + "TANGENT", "vertex " + std::to_string(i) + ": w = " + num(w) +
                                                   " is not +1 or -1 (glTF 2.0 §3.7.2)");
            mesh->tangents[i] = glm::vec4(glm::vec3(v / len), w < 0.0 ? -1.0f : 1.0f);
        }
    }

    // Connectivity (§3.7.2, "Topology and Connectivity").
    std::vector<uint32_t> vertices;
    if (prim.indices >= 0) {
        TEXMAP_TRY_ASSIGN(vertices, readIndices(prim.indices, where + ".indices", n));
    } else {
        vertices.resize(n);
        std::iota(vertices.begin(), vertices.end(), 0u);
    }
    const size_t v = vertices.size();
    if (mode == kModeTriangles && v % 3 != 0)
        return fail(where,
                    "TRIANGLES need a multiple of 3 vertices (got " + std::to_string(v) + ")");
    if (mode != kModeTriangles && v < 3)
        return fail(where, std::string(modeName(mode)) + " needs at least 3 vertices (got " +
                               std::to_string(v) + ")");
    const size_t triangles = mode == kModeTriangles ? v / 3 : v - 2;
    if (triangles > options_.maxTriangles - std::min(triangles_, options_.maxTriangles))
        return fail(where, "the model exceeds the loader's limit of " +
                               std::to_string(options_.maxTriangles) + " triangles");
    triangles_ += triangles;
    std::vector<uint32_t>& tri = mesh->indices;
    tri.reserve(3 * triangles);
    if (mode == kModeTriangles) {
        tri = vertices;
    } else if (mode == kModeTriangleStrip) {
        for (size_t i = 0; i + 2 < v; ++i)  // p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}
            tri.insert(tri.end(), {vertices[i], vertices[i + 1 + i % 2], vertices[i + 2 - i % 2]});
    } else {
        for (size_t i = 0; i + 2 < v; ++i)  // p_i = {v_{i+1}, v_{i+2}, v_0}
            tri.insert(tri.end(), {vertices[i + 1], vertices[i + 2], vertices[0]});
    }
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
        if (a == b || b == c || a == c) ++built.degenerateTriangles;
    }

    if (!normals) {
        // Implicit flat normals (§3.7.2): one vertex per corner, the face normal in double.
        built.normalsComputed = true;
        Mesh flat;
        flat.name = mesh->name;
        flat.positions.reserve(3 * triangles);
        flat.normals.reserve(3 * triangles);
        flat.uvs.reserve(3 * triangles);
        for (size_t t = 0; t < triangles; ++t) {
            const glm::dvec3 p0(mesh->positions[tri[3 * t]]), p1(mesh->positions[tri[3 * t + 1]]),
                p2(mesh->positions[tri[3 * t + 2]]);
            const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
            const double len = glm::length(c);
            // A zero-area triangle covers no pixel; any unit normal will do.
            const glm::vec3 normal = len > 0.0 ? glm::vec3(c / len) : glm::vec3(0.0f, 0.0f, 1.0f);
            for (int k = 0; k < 3; ++k) {
                const uint32_t src = tri[3 * t + size_t(k)];
                flat.positions.push_back(mesh->positions[src]);
                flat.normals.push_back(normal);
                flat.uvs.push_back(mesh->uvs[src]);
            }
        }
        flat.indices.resize(3 * triangles);
        std::iota(flat.indices.begin(), flat.indices.end(), 0u);
        *mesh = std::move(flat);
    }

    // The base-colour texture's KHR_texture_transform, baked (an affine map commutes with the
    // barycentric interpolation of UVs).
    if (options_.applyBaseColorTransform && mat.baseColorTexture &&
        mat.baseColorTexture->transform) {
        const glm::dmat3 m = mat.baseColorTexture->transform->matrix();
        for (glm::vec2& uv : mesh->uvs) uv = glm::vec2(m * glm::dvec3(uv, 1.0));
    }

    // Morph weights and texture transforms can push finite inputs past float32's range.
    auto finite = [](const auto& values) {
        for (const auto& e : values)
            for (int c = 0; c < e.length(); ++c)
                if (!std::isfinite(e[c])) return false;
        return true;
    };
    if (!finite(mesh->positions) || !finite(mesh->normals) || !finite(mesh->uvs) ||
        !finite(mesh->tangents))
        return fail(where,
                    "morph targets or KHR_texture_transform make a vertex attribute "
                    "overflow float32");

    mesh->groups = connectedGroups(mesh->indices, mesh->positions.size());
    built.mesh = std::move(mesh);
    built_[key] = built;
    return built;
}

Status Converter::traverse(const std::vector<size_t>& roots,
                           const std::vector<glm::dmat4>& rootParents) {
    // Iterative depth-first walk; the hierarchy was checked to be a forest.
    std::vector<std::pair<size_t, glm::dmat4>> stack;
    for (size_t r = roots.size(); r-- > 0;) stack.emplace_back(roots[r], rootParents[r]);
    bool skinNoted = false;
    while (!stack.empty()) {
        auto [n, parent] = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = model_.nodes[n];
        TEXMAP_TRY_ASSIGN(const glm::dmat4 local, localTransform(n));
        const glm::dmat4 world = parent * local;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(world[c][r]))
                    return fail(idx("nodes", n), "the world transform overflows (not finite)");
        if (node.mesh >= 0) {
            const size_t m = size_t(node.mesh);
            const tinygltf::Mesh& mesh = model_.meshes.at(m);
            // Instance weights: the node's, else the mesh's (§3.7.4 "Morph Targets").
            std::vector<double> weights = !node.weights.empty() ? node.weights : mesh.weights;
            if (std::all_of(weights.begin(), weights.end(), [](double w) { return w == 0.0; }))
                weights.clear();  // all zero: the base shape, shared with other instances
            if (node.skin >= 0 && !skinNoted) {
                note(
                    "skins are not applied: skinned meshes are drawn in their bind pose with the "
                    "node transform");
                skinNoted = true;
            }
            for (size_t p = 0; p < mesh.primitives.size(); ++p) {
                TEXMAP_TRY_ASSIGN(const BuiltPrimitive built, buildPrimitive(m, p, weights));
                if (!built.mesh) continue;
                GltfPrimitive out;
                out.mesh = built.mesh;
                out.model = world;
                out.material = materials_.at(mesh.primitives[p].material);
                out.node = n;
                out.meshIndex = m;
                out.primitiveIndex = p;
                out.mirrored = glm::determinant(world) < 0.0;
                out.normalsComputed = built.normalsComputed;
                out.uvsMissing = built.uvsMissing;
                out.degenerateTriangles = built.degenerateTriangles;
                out_.primitives.push_back(std::move(out));
            }
        }
        if (node.camera >= 0) {
            const size_t c = size_t(node.camera);
            const tinygltf::Camera& cam = model_.cameras.at(c);
            if (cam.type == "perspective") {
                GltfCamera out;
                out.name = cam.name;
                out.camera = c;
                out.node = n;
                out.yfov = cam.perspective.yfov;
                if (cam.perspective.aspectRatio > 0.0)
                    out.aspectRatio = cam.perspective.aspectRatio;
                out.znear = cam.perspective.znear;
                if (cam.perspective.zfar > 0.0) out.zfar = cam.perspective.zfar;
                out.world = world;
                out_.cameras.push_back(std::move(out));
            } else {
                note(idx("cameras", c) + " (on " + idx("nodes", n) + ") is " + cam.type +
                     ": not supported, left out");
            }
        }
        for (size_t k = node.children.size(); k-- > 0;)
            stack.emplace_back(size_t(node.children[k]), world);
    }
    return Ok{};
}

Status Converter::run() {
    const size_t nodeCount = model_.nodes.size();
    // §3.5.2: the nodes form disjoint strict trees. Each node has at most one parent...
    std::vector<int64_t> parent(nodeCount, -1);
    for (size_t i = 0; i < nodeCount; ++i)
        for (int c : model_.nodes[i].children) {
            if (c < 0 || size_t(c) >= nodeCount)
                return fail(idx("nodes", i) + ".children",
                            "node " + std::to_string(c) + " does not exist");
            if (size_t(c) == i)
                return fail(idx("nodes", i) + ".children",
                            "the node is its own child (a cycle in the node hierarchy)");
            if (parent[size_t(c)] >= 0)
                return fail(idx("nodes", size_t(c)),
                            "has two parents, " + idx("nodes", size_t(parent[size_t(c)])) +
                                " and " + idx("nodes", i) +
                                " (glTF 2.0 §3.5.2: the node hierarchy is a set of disjoint "
                                "trees)");
            parent[size_t(c)] = int64_t(i);
        }
    // ...and following parents never comes back (no cycle): colour walks, each node visited once.
    std::vector<uint8_t> state(nodeCount, 0);  // 0 new, 1 on the current walk, 2 done
    for (size_t i = 0; i < nodeCount; ++i) {
        std::vector<size_t> walk;
        int64_t k = int64_t(i);
        while (k >= 0 && state[size_t(k)] == 0) {
            state[size_t(k)] = 1;
            walk.push_back(size_t(k));
            k = parent[size_t(k)];
        }
        if (k >= 0 && state[size_t(k)] == 1) {
            std::string cycle = idx("nodes", size_t(k));
            for (int64_t j = parent[size_t(k)]; j != k && j >= 0; j = parent[size_t(j)])
                cycle += " <- " + idx("nodes", size_t(j));
            return fail(idx("nodes", size_t(k)), "the node hierarchy has a cycle (" + cycle +
                                                     " <- " + idx("nodes", size_t(k)) + ")");
        }
        for (size_t w : walk) state[w] = 2;
    }

    // The roots to draw.
    std::vector<size_t> roots;
    std::vector<glm::dmat4> rootParents;
    int scene = options_.scene >= 0 ? options_.scene : model_.defaultScene;
    if (scene < 0 && !model_.scenes.empty()) {
        scene = 0;
        note("the file names no default scene: scenes[0] is used");
    }
    out_.scene = scene;
    if (scene >= 0) {
        const tinygltf::Scene& s = model_.scenes.at(size_t(scene));
        for (int r : s.nodes) {
            if (parent[size_t(r)] >= 0)
                return fail(idx("scenes", size_t(scene)) + ".nodes",
                            idx("nodes", size_t(r)) + " is not a root node (it is a child of " +
                                idx("nodes", size_t(parent[size_t(r)])) + ")");
            roots.push_back(size_t(r));
        }
    } else {
        for (size_t i = 0; i < nodeCount; ++i)
            if (parent[i] < 0) roots.push_back(i);
        note("the file has no scenes: all " + std::to_string(roots.size()) +
             " root nodes are drawn");
    }
    rootParents.assign(roots.size(), glm::dmat4(1.0));

    if (!options_.node.empty()) {
        std::vector<size_t> matches;
        for (size_t i = 0; i < nodeCount; ++i)
            if (model_.nodes[i].name == options_.node) matches.push_back(i);
        if (matches.empty()) {
            std::string names;
            size_t listed = 0;
            for (size_t i = 0; i < nodeCount && listed < 12; ++i)
                if (!model_.nodes[i].name.empty()) {
                    names += (listed++ ? ", \"" : "\"") + model_.nodes[i].name + "\"";
                }
            return fail("nodes",
                        "no node is named \"" + options_.node + "\"" +
                            (names.empty() ? " (no node has a name)" : " (names: " + names + ")"));
        }
        if (matches.size() > 1)
            return fail("nodes", "the name \"" + options_.node + "\" is ambiguous: " +
                                     idx("nodes", matches[0]) + " and " + idx("nodes", matches[1]));
        // Place the subtree where it is in the whole hierarchy.
        glm::dmat4 above(1.0);
        for (int64_t p = parent[matches[0]]; p >= 0; p = parent[size_t(p)]) {
            TEXMAP_TRY_ASSIGN(const glm::dmat4 local, localTransform(size_t(p)));
            above = local * above;
        }
        roots = {matches[0]};
        rootParents = {above};
    }

    TEXMAP_TRY(traverse(roots, rootParents));
    if (out_.primitives.empty())
        return fail(options_.node.empty()
                        ? (scene >= 0 ? idx("scenes", size_t(scene)) : std::string("nodes"))
                        : "nodes \"" + options_.node + "\"",
                    "nothing to draw: no triangle mesh primitives in the loaded nodes");

    noteUntexturedWithoutUvs();
    for (const std::string& e : model_.extensionsUsed)
        if (e != "KHR_texture_transform" && e != "KHR_mesh_quantization")
            note("extension " + e + " is used by the file but not supported: ignored");
    if (!model_.animations.empty())
        note(std::to_string(model_.animations.size()) +
             " animation(s) not applied: the static pose is drawn");
    return Ok{};
}

}  // namespace

size_t GltfModel::vertexCount() const {
    size_t n = 0;
    for (const GltfPrimitive& p : primitives) n += p.mesh->positions.size();
    return n;
}

size_t GltfModel::triangleCount() const {
    size_t n = 0;
    for (const GltfPrimitive& p : primitives) n += p.mesh->triangleCount();
    return n;
}

Result<GltfModel> parseGltfModel(std::span<const uint8_t> bytes, const std::string& name,
                                 const GltfLoadOptions& options) {
    GltfModel result;
    result.path = name;
    if (bytes.size() > kMaxFileBytes) return makeError(name + ": larger than 2 GiB");
    const bool glb = bytes.size() >= 4 && readU32(bytes.data()) == kGlbMagic;

    // 1-2. Container and JSON.
    std::string jsonText;
    std::string jsonName = name;
    GlbLayout layout;
    if (glb) {
        TEXMAP_TRY_ASSIGN(layout, checkGlb(bytes, name, result.notes));
        jsonText.assign(reinterpret_cast<const char*>(bytes.data()) + layout.jsonOffset,
                        layout.jsonLength);
        jsonName = name + " (JSON chunk)";
    } else {
        if (bytes.size() >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF)
            return makeError(name +
                             ": starts with a UTF-8 byte order mark, which glTF JSON must "
                             "not have");
        jsonText.assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }
    TEXMAP_TRY_ASSIGN(const json doc, parseJson(jsonText, jsonName));

    // 3. Schema.
    TEXMAP_TRY(SchemaCheck(doc, name, glb, options).run());

    // 4. TinyGLTF: buffers and image bytes.
    LoadContext ctx;
    ctx.allowExternal = options.allowExternalFiles;
    {
        std::error_code ec;
        fs::path dir = fs::absolute(fs::path(name), ec).parent_path().lexically_normal();
        ctx.baseDir = dir.string();
        while (ctx.baseDir.size() > 1 && ctx.baseDir.back() == '/') ctx.baseDir.pop_back();
        if (ctx.baseDir.empty()) ctx.baseDir = ".";
    }
    TEXMAP_TRY(checkBufferSources(doc, name, ctx.baseDir));
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keepEncodedImage, &ctx);
    loader.SetFsCallbacks(
        tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &ctx});
    tinygltf::Model model;
    std::string err, warn;
    bool loaded = false;
    try {
        if (glb) {
            std::vector<uint8_t> patched;
            const uint8_t* data = bytes.data();
            if (layout.patched) {
                patched.assign(bytes.begin(), bytes.begin() + std::ptrdiff_t(layout.length));
                const uint32_t length = uint32_t(layout.length);
                std::memcpy(patched.data() + 8, &length, 4);
                data = patched.data();
            }
            loaded = loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(layout.length),
                                                 ctx.baseDir);
        } else {
            loaded = loader.LoadASCIIFromString(&model, &err, &warn, jsonText.data(),
                                                unsigned(jsonText.size()), ctx.baseDir);
        }
    } catch (const std::exception& e) {
        err = e.what();
        loaded = false;
    }
    if (!loaded)
        return makeError(name + ": " + clip(err.empty() ? "TinyGLTF could not load it" : err));

    // 5. Conversion.
    try {
        TEXMAP_TRY(Converter(name, doc, model, ctx, options, result).run());
    } catch (const std::out_of_range& e) {
        // Indices are checked before use; this only guards the checks' own oversights.
        return makeError(name + ": internal index check failed: " + std::string(e.what()));
    }
    return result;
}

Result<GltfModel> loadGltfModel(const std::string& path, const GltfLoadOptions& options) {
    if (auto why = unreadableFileReason(path)) return makeError(path + ": " + *why);
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec) return makeError(path + ": cannot read: " + ec.message());
    if (size > kMaxFileBytes) return makeError(path + ": larger than 2 GiB");
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    std::ifstream in(path, std::ios::binary);
    if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
        return makeError(path + ": cannot read");
    return parseGltfModel(bytes, path, options);
}

Camera texmapCamera(const GltfCamera& c, double farWhenInfinite) {
    Camera cam;
    cam.position = glm::dvec3(c.world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dvec3 forward =
        glm::normalize(glm::dvec3(c.world * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
    cam.target = cam.position + forward;
    cam.up = glm::normalize(glm::dvec3(c.world * glm::dvec4(0.0, 1.0, 0.0, 0.0)));
    cam.fovYDegrees = glm::degrees(c.yfov);
    cam.nearPlane = c.znear;
    cam.farPlane = c.zfar.value_or(farWhenInfinite);
    return cam;
}

}  // namespace texmap
