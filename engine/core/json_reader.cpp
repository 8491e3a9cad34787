#include "json_reader.h"

#include <cmath>

namespace texmap {

namespace {
const char* typeName(const nlohmann::json& v) {
    return v.type_name();
}
}  // namespace

double srgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double c) {
    if (!(c > 0.0)) return 0.0;  // also maps NaN to 0
    if (c >= 1.0) return 1.0;
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

std::string JsonReader::keyPath(const char* key) const {
    return path_.empty() ? std::string(key) : path_ + "." + key;
}

bool JsonReader::has(const char* key) const {
    return value_->is_object() && value_->contains(key);
}

JsonReader JsonReader::child(const char* key) const {
    return JsonReader(value_->at(key), file_, keyPath(key));
}

JsonReader JsonReader::element(size_t index) const {
    return JsonReader(value_->at(index), file_, path_ + "[" + std::to_string(index) + "]");
}

Error JsonReader::error(const std::string& message) const {
    return makeError(file_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " +
                     message);
}

Error JsonReader::errorAt(const char* key, const std::string& message) const {
    return makeError(file_ + ": " + keyPath(key) + ": " + message);
}

Status JsonReader::requireObject() const {
    if (!value_->is_object())
        return error(std::string("expected an object, got ") + typeName(*value_));
    return Ok{};
}

Status JsonReader::requireArray() const {
    if (!value_->is_array())
        return error(std::string("expected an array, got ") + typeName(*value_));
    return Ok{};
}

Status JsonReader::allowOnlyKeys(std::initializer_list<const char*> known) const {
    TEXMAP_TRY(requireObject());
    for (const auto& item : value_->items()) {
        bool found = false;
        for (const char* k : known) found = found || item.key() == k;
        if (!found) {
            std::string list;
            for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
            return errorAt(item.key().c_str(), "unknown key (known keys here: " + list + ")");
        }
    }
    return Ok{};
}

Result<double> JsonReader::number(const char* key) const {
    if (!has(key)) return errorAt(key, "missing (a number is required)");
    const auto& v = value_->at(key);
    if (!v.is_number()) return errorAt(key, std::string("expected a number, got ") + typeName(v));
    double d = v.get<double>();
    if (!std::isfinite(d)) return errorAt(key, "must be finite");
    return d;
}

Result<double> JsonReader::number(const char* key, double fallback) const {
    if (!has(key)) return fallback;
    return number(key);
}

Result<int> JsonReader::integer(const char* key, int fallback, int min, int max) const {
    if (!has(key)) return fallback;
    const auto& v = value_->at(key);
    if (!v.is_number_integer())
        return errorAt(key, std::string("expected an integer, got ") + typeName(v));
    long long i = v.get<long long>();
    if (i < min || i > max)
        return errorAt(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                                "], got " + std::to_string(i));
    return static_cast<int>(i);
}

Result<std::string> JsonReader::string(const char* key) const {
    if (!has(key)) return errorAt(key, "missing (a string is required)");
    const auto& v = value_->at(key);
    if (!v.is_string()) return errorAt(key, std::string("expected a string, got ") + typeName(v));
    return v.get<std::string>();
}

Result<std::string> JsonReader::string(const char* key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    return string(key);
}

Result<bool> JsonReader::boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto& v = value_->at(key);
    if (!v.is_boolean())
        return errorAt(key, std::string("expected true or false, got ") + typeName(v));
    return v.get<bool>();
}

Result<glm::dvec3> JsonReader::asVec3() const {
    const auto& v = *value_;
    if (!v.is_array() || v.size() != 3) return error("expected an array of 3 numbers");
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!v[i].is_number()) return error("expected an array of 3 numbers");
        out[i] = v[i].get<double>();
        if (!std::isfinite(out[i])) return error("components must be finite");
    }
    return out;
}

Result<glm::dvec3> JsonReader::asColor() const {
    const auto& v = *value_;
    if (v.is_string()) {
        std::string s = v.get<std::string>();
        auto hex = [](char c) -> int {
            if (c >= '0' && c <= '9') return c - '0';
            if (c >= 'a' && c <= 'f') return c - 'a' + 10;
            if (c >= 'A' && c <= 'F') return c - 'A' + 10;
            return -1;
        };
        bool valid = s.size() == 7 && s[0] == '#';
        glm::dvec3 out;
        for (int i = 0; valid && i < 3; ++i) {
            int hi = hex(s[1 + 2 * i]), lo = hex(s[2 + 2 * i]);
            valid = hi >= 0 && lo >= 0;
            if (valid) out[i] = srgbToLinear((hi * 16 + lo) / 255.0);
        }
        if (!valid) return error("expected \"#rrggbb\" or [r, g, b], got \"" + s + "\"");
        return out;
    }
    if (!v.is_array()) return error("expected a colour, [r, g, b] (linear) or \"#rrggbb\" (sRGB)");
    auto c = asVec3();
    if (!c) return c.error();
    for (int i = 0; i < 3; ++i)
        if (c.value()[i] < 0) return error("colour components must be >= 0");
    return c;
}

Result<glm::dvec3> JsonReader::vec3(const char* key) const {
    if (!has(key)) return errorAt(key, "missing (an array of 3 numbers is required)");
    return child(key).asVec3();
}

Result<glm::dvec3> JsonReader::vec3(const char* key, glm::dvec3 fallback) const {
    if (!has(key)) return fallback;
    return vec3(key);
}

Result<glm::dvec3> JsonReader::color(const char* key) const {
    if (!has(key)) return errorAt(key, "missing (a colour [r,g,b] or \"#rrggbb\" is required)");
    return child(key).asColor();
}

Result<glm::dvec3> JsonReader::color(const char* key, glm::dvec3 fallback) const {
    if (!has(key)) return fallback;
    return color(key);
}

Result<std::string> JsonReader::choice(const char* key, std::initializer_list<const char*> choices,
                                       const char* fallback) const {
    std::string list;
    for (const char* c : choices) list += (list.empty() ? "" : " | ") + std::string(c);
    if (!has(key)) {
        if (fallback) return std::string(fallback);
        return errorAt(key, "missing (one of " + list + ")");
    }
    auto s = string(key);
    if (!s) return s.error();
    for (const char* c : choices)
        if (s.value() == c) return s;
    return errorAt(key, "unknown value \"" + s.value() + "\" (expected " + list + ")");
}

}  // namespace texmap
