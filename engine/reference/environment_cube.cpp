#include "environment_cube.h"

#include <algorithm>
#include <thread>

#include "core/environment_faces.h"
#include "parallel.h"
#include "reference.h"

namespace texmap::reference {

namespace {

int threadCount(int threads) {
    return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

// A cube level of `size` filled by `texel(face, i, j)`, face rows in parallel.
template <typename Texel>
TextureLevel cubeLevel(int size, int threads, const Texel& texel) {
    TextureLevel level;
    level.width = level.height = size;
    level.depth = 6;
    level.texels.assign(size_t(size) * size * 6, glm::dvec4(0.0));
    parallelFor(6 * size, threadCount(threads), [&](int row) {
        const int face = row / size, j = row % size;
        for (int i = 0; i < size; ++i) level.at(i, j, face) = texel(face, i, j);
    });
    return level;
}

}  // namespace

glm::dvec3 cubeFaceDirection(int face, double s, double t) {
    const double a = 2.0 * s - 1.0, b = 2.0 * t - 1.0;
    switch (face) {
        case 0:
            return {1.0, -b, -a};
        case 1:
            return {-1.0, -b, a};
        case 2:
            return {a, 1.0, b};
        case 3:
            return {a, -1.0, -b};
        case 4:
            return {a, -b, 1.0};
        default:
            return {-a, -b, -1.0};
    }
}

glm::dvec3 cubeTexelDirection(int face, int i, int j, int size) {
    return cubeFaceDirection(face, (i + 0.5) / size, (j + 0.5) / size);
}

Texture panoramaTexture(const Frame& panorama) {
    Texture t;
    t.kind = Texture::Kind::Image2D;
    TextureLevel level;
    level.width = panorama.width;
    level.height = panorama.height;
    level.texels.reserve(panorama.rgba.size());
    for (const glm::vec4& c : panorama.rgba) level.texels.push_back(glm::dvec4(c));
    t.levels.push_back(std::move(level));
    return t;
}

SamplerState panoramaSampler() {
    SamplerState s;
    s.mipmapMode = MipmapMode::None;
    s.wrapU = Wrap::Repeat;
    s.wrapV = s.wrapW = Wrap::ClampToEdge;
    return s;
}

SamplerState cubeSampler() {
    SamplerState s;
    s.mipmapMode = MipmapMode::Linear;
    s.wrapU = s.wrapV = s.wrapW = Wrap::ClampToEdge;
    return s;
}

Texture cubeFromPanorama(const Frame& panorama, int size, int threads) {
    TextureLevel level0 = cubeLevel(size, threads, [&](int face, int i, int j) {
        const glm::dvec2 uv = latLongCoordinates(cubeTexelDirection(face, i, j, size));
        return glm::dvec4(sampleLatLong(panorama, uv.x, uv.y), 1.0);
    });
    return makeMipChain(std::move(level0), Texture::Kind::Cube);
}

CubeBounds cubeBoundsFromPanorama(const Frame& panorama, int size, const LookupPrecision& precision,
                                  int threads) {
    const Texture source = panoramaTexture(panorama);
    const SamplerState sampler = panoramaSampler();
    TextureLevel low, high;
    low = cubeLevel(size, threads, [&](int face, int i, int j) {
        const glm::dvec2 uv = latLongCoordinates(cubeTexelDirection(face, i, j, size));
        return legalRange(source, sampler, glm::dvec3(uv, 0.0), {0.0, 0.0}, precision).first;
    });
    high = cubeLevel(size, threads, [&](int face, int i, int j) {
        const glm::dvec2 uv = latLongCoordinates(cubeTexelDirection(face, i, j, size));
        return legalRange(source, sampler, glm::dvec3(uv, 0.0), {0.0, 0.0}, precision).second;
    });
    return {makeMipChain(std::move(low), Texture::Kind::Cube),
            makeMipChain(std::move(high), Texture::Kind::Cube)};
}

Result<SurroundingsCube> cubeFromSurroundings(const Scene& scene, const Options& options) {
    const int size = scene.environment.cube.size;
    TextureLevel value, low, high;
    for (TextureLevel* l : {&value, &low, &high}) {
        l->width = l->height = size;
        l->depth = 6;
        l->texels.assign(size_t(size) * size * 6, glm::dvec4(0.0));
    }
    Options faceOptions = options;
    faceOptions.width = faceOptions.height = size;
    faceOptions.samplesPerAxis = 1;
    for (int face = 0; face < 6; ++face) {
        TEXMAP_TRY_ASSIGN(const Scene view, surroundingsScene(scene, face));
        TEXMAP_TRY_ASSIGN(const Frame image, render(view, faceOptions));
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const size_t p = size_t(j) * size + (size - 1 - i);
                value.at(i, j, face) = glm::dvec4(glm::dvec3(image.rgba[p]), 1.0);
                low.at(i, j, face) =
                    glm::dvec4(glm::dvec3(image.hasBounds() ? image.lower[p] : image.rgba[p]), 1.0);
                high.at(i, j, face) =
                    glm::dvec4(glm::dvec3(image.hasBounds() ? image.upper[p] : image.rgba[p]), 1.0);
            }
    }
    return SurroundingsCube{makeMipChain(std::move(value), Texture::Kind::Cube),
                            {makeMipChain(std::move(low), Texture::Kind::Cube),
                             makeMipChain(std::move(high), Texture::Kind::Cube)}};
}

std::pair<glm::dvec3, glm::dvec3> cubeLookupRange(const CubeBounds& bounds, glm::dvec3 direction,
                                                  std::pair<double, double> lodRange,
                                                  const LookupPrecision& precision) {
    const SamplerState s = cubeSampler();
    const auto low = legalRange(bounds.low, s, direction, lodRange, precision);
    const auto high = legalRange(bounds.high, s, direction, lodRange, precision);
    return {glm::dvec3(low.first), glm::dvec3(high.second)};
}

glm::dvec3 reflectionDirection(glm::dvec3 toEye, glm::dvec3 normal, glm::dvec3 geometricNormal) {
    const glm::dvec3 r = 2.0 * glm::dot(normal, toEye) * normal - toEye;
    const double below = glm::dot(r, geometricNormal);
    return below < 0.0 ? r - 2.0 * below * geometricNormal : r;
}

}  // namespace texmap::reference
