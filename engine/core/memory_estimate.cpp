#include "memory_estimate.h"

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "features.h"
#include "mesh.h"
#include "scene.h"
#include "texture_image.h"

namespace texmap::memory {

namespace {

// a * b, or the largest value where that overflows (a request too large to count is refused).
uint64_t saturatingProduct(uint64_t a, uint64_t b) {
    uint64_t product = 0;
    return __builtin_mul_overflow(a, b, &product) ? UINT64_MAX : product;
}

}  // namespace

void Estimate::add(const std::string& what, uint64_t bytes) {
    if (bytes > 0) terms.push_back({what, bytes});
}

void Estimate::addBase(const std::string& what, uint64_t bytes) {
    terms.push_back({what, bytes, true});
}

void Estimate::add(const Estimate& other) {
    terms.insert(terms.end(), other.terms.begin(), other.terms.end());
}

uint64_t Estimate::total() const {
    uint64_t sum = 0;
    for (const Term& t : terms) sum = sum > UINT64_MAX - t.bytes ? UINT64_MAX : sum + t.bytes;
    return sum;
}

uint64_t mipChainTexels(uint64_t width, uint64_t height, uint64_t depth, bool mipmapped) {
    uint64_t texels = 0;
    for (;;) {
        texels += width * height * depth;
        if (!mipmapped || (width == 1 && height == 1 && depth == 1)) return texels;
        width = std::max<uint64_t>(1, width / 2);
        height = std::max<uint64_t>(1, height / 2);
        depth = std::max<uint64_t>(1, depth / 2);
    }
}

int streamBandRows(int width, int height, uint64_t bandBytes) {
    const uint64_t w = uint64_t(std::max(width, 1));
    const uint64_t perRow = w * (kReferencePixelBytes + kReferenceExrPixelBytes);
    const uint64_t neighbours = 2 * w * kReferencePixelBytes;
    const uint64_t rows = bandBytes > neighbours + perRow ? (bandBytes - neighbours) / perRow : 1;
    return int(std::min<uint64_t>(rows, uint64_t(std::max(height, 1))));
}

Estimate referenceBand(int width, int rows, bool streamed, int writerThreads) {
    const uint64_t w = uint64_t(width), r = uint64_t(rows);
    Estimate e;
    if (!streamed) {
        e.add("reference frame with bounds", w * r * kReferencePixelBytes);
        e.add("reference frame as written", w * r * kReferenceExrPixelBytes);
        e.add("OpenEXR's line buffers",
              w * kExrWriterRowBytes * uint64_t(std::max(writerThreads, 1)));
        return e;
    }
    const std::string band =
        "reference band (" + std::to_string(rows) + (rows == 1 ? " row)" : " rows)");
    e.add(band + " with bounds and its neighbour rows", w * (r + 2) * kReferencePixelBytes);
    e.add(band + " as written", w * r * kReferenceExrPixelBytes);
    e.add("OpenEXR's line buffers", w * kExrWriterRowBytes * uint64_t(std::max(writerThreads, 1)));
    return e;
}

Estimate gpuCapture(int width, int height, int samplesPerAxis) {
    const uint64_t k = uint64_t(samplesPerAxis);
    const uint64_t target = saturatingProduct(uint64_t(width) * k, uint64_t(height) * k);
    const uint64_t pixels = uint64_t(width) * uint64_t(height);
    Estimate e;
    e.add("capture target " + std::to_string(width * k) + "x" + std::to_string(height * k) +
              " (colour, depth, read-back, frame)",
          saturatingProduct(target, kCapturePixelBytes));
    if (k > 1) e.add("box-filtered frame", pixels * (kFramePixelBytes + 1 + 4));
    e.add("written image", pixels * 8);
    return e;
}

namespace {

// Width, height, depth and bytes per decoded texel of an image file, from its header.
struct ImageHeader {
    uint64_t width = 0, height = 0, depth = 1, texelBytes = 4;
};

bool readHeader(const std::string& path, ImageHeader& header) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) {
        (void)OIIO::geterror();  // the command's own loader reports it
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    header.width = uint64_t(std::max(spec.width, 0));
    header.height = uint64_t(std::max(spec.height, 0));
    header.depth = uint64_t(std::max(spec.depth, 1));
    // texture_image.h: uint8 files decode to 4 bytes a texel, anything else to four floats.
    header.texelBytes = spec.format == OIIO::TypeDesc::UINT8 ? 4 : 16;
    return true;
}

// A material's texture: its file's header, else (generated or already decoded textures) the
// texels made once to be measured.
bool textureHeader(const TextureNeed& need, ImageHeader& header) {
    if (readHeader(need.label, header)) return true;
    if (!need.texels) return false;
    auto image = need.texels();
    if (!image) return false;
    header.width = uint64_t(image->width);
    header.height = uint64_t(image->height);
    header.depth = uint64_t(std::max(image->depth, 1));
    header.texelBytes = bytesPerTexel(image->format);
    return true;
}

uint64_t meshBytes(const Mesh& m) {
    return m.positions.size() * sizeof(m.positions[0]) + m.normals.size() * sizeof(m.normals[0]) +
           m.uvs.size() * sizeof(m.uvs[0]) + m.tangents.size() * sizeof(m.tangents[0]) +
           m.indices.size() * sizeof(m.indices[0]) + m.groups.size() * sizeof(m.groups[0]);
}

void addTexture(Estimate& e, const std::string& name, const ImageHeader& h, bool mipmapped,
                uint64_t faces, const SceneSides& sides) {
    const uint64_t level0 = h.width * h.height * h.depth * faces;
    const uint64_t chain = mipChainTexels(h.width, h.height, h.depth, mipmapped) * faces;
    e.add(name + " decoded", level0 * h.texelBytes);
    if (sides.reference) e.add(name + " reference mip chain", chain * kReferenceTexelBytes);
    // The GPU's image with its chain, and the staging copy of level 0.
    if (sides.gpu) e.add(name + " GPU image and staging", (chain + level0) * h.texelBytes);
}

void addCube(Estimate& e, const Scene& scene, const SceneSides& sides) {
    if (!sceneReflects(scene)) return;
    const uint64_t size = uint64_t(scene.environment.cube.size);
    const uint64_t chain = 6 * mipChainTexels(size, size);
    const std::string name = "environment cube " + std::to_string(size) + "^2 x 6";
    const bool surroundings = scene.environment.cube.source == CubeSource::Surroundings;
    if (sides.reference) {
        // The cube and its two bound cubes (environment_cube.h CubeBounds), and for the
        // surroundings the six faces rendered as reference frames.
        e.add(name + " reference (value, lower, upper)", 3 * chain * kReferenceTexelBytes);
        if (surroundings) e.add(name + " reference faces", 6 * size * size * kReferencePixelBytes);
    }
    if (sides.gpu) {
        e.add(name + " GPU (RGBA32F)", chain * 16);
        if (surroundings) e.add(name + " GPU faces", 6 * size * size * kCapturePixelBytes);
    }
}

}  // namespace

