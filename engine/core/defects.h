// Deliberate defects that tests inject into the GPU side only (a shader define or a host-side
// change the renderer makes), never into the CPU reference, to prove that the comparison with the
// reference fails when the GPU is wrong. Each bound rule of the comparison is hit by at least one
// of them (tests/sabotage_test.cpp). Later features add theirs to this list.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace texmap {

struct DefectInfo {
    const char* name;    // as given to RendererOptions::defects and `texmap render --defect`
    const char* define;  // the shader define it sets (TEXMAP_DEFECT_...), or "" for host defects
    const char* what;    // what goes wrong
    // The define's value: "1", or a graded defect's size (the sensitivity sweep,
    // docs/sensitivity.md), e.g. the texels of a uv shift.
    const char* value = "1";
};

const std::vector<DefectInfo>& allDefects();
const DefectInfo* findDefect(const std::string& name);

// The defects a GPU render injects; empty outside tests.
using DefectSet = std::set<std::string>;

inline bool hasDefect(const DefectSet& defects, const char* name) {
    return defects.count(name) != 0;
}

}  // namespace texmap
