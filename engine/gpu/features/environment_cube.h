// The environment cube feature (issue 10): in scenes whose materials reflect (reflectance > 0,
// core/scene.h sceneReflects), the cube map made from the environment's latitude-longitude
// panorama in the renderer's preparation submission (engine/gpu/environment_cube.h: a conversion
// pass and a pass per mip level), its sampler, and set 0's kBindingEnvironmentCube, which the
// reflecting surfaces (shaders/common/reflection.glsl) and the skybox (background.frag.glsl,
// TEXMAP_SKYBOX) read. A scene that reflects nothing builds none of it.
#pragma once

#include "render_feature.h"

namespace texmap {

extern const FeatureInfo kEnvironmentCubeFeature;

}  // namespace texmap
