// The drawn object's material in the surface pass: set 1's uniform buffer, whose descriptor set
// (one per material, features/surfaces.cpp) covers that material's MaterialParams. The compute
// passes read the same parameters from the materials storage buffer (bindings.glsl) by index.
// Why a uniform buffer here: lavapipe 22.3 loads a storage buffer per lane even where the index
// is the same for the whole draw, and the image material's four reads of its uv transform from
// materials[object.indices.x] took 0.15-0.2 ms of a 0.86 ms textured cube at 800x600 (README,
// "Frames against glmark2"); from a uniform buffer they are loaded once.
#ifndef TEXMAP_DRAWN_MATERIAL_GLSL
#define TEXMAP_DRAWN_MATERIAL_GLSL

#include "bindings.glsl"

layout(std140, set = 1, binding = kBindingMaterialUniform) uniform DrawnMaterialBlock {
    MaterialParams drawnMaterial;
};

#endif
