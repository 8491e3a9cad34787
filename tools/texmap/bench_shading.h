// texmap bench shading: GPU time of whole frames of assets/scenes/bump.json (no bump, each bump
// source alone, all three) and assets/scenes/phong.json (Gouraud against Phong, with Blinn-Phong
// and with Lambert lighting), side by side in one run at the same size.
#pragma once

#include "gpu/device.h"
#include "gpu/render_path.h"
#include "gpu/shaders.h"

namespace texmap {

// Prints the tables to stdout for `width` x `height` frames (`texmap bench shading` passes 1280 x
// 720 unless --size says otherwise). Returns 0, or 1 after printing an error to stderr. The
// caller opens the device (validation off unless asked for), prints the device line and checks
// validation messages afterwards. `path`: the render path of every frame (--path).
int commandBenchShading(Context& ctx, ShaderCompiler& compiler, int width, int height,
                        RenderPath path = RenderPath::Raster);

}  // namespace texmap
