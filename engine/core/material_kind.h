// A material kind: how it is read from a scene, packed for the GPU, and what it needs.
// Kinds are listed in materials/material_kinds.cpp; the scene loader only looks them up, so adding
// a kind adds a file here, one in shaders/materials/ and one in engine/reference/materials.cpp (one
// table entry).
#pragma once

#include <glm/glm.hpp>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "../../shaders/shared/gpu_types.h"
#include "features.h"
#include "json_reader.h"

namespace texmap {

// A parsed, validated material: named parameters in double precision, read by the GPU packer and
// independently by the CPU reference.
struct MaterialDesc {
    std::string kind;
    std::string name;  // the key in "materials", or "objects[i].material"
    std::map<std::string, double> scalars;
    std::map<std::string, glm::dvec3> vectors;  // colours are linear RGB
    std::map<std::string, std::string> options;

    double scalar(const std::string& key) const { return scalars.at(key); }
    glm::dvec3 vector(const std::string& key) const { return vectors.at(key); }
    const std::string& option(const std::string& key) const { return options.at(key); }
};

class MaterialKind {
  public:
    virtual ~MaterialKind() = default;
    virtual std::string_view name() const = 0;
    // `reader` is the material's JSON object; "kind" has been read already.
    virtual Result<MaterialDesc> parse(const JsonReader& reader) const = 0;
    virtual gpu::MaterialParams pack(const MaterialDesc& material) const = 0;
    // The value of the surface shader's specialization constant 0 (the variant).
    virtual uint32_t variant(const MaterialDesc&) const { return 0; }
    virtual std::string variantName(uint32_t variant) const { return std::to_string(variant); }
    // Preprocessor defines a variant needs besides its specialization constant: for variants
    // whose descriptor interface differs (a variant that samples a baked texture declares it).
    virtual std::map<std::string, std::string> shaderDefines(uint32_t) const { return {}; }
    // Beyond its surface pipeline, what the material needs (textures, tables, ...).
    virtual void addFeatures(const MaterialDesc&, SceneFeatures&) const {}
};

const MaterialKind* findMaterialKind(std::string_view name);
std::vector<const MaterialKind*> allMaterialKinds();

}  // namespace texmap
