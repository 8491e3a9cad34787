// CTS-style texture lookup verification (the rules are listed in lookup_verifier.h).
#include "lookup_verifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace texmap::reference {
namespace {

constexpr size_t kMaxAxisCandidates = 32;

// Per channel, the interval of legal values of one candidate.
struct Box {
    glm::dvec4 lo, hi;
};

Box point(glm::dvec4 v) {
    return {v, v};
}

void include(Box& b, glm::dvec4 v) {
    b.lo = glm::min(b.lo, v);
    b.hi = glm::max(b.hi, v);
}

int64_t floorToInt(double x) {
    if (!std::isfinite(x)) return 0;
    constexpr double kLimit = 4611686018427387904.0;  // 2^62
    return int64_t(std::floor(std::clamp(x, -kLimit, kLimit)));
}

// The interval of the unnormalized coordinate u = c * size, for a normalized coordinate c with
// an error of normErr (already including its float precision).
std::pair<double, double> texelRange(double c, double normErr, int size, const LookupPrecision& p) {
    const double sub = std::ldexp(1.0, -p.subTexelBits);
    return {(c - normErr) * size - sub, (c + normErr) * size + sub};
}

// One axis of a linear lookup: i0 with the range of alpha.
struct LinearTap {
    int64_t i0;
    double aLo, aHi;
};

// False when the interval holds more than kMaxAxisCandidates candidates.
bool nearestCandidates(std::pair<double, double> u, std::vector<int64_t>& out) {
    const int64_t lo = floorToInt(u.first), hi = floorToInt(u.second);
    if (uint64_t(hi - lo) >= kMaxAxisCandidates) return false;
    for (int64_t i = lo; i <= hi; ++i) out.push_back(i);
    return true;
}

bool linearCandidates(std::pair<double, double> u, std::vector<LinearTap>& out) {
    const double xLo = u.first - 0.5, xHi = u.second - 0.5;
    const int64_t lo = floorToInt(xLo), hi = floorToInt(xHi);
    if (uint64_t(hi - lo) >= kMaxAxisCandidates) return false;
    for (int64_t i = lo; i <= hi; ++i)
        out.push_back({i, std::max(xLo - double(i), 0.0), std::min(xHi - double(i), 1.0)});
    return true;
}

// The hull of every value a level can give (the fallback for coordinates without precision).
Box wholeLevel(const Texture& t, const SamplerState& s, int level) {
    const TextureLevel& l = t.levels[size_t(level)];
    Box b = point(l.texels.front());
    for (const glm::dvec4& v : l.texels) include(b, v);
    const bool border = t.kind != Texture::Kind::Cube &&
                        (s.wrapU == Wrap::ClampToBorder || s.wrapV == Wrap::ClampToBorder ||
                         (t.kind == Texture::Kind::Image3D && s.wrapW == Wrap::ClampToBorder));
    if (border) include(b, s.border);
    return b;
}

// A face (or, for 2D/3D, the image) with the texel-space coordinate intervals per axis.
struct Footprint {
    int face = 0;  // the k index for cube texels
    std::array<std::pair<double, double>, 3> u{};
    int dims = 2;
};

// Appends the candidate boxes of one level and filter for one footprint.
void footprintBoxes(const Texture& t, const SamplerState& s, int level, Filter filter,
                    const Footprint& f, std::vector<Box>& out) {
    const bool cube = t.kind == Texture::Kind::Cube;
    const auto texel = [&](int64_t i, int64_t j, int64_t k) {
        return texelForFilter(t, s, level, filter, i, j, cube ? int64_t(f.face) : k);
    };
    if (filter == Filter::Nearest) {
        std::array<std::vector<int64_t>, 3> idx;
        for (int a = 0; a < 3; ++a) {
            if (a >= f.dims) {
                idx[size_t(a)] = {0};
            } else if (!nearestCandidates(f.u[size_t(a)], idx[size_t(a)])) {
                out.push_back(wholeLevel(t, s, level));
                return;
            }
        }
        for (int64_t k : idx[2])
            for (int64_t j : idx[1])
                for (int64_t i : idx[0]) out.push_back(point(texel(i, j, k)));
        return;
    }
    std::array<std::vector<LinearTap>, 3> taps;
    for (int a = 0; a < 3; ++a) {
        if (a >= f.dims) {
            taps[size_t(a)] = {{0, 0.0, 0.0}};
        } else if (!linearCandidates(f.u[size_t(a)], taps[size_t(a)])) {
            out.push_back(wholeLevel(t, s, level));
            return;
        }
    }
    for (const LinearTap& tk : taps[2])
        for (const LinearTap& tj : taps[1])
            for (const LinearTap& ti : taps[0]) {
                // The 2^dims texels of this candidate, then the blend at each weight-box corner.
                glm::dvec4 v[2][2][2];
                for (int dk = 0; dk < (f.dims == 3 ? 2 : 1); ++dk)
                    for (int dj = 0; dj < 2; ++dj)
                        for (int di = 0; di < 2; ++di)
                            v[dk][dj][di] = texel(ti.i0 + di, tj.i0 + dj, tk.i0 + dk);
                bool first = true;
                Box b{};
                for (double a : {ti.aLo, ti.aHi})
                    for (double be : {tj.aLo, tj.aHi})
                        for (double g : {tk.aLo, tk.aHi}) {
                            const auto layer = [&](int dk) {
                                return (1 - a) * (1 - be) * v[dk][0][0] +
                                       a * (1 - be) * v[dk][0][1] + (1 - a) * be * v[dk][1][0] +
                                       a * be * v[dk][1][1];
                            };
                            const glm::dvec4 val =
                                f.dims == 3 ? (1 - g) * layer(0) + g * layer(1) : layer(0);
                            if (first) {
                                b = point(val);
                                first = false;
                            } else {
                                include(b, val);
                            }
                        }
                out.push_back(b);
            }
}

// The footprints a lookup at `coord` can have on a level.
std::vector<Footprint> footprints(const Texture& t, int level, glm::dvec3 coord,
                                  const LookupPrecision& p) {
    const TextureLevel& l = t.levels[size_t(level)];
    std::vector<Footprint> out;
    if (t.kind != Texture::Kind::Cube) {
        Footprint f;
        f.dims = t.kind == Texture::Kind::Image3D ? 3 : 2;
        const int size[3] = {l.width, l.height, l.depth};
        for (int a = 0; a < f.dims; ++a)
            f.u[size_t(a)] =
                texelRange(coord[a], coordinateError(coord[a], p.coordBits) + p.absoluteCoordError,
                           size[a], p);
        out.push_back(f);
        return out;
    }
    // Cube: every face whose axis can be the major one within the direction's error
    // (the CTS's getPossibleCubeFaces does the same).
    const glm::dvec3 err(coordinateError(coord.x, p.coordBits),
                         coordinateError(coord.y, p.coordBits),
                         coordinateError(coord.z, p.coordBits));
    const int major = cubeFace(coord).face;
    for (int face = 0; face < 6; ++face) {
        const int axis = face / 2;
        const double sign = face % 2 == 0 ? 1.0 : -1.0;
        bool possible = face == major;
        if (!possible && sign * coord[axis] + err[axis] > 0.0) {
            possible = true;
            for (int b = 0; b < 3; ++b)
                if (b != axis && std::abs(coord[axis]) + err[axis] < std::abs(coord[b]) - err[b])
                    possible = false;
        }
        if (!possible || coord[axis] == 0.0) continue;
        const CubeFaceCoord c = cubeFaceCoordOn(face, coord);
        // s_face = 0.5 * s_c / |r_c| + 0.5: the error of s_c and of r_c, propagated, plus the
        // face coordinate's own float precision.
        const double rc = std::abs(coord[axis]), eRc = err[axis];
        Footprint f;
        f.face = face;
        f.dims = 2;
        const double sc = 2.0 * c.s - 1.0, tc = 2.0 * c.t - 1.0;  // s_c / |r_c|, t_c / |r_c|
        const int sAxis = face < 2 ? 2 : 0, tAxis = face == 2 || face == 3 ? 2 : 1;
        const double eS = 0.5 * (err[sAxis] + std::abs(sc) * eRc) / rc;
        const double eT = 0.5 * (err[tAxis] + std::abs(tc) * eRc) / rc;
        f.u[0] = texelRange(c.s, eS + coordinateError(c.s, p.coordBits), l.width, p);
        f.u[1] = texelRange(c.t, eT + coordinateError(c.t, p.coordBits), l.width, p);
        out.push_back(f);
    }
    return out;
}

std::vector<Box> levelBoxes(const Texture& t, const SamplerState& s, int level, Filter filter,
                            glm::dvec3 coord, const LookupPrecision& p) {
    std::vector<Box> out;
    for (const Footprint& f : footprints(t, level, coord, p))
        footprintBoxes(t, s, level, filter, f, out);
    return out;
}

// (1 - delta) * a + delta * b over delta in [dLo, dHi], per channel (linear in delta, so the
// extremes lie at the ends).
Box blend(const Box& a, const Box& b, double dLo, double dHi) {
    Box r = {(1 - dLo) * a.lo + dLo * b.lo, (1 - dLo) * a.hi + dLo * b.hi};
    const Box r2 = {(1 - dHi) * a.lo + dHi * b.lo, (1 - dHi) * a.hi + dHi * b.hi};
    r.lo = glm::min(r.lo, r2.lo);
    r.hi = glm::max(r.hi, r2.hi);
    return r;
}

}  // namespace

