// What a scene uses, derived from its contents. The renderer creates only the pipelines,
// resources and shader variants named here; `texmap explain` prints both sides.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>

namespace texmap {

struct SceneFeatures {
    // Surface pipelines: material kind -> the specialization values (variants) in use.
    std::map<std::string, std::set<uint32_t>> surfaceVariants;
    bool environmentImage = false;  // latitude-longitude background image
    bool textures2D = false;        // image materials (later issues)
    bool textures3D = false;        // volume materials, baked noise
    bool cubeMaps = false;          // environment mapping
    bool noiseTables = false;       // Perlin gradient and permutation tables
    bool tessellation = false;      // displacement mapping
};

}  // namespace texmap
