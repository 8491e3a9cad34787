// Shared by materials that blend two colours: reads "colors": [c0, c1].
#pragma once

#include "../material_kind.h"

namespace texmap {

inline Status readTwoColors(const JsonReader& r, MaterialDesc& m) {
    if (!r.has("colors")) return r.errorAt("colors", "missing (two colours, [c0, c1])");
    JsonReader colors = r.child("colors");
    if (!colors.json().is_array() || colors.size() != 2)
        return colors.error("expected two colours, [c0, c1]");
    for (size_t i = 0; i < 2; ++i) {
        TEXMAP_TRY_ASSIGN(m.vectors[i == 0 ? "color0" : "color1"], colors.element(i).asColor());
    }
    return Ok{};
}

}  // namespace texmap