double coordinateError(double x, int bits) {
    if (x == 0.0 || !std::isfinite(x)) return 0.0;
    return std::ldexp(1.0, std::ilogb(x) - bits);
}

std::pair<double, double> widenLodRange(std::pair<double, double> range, const LookupPrecision& p) {
    const double e = std::ldexp(1.0, -p.mipmapBits);
    return {std::min(range.first, range.second) - e, std::max(range.first, range.second) + e};
}

namespace {

// Every box of legal values (before the colour threshold) for the lookup.
std::vector<Box> legalBoxes(const Texture& t, const SamplerState& s, glm::dvec3 coord,
                            std::pair<double, double> lambdaRange, const LookupPrecision& p) {
    // The device's lambda is clamped to [minLod, maxLod] ("LOD Operation").
    const auto clampLod = [&](double l) {
        if (l > s.maxLod) l = s.maxLod;
        if (!(l >= s.minLod)) l = s.minLod;
        return l;
    };
    double lo = clampLod(std::min(lambdaRange.first, lambdaRange.second));
    double hi = clampLod(std::max(lambdaRange.first, lambdaRange.second));
    const int q = int(t.levels.size()) - 1;

    std::vector<Box> boxes;
    const auto append = [&](const std::vector<Box>& b) {
        boxes.insert(boxes.end(), b.begin(), b.end());
    };
    if (lo <= 0.0) append(levelBoxes(t, s, 0, s.magFilter, coord, p));  // magnified
    if (hi > 0.0) {                                                     // minified
        if (s.mipmapMode == MipmapMode::None || q == 0) {
            append(levelBoxes(t, s, 0, s.minFilter, coord, p));
        } else {
            // d' = clamp(lambda, 0, q) over the minified part of the range.
            const double a = std::clamp(std::max(lo, 0.0), 0.0, double(q));
            const double b = std::clamp(hi, 0.0, double(q));
            if (s.mipmapMode == MipmapMode::Nearest) {
                const int dMin = std::min(int(std::ceil(a + 0.5)) - 1, int(std::floor(a + 0.5)));
                const int dMax = std::max(int(std::ceil(b + 0.5)) - 1, int(std::floor(b + 0.5)));
                for (int d = std::max(dMin, 0); d <= std::min(dMax, q); ++d)
                    append(levelBoxes(t, s, d, s.minFilter, coord, p));
            } else {
                for (int dHi = int(std::floor(a)); dHi <= std::min(int(std::floor(b)), q); ++dHi) {
                    const int dLo = std::min(dHi + 1, q);
                    const std::vector<Box> A = levelBoxes(t, s, dHi, s.minFilter, coord, p);
                    if (dLo == dHi) {
                        append(A);
                        continue;
                    }
                    const double deltaLo = std::max(a - dHi, 0.0);
                    const double deltaHi = std::min(b - dHi, 1.0);
                    const std::vector<Box> B = levelBoxes(t, s, dLo, s.minFilter, coord, p);
                    for (const Box& x : A)
                        for (const Box& y : B) boxes.push_back(blend(x, y, deltaLo, deltaHi));
                }
            }
        }
    }

    return boxes;
}

}  // namespace

