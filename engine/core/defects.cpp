#include "defects.h"

namespace texmap {

const std::vector<DefectInfo>& allDefects() {
    static const std::vector<DefectInfo> list = {
        {"octave-clamp-off", "TEXMAP_DEFECT_OCTAVE_CLAMP_OFF",
         "the noise family keeps every octave whatever the pixel footprint (no antialiasing)"},
        {"background-u-shift", "TEXMAP_DEFECT_BACKGROUND_U_SHIFT",
         "the latitude-longitude background's u is shifted by 0.002"},
        {"wrong-wrap", "",
         "texture samplers use the wrong wrap mode (repeat and mirror swapped, clamp becomes "
         "repeat)"},
        {"nearest-for-trilinear", "", "texture samplers filter nearest where trilinear was asked"},
        {"lod-bias-plus-one", "", "texture samplers add 1 to the LOD bias"},
        {"lecture-no-half-texel", "TEXMAP_DEFECT_LECTURE_NO_HALF_TEXEL",
         "the lecture's bilinear lookup omits Vulkan's half-texel shift (the slide's x = u w)"},
        {"stripes-width-101", "TEXMAP_DEFECT_STRIPES_WIDTH_101", "stripes are 1% too wide"},
        {"bump-not-renormalized", "TEXMAP_DEFECT_BUMP_NOT_RENORMALIZED",
         "the bumped shading normal is not normalised again after the perturbation (longer than "
         "1: the diffuse and specular terms grow)"},
        {"bump-zero-unguarded", "TEXMAP_DEFECT_BUMP_ZERO_UNGUARDED",
         "a bumped normal of length zero is normalised anyway (NaN) instead of falling back to "
         "the geometric normal"},
        {"stripes-world-space", "TEXMAP_DEFECT_STRIPES_WORLD_SPACE",
         "stripes take their point through float32 world space and back (no camera-relative "
         "precision: an object far from the origin loses the fraction)"},
        {"hermite-for-quintic", "TEXMAP_DEFECT_HERMITE_FOR_QUINTIC",
         "the noise uses the Hermite weight where quintic was asked"},
        {"tiles-truncate", "TEXMAP_DEFECT_TILES_TRUNCATE",
         "tiles take the cell index by truncation toward zero instead of floor (wrong only at "
         "negative coordinates)"},
        {"seam-raw-derivative", "TEXMAP_DEFECT_SEAM_RAW_DERIVATIVE",
         "a mapped texture takes finite differences of the wrapped u (a seam of the coarsest "
         "mip where u jumps from 1 to 0)"},
        {"uv-affine", "TEXMAP_DEFECT_UV_AFFINE",
         "mesh UVs are interpolated linearly in screen space (noperspective) instead of "
         "perspective-correctly"},
        {"soup-drops-last-triangle", "",
         "the triangle soup (--soup) leaves out each mesh's last triangle"},
        {"soup-smoothed-normals", "",
         "the meshes feature averages the normals of vertices at the same position (a flat soup "
         "welded back into a smooth mesh)"},
        {"degenerate-repaired", "",
         "a triangle's repeated index is replaced by the next vertex (a naive repair), so "
         "zero-area triangles cover pixels"},
        {"world-space-float32", "",
         "vertex positions pass through float32 world space (no camera-relative drawing): 1e6 "
         "from the origin they snap to 1/16"},
        {"noise-offset-not-rebased", "",
         "the noise offset goes to the GPU as given, not reduced mod 256 (float32 loses the "
         "fraction at large offsets)"},
        {"displace-face-normal", "TEXMAP_DEFECT_DISPLACE_FACE_NORMAL",
         "displacement moves each triangle's copy of a shared vertex along that triangle's face "
         "normal instead of the shared vertex normal (neighbours pull apart: cracks)"},
        {"cull-every-mesh", "",
         "the surface pass culls back faces on every mesh, closed or not and wherever the "
         "camera is (an open mesh's far side and a closed mesh seen from inside vanish)"},
        {"light-constants-first-only", "",
         "the surface pipelines are built for at most one light (specialization constant 2 of "
         "common/lighting.glsl), so the scene's other lights are left out"},
        {"reflect-geometric-normal", "TEXMAP_DEFECT_REFLECT_GEOMETRIC_NORMAL",
         "environment mapping reflects about the triangle's geometric normal instead of the "
         "(bumped, interpolated) shading normal"},
        {"cube-face-swapped", "TEXMAP_DEFECT_CUBE_FACE_SWAPPED",
         "the environment cube's +X and -X faces are swapped when it is made from the panorama"},
        {"surroundings-unmirrored", "",
         "the environment cube's faces rendered from the surroundings are copied without "
         "mirroring them (a camera's image is the mirror image of a cube face)"},
        {"ray-differentials-zero", "TEXMAP_DEFECT_RAY_DIFFERENTIALS_ZERO",
         "the compute path's hit records carry a zero footprint (no ray differentials: every "
         "octave kept, textures at their finest level)"},
        // The final colour (shaders/common/final_color.glsl, both paths, surfaces and
        // background): graded gains for the point-value layer, and gains on the channels above
        // 1 for the unclamped HDR rule (docs/tolerances-point-values.md).
        {"color-gain-0.5pct", "TEXMAP_DEFECT_COLOR_GAIN_HALF_PERCENT",
         "the final colour is 0.5% too bright (a gain of 1.005 on every channel)"},
        {"color-gain-1pct", "TEXMAP_DEFECT_COLOR_GAIN_1PCT",
         "the final colour is 1% too bright (a gain of 1.01 on every channel)"},
        {"color-gain-2pct", "TEXMAP_DEFECT_COLOR_GAIN_2PCT",
         "the final colour is 2% too bright (a gain of 1.02 on every channel)"},
        {"color-gain-4pct", "TEXMAP_DEFECT_COLOR_GAIN_4PCT",
         "the final colour is 4% too bright (a gain of 1.04 on every channel)"},
        {"hdr-gain-2pct", "TEXMAP_DEFECT_HDR_GAIN_2PCT",
         "final colour channels above 1 are 2% too bright (those at or below 1 are right)"},
        {"hdr-gain-5pct", "TEXMAP_DEFECT_HDR_GAIN_5PCT",
         "final colour channels above 1 are 5% too bright (those at or below 1 are right)"},
        {"triangle-epsilon", "TEXMAP_DEFECT_TRIANGLE_EPSILON",
         "the compute path's ray/triangle test rejects hits within 2^-20 of an edge, as an "
         "epsilon test does (rays along shared edges fall through)"},
    };
    return list;
}

const DefectInfo* findDefect(const std::string& name) {
    for (const DefectInfo& d : allDefects())
        if (name == d.name) return &d;
    return nullptr;
}

}  // namespace texmap
