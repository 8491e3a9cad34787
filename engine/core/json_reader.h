// Typed, path-aware reads from a JSON document: every failure names the file and the key path
// ("scene.json: objects[2].material.width: expected a number"), and unknown keys are rejected so
// that a typo does not silently fall back to a default.
#pragma once

#include <glm/glm.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "result.h"

namespace texmap {

class JsonReader {
  public:
    JsonReader(const nlohmann::json& value, std::string file, std::string path)
        : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

    const nlohmann::json& json() const { return *value_; }
    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }

    bool has(const char* key) const;
    JsonReader child(const char* key) const;
    JsonReader element(size_t index) const;
    size_t size() const { return value_->size(); }

    // "file: path.key: message"
    Error error(const std::string& message) const;
    Error errorAt(const char* key, const std::string& message) const;

    Status requireObject() const;
    Status requireArray() const;
    // Fails on any key outside `known`.
    Status allowOnlyKeys(std::initializer_list<const char*> known) const;

    Result<double> number(const char* key) const;
    Result<double> number(const char* key, double fallback) const;
    Result<int> integer(const char* key, int fallback, int min, int max) const;
    Result<std::string> string(const char* key) const;
    Result<std::string> string(const char* key, const std::string& fallback) const;
    Result<bool> boolean(const char* key, bool fallback) const;
    Result<glm::dvec3> vec3(const char* key) const;
    Result<glm::dvec3> vec3(const char* key, glm::dvec3 fallback) const;
    // A colour: [r, g, b] in linear RGB, or "#rrggbb" in sRGB (decoded to linear).
    Result<glm::dvec3> color(const char* key) const;
    Result<glm::dvec3> color(const char* key, glm::dvec3 fallback) const;
    // This value as [x, y, z] / as a colour.
    Result<glm::dvec3> asVec3() const;
    Result<glm::dvec3> asColor() const;
    // One of `choices`; the error lists them.
    Result<std::string> choice(const char* key, std::initializer_list<const char*> choices,
                               const char* fallback = nullptr) const;

  private:
    std::string keyPath(const char* key) const;
    const nlohmann::json* value_;
    std::string file_;
    std::string path_;
};

// Decodes one sRGB-encoded channel in [0,1] to linear (IEC 61966-2-1).
double srgbToLinear(double encoded);
// Encodes linear [0,1] to sRGB (IEC 61966-2-1).
double linearToSrgb(double linear);

}  // namespace texmap