Estimate sceneParts(const Scene& scene, const SceneSides& sides) {
    Estimate e;
    std::set<const Mesh*> meshes;
    uint64_t loaded = 0, triangles = 0, vertices = 0, indices = 0;
    for (const SceneObject& o : scene.objects) {
        triangles += o.mesh->triangleCount();  // the BVH holds every object's triangles
        if (!meshes.insert(o.mesh.get()).second) continue;
        loaded += meshBytes(*o.mesh);
        vertices += o.mesh->positions.size();
        indices += o.mesh->indices.size();
    }
    e.add("meshes as loaded", loaded);
    if (sides.reference) {
        e.add("reference BVH (" + std::to_string(triangles) + " triangles)",
              triangles * kBvhTriangleBytes + (2 * triangles) * kBvhNodeBytes + triangles * 24);
        e.add("reference tangents", vertices * 16);
    }
    // Vertex and index buffers, each with a staging copy of the same size.
    if (sides.gpu)
        e.add("GPU meshes and staging", 2 * (vertices * sides.gpuVertexBytes + indices * 4));

    const SceneNeeds needs = deriveNeeds(scene);
    for (size_t m = 0; m < needs.materials.size(); ++m) {
        if (!needs.used[m]) continue;
        for (const TextureNeed& need : needs.materials[m].textures) {
            ImageHeader h;
            if (!textureHeader(need, h)) continue;
            addTexture(e, "texture " + need.label, h, need.sampler.mipmaps,
                       need.shape == TextureShape::Cube ? 6 : 1, sides);
        }
        if (const auto& baked = needs.materials[m].bakedField) {
            const uint64_t r = uint64_t(baked->domain.resolution);
            ImageHeader h{r, r, r, 16};
            addTexture(e, "baked field of " + scene.materials[m].name, h, true, 1, sides);
        }
    }
    if (!scene.environment.image.empty()) {
        ImageHeader h;
        if (readHeader(scene.environment.image, h)) {
            const uint64_t texels = h.width * h.height;
            e.add("environment image decoded", texels * h.texelBytes);
            // The reference: the linear frame and the bounds' double-precision copy.
            if (sides.reference)
                e.add("environment image reference", texels * (kFramePixelBytes + 32));
            if (sides.gpu) e.add("environment image GPU and staging", 2 * texels * h.texelBytes);
        }
    }
    addCube(e, scene, sides);
    return e;
}

