// texmap bench sensitivity: how small a defect each bound rule catches (docs/sensitivity.md).
// Graded defects (core/defects.h: a uv shift in texels, a LOD bias in levels, a final-colour
// gain in percent) are injected into the GPU side only; each frame is compared with the CPU
// reference under the scene tests' comparison (tests/scene_comparison.h), and the failing pixels
// (all, and inside the family's rule) and the point-value layer's verdict are printed per size,
// with the smallest size caught.
#pragma once

namespace texmap::cli {

// True for argv[2] of `texmap bench sensitivity`.
bool isSensitivityCommand(const char* word);

// texmap bench sensitivity [SCENE...] [--size WxH] [--spp N] [--path P] [--device D] [--help]:
// prints one Markdown table per defect family to stdout. Returns 0, kExitUsage for bad options,
// kExitError after printing an error, kExitValidation after validation messages.
int commandBenchSensitivity(int argc, char** argv);

}  // namespace texmap::cli
