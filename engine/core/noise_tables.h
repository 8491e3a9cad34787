// The lecture's Perlin noise tables: 256 unit gradients G and a permutation P of 0..255, made from
// a seed. Shared data: the CPU reference (engine/reference/noise.h) reads them and the GPU uploads
// the same tables, so both evaluate the same noise function.
//
// Exact procedure (deterministic on every platform and compiler; quoted by the GPU side and the
// README):
//   1. PRNG: SplitMix64 with state = seed. next(): state += 0x9e3779b97f4a7c15;
//      z = state; z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9; z = (z ^ (z >> 27)) *
//      0x94d049bb133111eb; return z ^ (z >> 31)  (all arithmetic mod 2^64). A uniform double u in
//      [0, 1) is (next() >> 11) * 2^-53 (exact).
//   2. Gradients by rejection sampling: repeat { vx = 2u - 1, vy = 2u - 1, vz = 2u - 1 (three
//      draws, in this order); r2 = fma(vx, vx, fma(vy, vy, vz * vz)); if 0 < r2 < 1 keep
//      v / sqrt(r2) (each component divided) } until 256 are kept; G[n] is the n-th kept vector.
//      (fma is written out so that no compiler's contraction of a*b+c changes a rejection or a
//      rounding: fma, *, / and sqrt are all correctly rounded in IEEE 754.)
//   3. Permutation: P[i] = i, then Fisher-Yates with the same stream continued after the
//      gradients: for i = 255 down to 1 { j = floor(u * (i + 1)); swap(P[i], P[j]) }, where
//      floor(u * (i + 1)) is evaluated exactly in integers as ((next() >> 11) * (i + 1)) >> 53
//      (a double product could round up to i + 1 in rare cases).
//
// Lookup (the lecture): phi(i) = P[i mod 256] (floor modulo, so phi(-1) = phi(255)) and the
// gradient of lattice point (i, j, k) is Gamma_ijk = G[phi(i + phi(j + phi(k)))].
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>

namespace texmap {

// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", 2014),
// written out because the standard distributions' output is implementation-defined.
class SplitMix64 {
  public:
    explicit SplitMix64(uint64_t seed) : state_(seed) {}
    uint64_t next() {
        state_ += 0x9e3779b97f4a7c15ull;
        uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1): the top 53 bits times 2^-53, exact.
    double nextDouble() { return double(next() >> 11) * 0x1.0p-53; }

  private:
    uint64_t state_;
};

struct NoiseTables {
    static constexpr int kSize = 256;
    uint64_t seed = 0;
    std::array<glm::dvec3, kSize> gradients;  // G: unit vectors
    std::array<int, kSize> permutation;       // P: a permutation of 0..255
};

// The mean of |n| over space, which turbulence puts in place of octaves removed by the footprint
// clamp; measured by NoiseFractal.MeasureTurbulenceMean (engine/reference/noise_test.cpp) over 1e6
// points of one period with makeNoiseTables(0). Seeds 1..3 are within 1.5%.
inline constexpr double kTurbulenceMeanHermite = 0.14764294643166023;  // measured, see above
inline constexpr double kTurbulenceMeanQuintic = 0.15600442539751341;  // measured, see above

// The tables of the procedure above.
NoiseTables makeNoiseTables(uint64_t seed);

// phi(i) = P[i mod 256] with the mathematical (floor) modulo, so phi(-1) = phi(255).
inline int noisePhi(const NoiseTables& t, int64_t i) {
    // Two's complement (guaranteed since C++20): the low 8 bits are i mod 256 for negative i too.
    return t.permutation[uint64_t(i) & 255u];
}

// Gamma_ijk = G[phi(i + phi(j + phi(k)))]. The sums are taken mod 2^64 (unsigned), which keeps
// them mod 256 and avoids signed overflow for any i, j.
inline const glm::dvec3& noiseGradient(const NoiseTables& t, int64_t i, int64_t j, int64_t k) {
    const uint64_t pk = uint64_t(noisePhi(t, k));
    const uint64_t pjk = uint64_t(noisePhi(t, int64_t(uint64_t(j) + pk)));
    return t.gradients[size_t(noisePhi(t, int64_t(uint64_t(i) + pjk)))];
}

}  // namespace texmap
