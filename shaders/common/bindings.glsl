// Descriptor set 0 and push constants shared by the passes; the structs come from
// shared/gpu_types.h, which the C++ side includes too.
#ifndef TEXMAP_BINDINGS_GLSL
#define TEXMAP_BINDINGS_GLSL

#include "../shared/gpu_types.h"

layout(std140, set = 0, binding = kBindingFrame) uniform FrameBlock {
    FrameUniforms frame;
};

layout(std430, set = 0, binding = kBindingMaterials) readonly buffer MaterialBlock {
    MaterialParams materials[];
};

layout(std430, push_constant) uniform ObjectBlock {
    ObjectConstants object;
};

#endif