std::pair<glm::dvec4, glm::dvec4> legalRange(const Texture& t, const SamplerState& s,
                                             glm::dvec3 coord,
                                             std::pair<double, double> lambdaRange,
                                             const LookupPrecision& p) {
    const std::vector<Box> boxes = legalBoxes(t, s, coord, lambdaRange, p);
    glm::dvec4 lo(std::numeric_limits<double>::infinity()),
        hi(-std::numeric_limits<double>::infinity());
    for (const Box& b : boxes) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    return {lo, hi};
}

Verdict verifyLookup(const Texture& t, const SamplerState& s, glm::dvec3 coord,
                     std::pair<double, double> lambdaRange, glm::dvec4 result,
                     const LookupPrecision& p) {
    for (int c = 0; c < 4; ++c)
        if (std::isnan(result[c])) return {false, std::numeric_limits<double>::infinity()};
    const std::vector<Box> boxes = legalBoxes(t, s, coord, lambdaRange, p);
    Verdict v{false, std::numeric_limits<double>::infinity()};
    for (const Box& b : boxes) {
        const glm::dvec4 excess = glm::max(glm::max(b.lo - result, result - b.hi), glm::dvec4(0.0));
        const double d = std::max({excess.x, excess.y, excess.z, excess.w});
        v.distance = std::min(v.distance, d);
        if (glm::all(glm::lessThanEqual(excess, p.colorThreshold))) v.legal = true;
    }
    return v;
}

}  // namespace texmap::reference
