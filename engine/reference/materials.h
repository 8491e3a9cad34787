// CPU evaluation of each material kind, written from the formulas in the kinds' header comments
// (engine/core/materials/<kind>.cpp), in double precision, independently of the GLSL.
// A new kind adds one albedo function, one region function and one entry in the table in
// materials.cpp.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/material_kind.h"
#include "core/result.h"

namespace texmap::reference {

// How one material kind is evaluated on the CPU.
struct MaterialEvaluator {
    std::string_view kind;  // MaterialDesc::kind
    struct Option {
        std::string name;
        std::vector<std::string> values;  // the values the evaluator understands
    };
    // Parameters the functions read, checked once before rendering.
    std::vector<std::string> scalars, vectors;
    std::vector<Option> options;
    // Albedo (linear RGB) at the object-space point.
    glm::dvec3 (*albedo)(const MaterialDesc& m, const glm::dvec3& objectPoint);
    // A small integer that changes wherever the albedo is discontinuous (constant across
    // regions where it is continuous).
    uint32_t (*region)(const MaterialDesc& m, const glm::dvec3& objectPoint);
};

// nullptr for an unknown kind.
const MaterialEvaluator* findMaterialEvaluator(std::string_view kind);

// An Error unless the kind is known and every parameter its evaluator reads is present (and,
// for options, has a value the evaluator understands).
Status checkMaterial(const MaterialDesc& m);

// Dispatch by m.kind. Preconditions: checkMaterial(m) succeeds; otherwise the albedo is NaN
// and the region 0 (render() checks first and returns an Error instead).
glm::dvec3 materialAlbedo(const MaterialDesc& m, const glm::dvec3& objectPoint);
uint32_t materialRegion(const MaterialDesc& m, const glm::dvec3& objectPoint);

// Folds a 64-bit integer (e.g. a cell index) into 32 bits; values less than 2^32 apart stay
// distinct.
uint32_t foldToUint32(int64_t value);
// A well-mixed 64-bit hash of a sequence of 64-bit values (order matters).
uint64_t hashValues(std::initializer_list<uint64_t> values);

}  // namespace texmap::reference
