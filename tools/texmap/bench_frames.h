// texmap bench frames: the scenes of assets/scenes/bench/ (a textured cube with nearest, linear
// and mipmapped filtering, a bumped cube with a normal map and a height map, a shaded sphere with
// Gouraud, Phong and Blinn-Phong, an empty scene), each rendered for N warm frames in the loop a
// viewer runs (no read-back), beside glmark2's matching benchmark on the same driver in the same
// run: GPU time and whole-frame time, median and spread, and the ratio texmap/glmark2 per row.
#pragma once

#include <string>

namespace texmap::cli {

// Whether `texmap bench SUBCOMMAND` is this benchmark (it parses its own options).
bool isFramesCommand(const std::string& subcommand);
// texmap bench frames [--frames N] [--size WxH] [--target rgba8|rgba32f] [--no-glmark2]
//                     [--glmark2-seconds S] [--row TEXT] [common options]. Exit 0, 1 on an error, 2
//                     on a usage
// error, 3 on validation messages (with --validate).
int commandBenchFrames(int argc, char** argv);

}  // namespace texmap::cli
