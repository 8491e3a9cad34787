#include "noise_tables.h"

#include <cmath>
#include <utility>

namespace texmap {

NoiseTables makeNoiseTables(uint64_t seed) {
    NoiseTables t;
    t.seed = seed;
    SplitMix64 rng(seed);

    // Rejection sampling (the lecture): uniform in the cube [-1, 1)^3, kept inside the unit ball so
    // that the normalised directions are uniform on the sphere (the cube's corners would bias
    // them); r2 > 0 excludes the one point that cannot be normalised.
    for (int n = 0; n < NoiseTables::kSize;) {
        const double vx = 2.0 * rng.nextDouble() - 1.0;  // exact: u has 53 bits
        const double vy = 2.0 * rng.nextDouble() - 1.0;
        const double vz = 2.0 * rng.nextDouble() - 1.0;
        // Explicit fma: the same rounding whether or not a compiler contracts a*b+c.
        const double r2 = std::fma(vx, vx, std::fma(vy, vy, vz * vz));
        if (!(r2 > 0.0 && r2 < 1.0)) continue;
        const double r = std::sqrt(r2);
        t.gradients[size_t(n++)] = glm::dvec3(vx / r, vy / r, vz / r);
    }

    // Fisher-Yates, the stream continued. j = floor(u * (i + 1)) in exact integer arithmetic:
    // (next() >> 11) < 2^53 and i + 1 <= 256, so the product fits in 61 bits.
    for (int i = 0; i < NoiseTables::kSize; ++i) t.permutation[size_t(i)] = i;
    for (int i = NoiseTables::kSize - 1; i >= 1; --i) {
        const uint64_t j = ((rng.next() >> 11) * uint64_t(i + 1)) >> 53;
        std::swap(t.permutation[size_t(i)], t.permutation[size_t(j)]);
    }
    return t;
}

}  // namespace texmap
