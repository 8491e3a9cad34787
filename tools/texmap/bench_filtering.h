// texmap bench filtering: texture lookups per second on the GPU (hardware sampler and the
// lecture's texelFetch lookups), the CPU reference sampler and OpenImageIO's TextureSystem, side
// by side on the same lookups; then error against run time on a receding plane.
#pragma once

#include "gpu/device.h"
#include "gpu/shaders.h"

namespace texmap {

// Prints the tables to stdout. `gridWidth` x `gridHeight` lookups for the throughput table
// (2048 x 2048 by default). Returns 0, or 1 after printing an error to stderr. The caller opens
// the device (validation off unless asked for) and checks validation messages afterwards.
int commandBenchFiltering(Context& ctx, ShaderCompiler& compiler, int gridWidth, int gridHeight);

}  // namespace texmap
