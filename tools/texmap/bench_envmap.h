// texmap bench envmap: the environment cube's build on the GPU by face size (64 .. 1024), side by
// side by way of making it: (b) from the latitude-longitude panorama (assets/hdri/courtyard.exr,
// the conversion pass and the mip passes, engine/gpu/panorama_cube.h) and (a) by rendering
// envmap.json's surroundings onto the six faces (the sum of the six frames' draws; the read-back
// and upload are not in it). GPU time from timestamps, best and median of 5 after a cold run.
// Prints the device, the driver and LP_NUM_THREADS.
#pragma once

#include "cli.h"

namespace texmap::cli {

// `texmap bench envmap [--validate]`. Returns the exit status.
int commandBenchEnvmap(const Args& args);

}  // namespace texmap::cli