uint64_t imagePixels(const std::string& path) {
    ImageHeader h;
    return readHeader(path, h) ? h.width * h.height : 0;
}

uint64_t availableBytes() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    uint64_t value = 0;
    std::string unit;
    while (meminfo >> key >> value) {
        std::getline(meminfo, unit);
        if (key == "MemAvailable:") return value * 1024;  // the file's unit is kB (KiB)
    }
    const long pages = sysconf(_SC_AVPHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageSize > 0) return uint64_t(pages) * uint64_t(pageSize);
    return 0;
}

Result<uint64_t> parseByteSize(const std::string& text) {
    auto bad = [&] {
        return makeError(
            "expected a size such as 4G, 512M or 1.5G (binary units K, M, G, T), got \"" + text +
            "\"");
    };
    size_t end = 0;
    while (end < text.size() && (std::isdigit((unsigned char)text[end]) || text[end] == '.')) ++end;
    if (end == 0) return bad();
    char* numberEnd = nullptr;
    const std::string number = text.substr(0, end);
    const double value = std::strtod(number.c_str(), &numberEnd);
    if (numberEnd != number.c_str() + number.size()) return bad();
    std::string unit = text.substr(end);
    if (unit.size() == 3 && unit.compare(1, 2, "iB") == 0)
        unit.resize(1);  // KiB, MiB, ...
    else if (!unit.empty() && unit.back() == 'B')
        unit.pop_back();  // KB, MB, B
    int shift = 0;
    if (unit.size() > 1) return bad();
    if (unit.size() == 1) {
        const std::string units = "KMGT";
        const size_t index = units.find(char(std::toupper((unsigned char)unit[0])));
        if (index == std::string::npos) return bad();
        shift = 10 * int(index + 1);
    }
    const double bytes = std::ldexp(value, shift);
    if (!(bytes >= 1.0) || bytes >= 0x1p63) return bad();  // llround's range
    return uint64_t(std::llround(bytes));
}

std::string formatBytes(uint64_t bytes) {
    static const char* const units[] = {"KiB", "MiB", "GiB", "TiB"};
    if (bytes < 1024) return std::to_string(bytes) + " B";
    double value = double(bytes);
    int unit = -1;
    while (value >= 1024.0 && unit < 3) {
        value /= 1024.0;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
    return text;
}

Status checkLimit(const Estimate& estimate, uint64_t limit, const std::string& request,
                  const std::string& limitSource) {
    const uint64_t total = estimate.total();
    if (total <= limit) return Ok{};
    std::vector<Term> largest;
    uint64_t base = 0;
    for (const Term& t : estimate.terms)
        if (t.base)
            base += t.bytes;
        else
            largest.push_back(t);
    std::stable_sort(largest.begin(), largest.end(),
                     [](const Term& a, const Term& b) { return a.bytes > b.bytes; });
    std::ostringstream message;
    message << request << " needs an estimated " << formatBytes(total)
            << " of memory, above the limit of " << formatBytes(limit) << " (" << limitSource
            << "); largest parts:";
    for (size_t i = 0; i < largest.size() && i < 3; ++i)
        message << (i ? "," : "") << " " << largest[i].what << " " << formatBytes(largest[i].bytes);
    if (base)
        message << "; beside " << formatBytes(base) << " the process holds before any request";
    message << ". Ask for less (--size, --spp) or set --memory-limit (docs/memory.md).";
    return makeError(message.str());
}

}  // namespace texmap::memory
