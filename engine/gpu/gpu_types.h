// C++ helpers around the GPU-visible structs of shaders/shared/gpu_types.h.
#pragma once

#include "../../shaders/shared/gpu_types.h"
#include "core/noise_tables.h"

namespace texmap {

// The noise tables as the shaders read them: G, the folded table G[P[n]] (with P[n] in w), P packed
// four to a uvec4 and one to a uvec4, and the turbulence means.
gpu::NoiseTablesGpu packNoiseTables(const NoiseTables& tables);

}  // namespace texmap
