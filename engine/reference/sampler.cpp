// The CPU texture sampler: Vulkan spec, chapters/textures.adoc (section names in sampler.h).
#include "sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace texmap::reference {
namespace {

// floor(x) as an integer; non-finite x gives 0 and huge x saturates (far beyond any texture, so
// only the repeat modes' phase is lost there).
int64_t floorToInt(double x) {
    if (!std::isfinite(x)) return 0;
    constexpr double kLimit = 4611686018427387904.0;  // 2^62
    return int64_t(std::floor(std::clamp(x, -kLimit, kLimit)));
}

int64_t floorMod(int64_t a, int64_t m) {
    const int64_t r = a % m;
    return r < 0 ? r + m : r;
}

int64_t mirror(int64_t n) {
    return n >= 0 ? n : -(1 + n);
}

// "Wrapping Operation", on 64-bit indices.
int64_t wrap64(Wrap mode, int64_t i, int64_t size) {
    switch (mode) {
        case Wrap::Repeat:
            return floorMod(i, size);
        case Wrap::MirroredRepeat:
            return (size - 1) - mirror(floorMod(i, 2 * size) - size);
        case Wrap::ClampToEdge:
            return std::clamp<int64_t>(i, 0, size - 1);
        case Wrap::ClampToBorder:
            return std::clamp<int64_t>(i, -1, size);
        case Wrap::MirrorClampToEdge:
            return std::clamp<int64_t>(mirror(i), 0, size - 1);
    }
    return 0;
}

// A texel of a 2D or 3D level after wrapping each index; border texels are replaced by the
// border colour ("Texel Replacement").
glm::dvec4 fetchWrapped(const TextureLevel& level, bool is3D, const SamplerState& s, int64_t i,
                        int64_t j, int64_t k) {
    const int64_t wi = wrap64(s.wrapU, i, level.width);
    const int64_t wj = wrap64(s.wrapV, j, level.height);
    const int64_t wk = is3D ? wrap64(s.wrapW, k, level.depth) : 0;
    if (wi < 0 || wi >= level.width || wj < 0 || wj >= level.height || wk < 0 ||
        wk >= (is3D ? level.depth : 1))
        return s.border;
    return level.at(int(wi), int(wj), int(wk));
}

// (s_c, t_c, r_c) of a face, per the table "Cube map face and coordinate selection"; linear in
// v, so it also selects the derivatives ("Cube map derivative selection").
glm::dvec3 faceAxes(int face, glm::dvec3 v) {
    switch (face) {
        case 0:
            return {-v.z, -v.y, v.x};
        case 1:
            return {v.z, -v.y, v.x};
        case 2:
            return {v.x, v.z, v.y};
        case 3:
            return {v.x, -v.z, v.y};
        case 4:
            return {v.x, -v.y, v.z};
        default:
            return {-v.x, -v.y, v.z};
    }
}

// The inverse of faceAxes with |r_c| = 1: the direction through face coordinates (s_c, t_c).
glm::dvec3 faceDirection(int face, double sc, double tc) {
    switch (face) {
        case 0:
            return {1.0, -tc, -sc};
        case 1:
            return {-1.0, -tc, sc};
        case 2:
            return {sc, 1.0, tc};
        case 3:
            return {sc, -1.0, -tc};
        case 4:
            return {sc, -tc, 1.0};
        default:
            return {-sc, -tc, -1.0};
    }
}

int majorFace(glm::dvec3 d) {
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    // Ties: r_z wins over r_y and r_x, r_y over r_x ("Cube Map Face Selection", recommended).
    if (az >= ay && az >= ax) return d.z < 0.0 ? 5 : 4;
    if (ay >= ax) return d.y < 0.0 ? 3 : 2;
    return d.x < 0.0 ? 1 : 0;
}

bool isFinite(glm::dvec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The texel of the face across one edge: the direction through the centre of the (out-of-face)
// texel (i, j) selects the neighbouring face (its component there is 1 + 1/N > 1), and the
// projection onto that face lands within less than half a texel of the adjacent texel's centre
// (the offset is |x| / (N + 1) < 1/2 texel for a centre x texels from the face's middle).
glm::dvec4 acrossEdge(const TextureLevel& level, int face, int64_t i, int64_t j) {
    const int n = level.width;
    const double sc = 2.0 * (double(i) + 0.5) / n - 1.0;
    const double tc = 2.0 * (double(j) + 0.5) / n - 1.0;
    const CubeFaceCoord c = cubeFace(faceDirection(face, sc, tc));
    const int ii = int(std::clamp<int64_t>(floorToInt(c.s * n), 0, n - 1));
    const int jj = int(std::clamp<int64_t>(floorToInt(c.t * n), 0, n - 1));
    return level.at(ii, jj, c.face);
}

glm::dvec4 cubeTexel64(const TextureLevel& level, int face, int64_t i, int64_t j) {
    const int n = level.width;
    const bool inI = i >= 0 && i < n, inJ = j >= 0 && j < n;
    if (inI && inJ) return level.at(int(i), int(j), face);
    if (inI || inJ) return acrossEdge(level, face, i, j);
    // Corner: the mean of the three texels adjacent to the corner, one in each incident face.
    const int64_t ci = std::clamp<int64_t>(i, 0, n - 1), cj = std::clamp<int64_t>(j, 0, n - 1);
    return (level.at(int(ci), int(cj), face) + acrossEdge(level, face, i, cj) +
            acrossEdge(level, face, ci, j)) /
           3.0;
}

// Separable box weights from a size `in` axis to a size `out` axis: output texel o covers
// [o * in / out, (o + 1) * in / out) in input texels; each input texel is weighted by the covered
// length over the footprint's length.
std::vector<std::vector<std::pair<int, double>>> boxWeights(int in, int out) {
    std::vector<std::vector<std::pair<int, double>>> w(static_cast<size_t>(out));
    const double scale = double(in) / out;
    for (int o = 0; o < out; ++o) {
        const double a = o * scale, b = (o + 1) * scale;
        for (int x = int(std::floor(a)); x < in && x < b; ++x) {
            const double covered = std::min(b, x + 1.0) - std::max(a, double(x));
            if (covered > 0.0) w[size_t(o)].push_back({x, covered / scale});
        }
    }
    return w;
}

}  // namespace

int wrapIndex(Wrap mode, int i, int size) {
    return int(wrap64(mode, i, size));
}

Texture makeMipChain(TextureLevel level0, Texture::Kind kind) {
    Texture t;
    t.kind = kind;
    t.levels.push_back(std::move(level0));
    const bool scaleDepth = kind == Texture::Kind::Image3D;
    while (true) {
        const TextureLevel& a = t.levels.back();
        if (a.width == 1 && a.height == 1 && (!scaleDepth || a.depth == 1)) break;
        TextureLevel b;
        b.width = std::max(1, a.width / 2);
        b.height = std::max(1, a.height / 2);
        b.depth = scaleDepth ? std::max(1, a.depth / 2) : a.depth;
        b.texels.assign(size_t(b.width) * b.height * b.depth, glm::dvec4(0.0));
        const auto wx = boxWeights(a.width, b.width), wy = boxWeights(a.height, b.height);
        const auto wz = scaleDepth ? boxWeights(a.depth, b.depth)
                                   : std::vector<std::vector<std::pair<int, double>>>();
        for (int z = 0; z < b.depth; ++z)
            for (int y = 0; y < b.height; ++y)
                for (int x = 0; x < b.width; ++x) {
                    glm::dvec4 sum(0.0);
                    const std::vector<std::pair<int, double>> same{{z, 1.0}};
                    for (const auto& [iz, fz] : scaleDepth ? wz[size_t(z)] : same)
                        for (const auto& [iy, fy] : wy[size_t(y)])
                            for (const auto& [ix, fx] : wx[size_t(x)])
                                sum += (fx * fy * fz) * a.at(ix, iy, iz);
                    b.at(x, y, z) = sum;
                }
        t.levels.push_back(std::move(b));
    }
    return t;
}

double finalLod(const SamplerState& s, double lambdaBase) {
    const double bias = std::clamp(s.lodBias, -s.maxSamplerLodBias, s.maxSamplerLodBias);
    double l = lambdaBase + bias;
    if (l > s.maxLod) l = s.maxLod;
    if (!(l >= s.minLod)) l = s.minLod;  // also maps NaN to minLod
    return l;
}

namespace {

// m_x and m_y of "Scale Factor Operation" (absolute values, scaled by the base level's size).
std::pair<glm::dvec3, glm::dvec3> scaledDerivatives(const Texture& t, glm::dvec3 dx,
                                                    glm::dvec3 dy) {
    const TextureLevel& base = t.levels.front();
    const glm::dvec3 size(base.width, base.height,
                          t.kind == Texture::Kind::Image3D ? double(base.depth) : 0.0);
    return {glm::abs(dx) * size, glm::abs(dy) * size};
}

}  // namespace

double computeLod(const Texture& t, const SamplerState& s, glm::dvec3 dUVWdx, glm::dvec3 dUVWdy) {
    const auto [mx, my] = scaledDerivatives(t, dUVWdx, dUVWdy);
    const double rhoMax = std::max(glm::length(mx), glm::length(my));
    return finalLod(s, std::log2(rhoMax));
}

std::pair<double, double> lodInterval(const Texture& t, const SamplerState& s, glm::dvec3 dUVWdx,
                                      glm::dvec3 dUVWdy, RhoBound bound) {
    const auto [mx, my] = scaledDerivatives(t, dUVWdx, dUVWdy);
    const double factor = bound == RhoBound::Spec ? std::sqrt(2.0) : 1.0;
    const auto lo = [](glm::dvec3 m) { return std::max({m.x, m.y, m.z}); };
    const auto hi = [&](glm::dvec3 m) { return factor * (m.x + m.y + m.z); };
    const double rhoLo = std::max(lo(mx), lo(my)), rhoHi = std::max(hi(mx), hi(my));
    return {finalLod(s, std::log2(rhoLo)), finalLod(s, std::log2(rhoHi))};
}

CubeFaceCoord cubeFace(glm::dvec3 dir) {
    if (!isFinite(dir) || (dir.x == 0.0 && dir.y == 0.0 && dir.z == 0.0)) return {};
    return cubeFaceCoordOn(majorFace(dir), dir);
}

CubeFaceCoord cubeFaceCoordOn(int face, glm::dvec3 dir) {
    const glm::dvec3 a = faceAxes(face, dir);
    const double rc = std::abs(a.z);
    return {face, 0.5 * a.x / rc + 0.5, 0.5 * a.y / rc + 0.5};
}

glm::dvec3 cubeFaceDerivatives(glm::dvec3 dir, glm::dvec3 dDir) {
    if (!isFinite(dir) || (dir.x == 0.0 && dir.y == 0.0 && dir.z == 0.0)) return glm::dvec3(0.0);
    const int face = majorFace(dir);
    const glm::dvec3 a = faceAxes(face, dir), da = faceAxes(face, dDir);
    const double ma = std::abs(a.z);
    const double dma = a.z < 0.0 ? -da.z : da.z;  // d|r_c|
    const double inv = 0.5 / (ma * ma);
    return {(ma * da.x - a.x * dma) * inv, (ma * da.y - a.y * dma) * inv, 0.0};
}

glm::dvec4 cubeTexel(const TextureLevel& level, int face, int i, int j) {
    return cubeTexel64(level, face, i, j);
}

glm::dvec4 texelForFilter(const Texture& t, const SamplerState& s, int levelIndex, Filter filter,
                          int64_t i, int64_t j, int64_t k) {
    const TextureLevel& level = t.levels[size_t(levelIndex)];
    if (t.kind != Texture::Kind::Cube)
        return fetchWrapped(level, t.kind == Texture::Kind::Image3D, s, i, j, k);
    const int face = int(k);
    if (filter == Filter::Linear) return cubeTexel64(level, face, i, j);
    const int n = level.width;
    return level.at(int(std::clamp<int64_t>(i, 0, n - 1)), int(std::clamp<int64_t>(j, 0, n - 1)),
                    face);
}

glm::dvec4 sampleLevel(const Texture& t, const SamplerState& s, int levelIndex, Filter filter,
                       glm::dvec3 coord) {
    const TextureLevel& level = t.levels[size_t(levelIndex)];
    if (t.kind == Texture::Kind::Cube) {
        const CubeFaceCoord c = cubeFace(coord);
        const int n = level.width;
        const double u = c.s * n, v = c.t * n;
        if (filter == Filter::Nearest) {
            // Nearest within a level uses clamp to edge on cubes ("Wrapping Operation").
            const int i = int(std::clamp<int64_t>(floorToInt(u), 0, n - 1));
            const int j = int(std::clamp<int64_t>(floorToInt(v), 0, n - 1));
            return level.at(i, j, c.face);
        }
        const int64_t i0 = floorToInt(u - 0.5), j0 = floorToInt(v - 0.5);
        const double alpha = (u - 0.5) - double(i0), beta = (v - 0.5) - double(j0);
        return (1 - alpha) * (1 - beta) * cubeTexel64(level, c.face, i0, j0) +
               alpha * (1 - beta) * cubeTexel64(level, c.face, i0 + 1, j0) +
               (1 - alpha) * beta * cubeTexel64(level, c.face, i0, j0 + 1) +
               alpha * beta * cubeTexel64(level, c.face, i0 + 1, j0 + 1);
    }
    const bool is3D = t.kind == Texture::Kind::Image3D;
    const double u = coord.x * level.width, v = coord.y * level.height,
                 w = is3D ? coord.z * level.depth : 0.0;
    if (filter == Filter::Nearest)
        return fetchWrapped(level, is3D, s, floorToInt(u), floorToInt(v), floorToInt(w));
    const int64_t i0 = floorToInt(u - 0.5), j0 = floorToInt(v - 0.5);
    const double alpha = (u - 0.5) - double(i0), beta = (v - 0.5) - double(j0);
    const auto layer = [&](int64_t k) {
        return (1 - alpha) * (1 - beta) * fetchWrapped(level, is3D, s, i0, j0, k) +
               alpha * (1 - beta) * fetchWrapped(level, is3D, s, i0 + 1, j0, k) +
               (1 - alpha) * beta * fetchWrapped(level, is3D, s, i0, j0 + 1, k) +
               alpha * beta * fetchWrapped(level, is3D, s, i0 + 1, j0 + 1, k);
    };
    if (!is3D) return layer(0);
    const int64_t k0 = floorToInt(w - 0.5);
    const double gamma = (w - 0.5) - double(k0);
    return (1 - gamma) * layer(k0) + gamma * layer(k0 + 1);
}

glm::dvec4 sampleLod(const Texture& t, const SamplerState& s, glm::dvec3 coord, double lambda) {
    if (std::isnan(lambda)) lambda = 0.0;
    // "Texel Filtering": magnified for lambda <= 0.
    const Filter filter = lambda <= 0.0 ? s.magFilter : s.minFilter;
    const int q = int(t.levels.size()) - 1;
    if (s.mipmapMode == MipmapMode::None || q == 0) return sampleLevel(t, s, 0, filter, coord);
    // "Image Level(s) Selection": d' = level_base + clamp(lambda, 0, q).
    const double dPrime = std::clamp(lambda, 0.0, double(q));
    if (s.mipmapMode == MipmapMode::Nearest) {
        const int d = std::clamp(int(std::ceil(dPrime + 0.5)) - 1, 0, q);  // preferred rule
        return sampleLevel(t, s, d, filter, coord);
    }
    const int dHi = int(std::floor(dPrime));
    const int dLo = std::min(dHi + 1, q);
    const double delta = dPrime - dHi;
    const glm::dvec4 hi = sampleLevel(t, s, dHi, filter, coord);
    if (delta == 0.0 || dLo == dHi) return hi;  // no 0 * Inf from an unused level
    return (1.0 - delta) * hi + delta * sampleLevel(t, s, dLo, filter, coord);
}

glm::dvec4 sampleGrad(const Texture& t, const SamplerState& s, glm::dvec3 coord, glm::dvec3 dx,
                      glm::dvec3 dy) {
    if (t.kind == Texture::Kind::Cube) {
        dx = cubeFaceDerivatives(coord, dx);
        dy = cubeFaceDerivatives(coord, dy);
    }
    return sampleLod(t, s, coord, computeLod(t, s, dx, dy));
}

int lectureNearestIndex(double u, int w) {
    if (!std::isfinite(u)) u = 0.0;
    const double uf = u - std::floor(u);  // "remove the integer portion" (GLSL fract)
    return int(std::clamp<int64_t>(floorToInt(uf * w), 0, w - 1));
}

int lectureNearestIndexFloat(float u, int w) {
    if (!std::isfinite(u)) u = 0.0f;
    const float uf = u - std::floor(u);
    const float x = uf * float(w);
    return int(std::clamp<int64_t>(floorToInt(double(std::floor(x))), 0, w - 1));
}

glm::dvec4 lectureNearest(const TextureLevel& level, double u, double v) {
    return level.at(lectureNearestIndex(u, level.width), lectureNearestIndex(v, level.height));
}

glm::dvec4 lectureBilinear(const TextureLevel& level, double u, double v) {
    if (!std::isfinite(u)) u = 0.0;
    if (!std::isfinite(v)) v = 0.0;
    const double x = (u - std::floor(u)) * level.width - 0.5;
    const double y = (v - std::floor(v)) * level.height - 0.5;
    const int64_t i0 = floorToInt(x), j0 = floorToInt(y);
    const double a = x - double(i0), b = y - double(j0);
    const int i0w = int(floorMod(i0, level.width)), i1w = int(floorMod(i0 + 1, level.width));
    const int j0w = int(floorMod(j0, level.height)), j1w = int(floorMod(j0 + 1, level.height));
    return (1 - a) * (1 - b) * level.at(i0w, j0w) + a * (1 - b) * level.at(i1w, j0w) +
           (1 - a) * b * level.at(i0w, j1w) + a * b * level.at(i1w, j1w);
}

glm::dvec4 lectureTrilinear(const Texture& t, double u, double v, double lambda) {
    const int q = int(t.levels.size()) - 1;
    const double l = std::isnan(lambda) ? 0.0 : std::clamp(lambda, 0.0, double(q));
    const int d0 = int(std::floor(l)), d1 = std::min(d0 + 1, q);
    const double f = l - d0;
    const glm::dvec4 a = lectureBilinear(t.levels[size_t(d0)], u, v);
    if (f == 0.0 || d1 == d0) return a;
    return (1.0 - f) * a + f * lectureBilinear(t.levels[size_t(d1)], u, v);
}

}  // namespace texmap::reference
