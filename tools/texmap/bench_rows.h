// The rows of `texmap bench frames`: each a scene of assets/scenes/bench/ (with --set overrides)
// and the glmark2 benchmark that draws the same thing. Shared with tests/bench_scenes_test.cpp,
// which compares every row's scene with the CPU reference.
#pragma once

#include <string>
#include <vector>

namespace texmap::cli {

// One row: a texmap scene (with overrides) and the glmark2 benchmark drawing the same thing.
struct Row {
    const char* name;
    const char* file;  // in assets/scenes/bench/
    std::vector<std::string> overrides;
    const char* glmark2;  // -b argument, without the duration
};

inline std::vector<Row> benchRows() {
    const std::string gouraud =
        "materials.shaded={\"kind\": \"stripes\", \"width\": 1, \"colors\": [\"#0000ff\", "
        "\"#0000ff\"], \"shading\": \"gouraud\"}";
    const std::string pointLight =
        "lights.0={\"type\": \"point\", \"position\": [20, 20, 13.732], \"intensity\": 800}";
    const std::string height =
        "materials.bumped.bump={\"source\": \"height\", \"file\": "
        "\"../../textures/bump_domes_height.png\", \"strength\": 0.04}";
    return {
        {"texture nearest",
         "cube_texture.json",
         {"materials.crate.filter=nearest", "materials.crate.mipmaps=false"},
         "texture:texture-filter=nearest"},
        {"texture linear",
         "cube_texture.json",
         {"materials.crate.filter=bilinear", "materials.crate.mipmaps=false"},
         "texture:texture-filter=linear"},
        {"texture mipmap", "cube_texture.json", {}, "texture:texture-filter=mipmap"},
        {"bump normal map", "cube_bump.json", {}, "bump:bump-render=normals"},
        {"bump height map", "cube_bump.json", {height}, "bump:bump-render=height"},
        {"shading gouraud", "sphere_shading.json", {gouraud}, "shading:shading=gouraud"},
        {"shading phong", "sphere_shading.json", {pointLight}, "shading:shading=phong"},
        {"shading blinn-phong-inf", "sphere_shading.json", {}, "shading:shading=blinn-phong-inf"},
        {"empty (clear only)", "empty.json", {}, "clear"},
    };
}

}  // namespace texmap::cli
