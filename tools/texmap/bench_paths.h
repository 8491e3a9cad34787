// texmap bench paths: the raster path beside the compute path (README, "Render paths"), in one
// run. For each example scene (assets/scenes/*.json, or the scenes named): the GPU time of each
// path at --size (default 1280x720, median of --frames warm frames, at least 10, the two paths'
// frames interleaved), and each path's error against one CPU truth: the reference in double
// precision with the built-in spheres and planes exact (the scene as it is meant, so the raster
// path's tessellation counts as error) and 4 x 4 stratified samples per pixel, at 320x180 (the
// truth is cached as `texmap bench report`'s). Then the BVH of the largest glTF model (build time
// and memory), and the sphere series: the globe tessellated from 8 x 16 to 512 x 1024 on the raster
// path against the exact sphere of the compute path, time and error, as points for the
// error-against-run-time report (--out FILE writes every row as CSV). Prints the device, the driver
// (Mesa and LLVM) and LP_NUM_THREADS.
#pragma once

#include "cli.h"

namespace texmap::cli {

// Validation is off unless --validate. Returns the exit status.
int commandBenchPaths(const Args& args);

}  // namespace texmap::cli
