// The texmap commands, one file each (render and explain: render.cpp; reference and compare:
// reference.cpp; devices: devices.cpp; the benchmarks: bench_*.cpp).
#pragma once

#include "cli.h"
#include "core/frame.h"

namespace texmap::cli {

int commandRender(const Args& a);
int commandExplain(const Args& a);
int commandReference(const Args& a);
int commandCompare(const Args& a);
int commandDevices();
// Writes a rendered frame as render, reference and render --watch do (render.cpp): an EXR keeps
// the coverage alpha (0 background, 1 surface, the fraction of the samples between); a PNG is
// opaque, a picture to look at (docs/input-rules.md, "EXR alpha").
Status writeCapture(const std::string& path, Frame frame);
// Prints each of the scene's notes (Scene::notes) to stderr as "texmap: note: ..." (render.cpp).
void printSceneNotes(const Scene& scene);

}  // namespace texmap::cli
