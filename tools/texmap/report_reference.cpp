#include "report_reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "core/texture_image.h"
#include "reference/reference.h"

namespace texmap::report {

namespace fs = std::filesystem;

namespace {

// Bumped when the cache's file format or the reference's fixed settings below change.
constexpr const char* kCacheFormat = "texmap reference cache 1: rgba32f, no bounds";
constexpr char kMagic[8] = {'T', 'X', 'R', 'E', 'F', '0', '0', '2'};

// Two FNV-1a streams over the same bytes with different offsets, mixed at the end: 128 bits,
// plenty against accidental collisions (nothing here is adversarial).
class Hash128 {
  public:
    void add(const void* data, size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) {
            a_ = (a_ ^ p[i]) * 0x100000001b3ull;
            b_ = (b_ ^ p[i]) * 0x100000001b3ull;
        }
        // A length after each field keeps ("ab", "c") apart from ("a", "bc").
        const uint64_t n = size;
        for (int i = 0; i < 8; ++i) {
            a_ = (a_ ^ ((n >> (8 * i)) & 0xff)) * 0x100000001b3ull;
            b_ = (b_ ^ ((n >> (8 * i)) & 0xff)) * 0x100000001b3ull;
        }
    }
    void add(const std::string& s) { add(s.data(), s.size()); }
    std::string hex() const {
        char out[33];
        std::snprintf(out, sizeof out, "%016llx%016llx", (unsigned long long)mix(a_),
                      (unsigned long long)mix(b_ ^ 0x9e3779b97f4a7c15ull));
        return out;
    }

  private:
    static uint64_t mix(uint64_t x) {  // SplitMix64's finaliser
        x ^= x >> 30;
        x *= 0xbf58476d1ce4e5b9ull;
        x ^= x >> 27;
        x *= 0x94d049bb133111ebull;
        return x ^ (x >> 31);
    }
    uint64_t a_ = 0xcbf29ce484222325ull, b_ = 0x84222325cbf29ce4ull;
};

bool readFile(const std::string& path, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::stringstream s;
    s << in.rdbuf();
    out = s.str();
    return true;
}

// The sources the reference's picture depends on: engine/reference and engine/core (scene
// parsing, meshes, the material kinds), tests excluded, in a fixed order.
std::string sourceHash() {
    Hash128 h;
    const fs::path root = fs::path(TEXMAP_SOURCE_DIR) / "engine";
    std::vector<fs::path> files;
    std::error_code ec;
    for (const char* part : {"reference", "core"}) {
        if (!fs::is_directory(root / part, ec)) continue;
        for (const auto& e : fs::recursive_directory_iterator(root / part, ec)) {
            const std::string name = e.path().filename().string();
            const std::string ext = e.path().extension().string();
            if (e.is_regular_file() && (ext == ".cpp" || ext == ".h") &&
                name.find("_test.cpp") == std::string::npos)
                files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) h.add(std::string("no sources at ") + TEXMAP_SOURCE_DIR);
    for (const fs::path& f : files) {
        std::string text;
        readFile(f.string(), text);
        h.add(f.lexically_relative(root).string());
        h.add(text);
    }
    return h.hex();
}

// The files the loaded scene reads besides itself (textures, the environment image).
std::vector<std::string> sceneFiles(const Scene& scene) {
    std::vector<std::string> files;
    if (!scene.environment.image.empty()) files.push_back(scene.environment.image);
    for (const MaterialDesc& m : scene.materials)
        if (auto it = m.options.find("file"); it != m.options.end()) files.push_back(it->second);
    return files;
}

// A cache entry (format TXREF002): the magic, int32 width and height, the render's time in ms
// (double), the rgba32f pixels row by row, then the checksum: Hash128 of every byte before it,
// as 32 hex digits. The entry is written whole under a temporary name and renamed into place
// (atomic_file.h), so a reader never meets one half written; the checksum catches what the rename
// cannot: a file damaged afterwards (a truncated copy, a flipped bit on a shared file system).
constexpr size_t kChecksumChars = 32;

std::string entryChecksum(const char* bytes, size_t size) {
    Hash128 h;
    h.add(bytes, size);
    return h.hex();
}

Status writeEntry(const fs::path& path, const Frame& frame, double renderMs) {
    const int32_t size[2] = {frame.width, frame.height};
    const size_t pixelBytes = frame.rgba.size() * sizeof(glm::vec4);
    std::string bytes;
    bytes.reserve(sizeof kMagic + sizeof size + sizeof renderMs + pixelBytes + kChecksumChars);
    bytes.append(kMagic, sizeof kMagic);
    bytes.append(reinterpret_cast<const char*>(size), sizeof size);
    bytes.append(reinterpret_cast<const char*>(&renderMs), sizeof renderMs);
    bytes.append(reinterpret_cast<const char*>(frame.rgba.data()), pixelBytes);
    bytes += entryChecksum(bytes.data(), bytes.size());
    return writeFileAtomically(path.string(), bytes);
}

// What reading an entry found: none, a valid one (frame, renderMs), or one not to trust
// (`problem` says why).
struct EntryRead {
    bool valid = false;
    std::string problem;
    Frame frame;
    double renderMs = 0;
};

EntryRead readEntry(const fs::path& path, int width, int height) {
    EntryRead read;
    std::string bytes;
    if (!readFile(path.string(), bytes)) return read;  // not cached
    const size_t header = sizeof kMagic + 2 * sizeof(int32_t) + sizeof(double);
    const size_t expected =
        header + size_t(width) * size_t(height) * sizeof(glm::vec4) + kChecksumChars;
    int32_t size[2] = {0, 0};
    if (bytes.size() >= header) std::memcpy(size, bytes.data() + sizeof kMagic, sizeof size);
    if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, 5) != 0) {
        read.problem = "not a texmap reference entry";
    } else if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
        read.problem = "format " + bytes.substr(0, sizeof kMagic) + ", this texmap reads " +
                       std::string(kMagic, sizeof kMagic);
    } else if (bytes.size() < header || size[0] != width || size[1] != height) {
        read.problem =
            "its size is not the request's " + std::to_string(width) + "x" + std::to_string(height);
    } else if (bytes.size() != expected) {
        read.problem = std::to_string(bytes.size()) + " bytes, " + std::to_string(expected) +
                       " expected (truncated?)";
    } else if (entryChecksum(bytes.data(), expected - kChecksumChars) !=
               bytes.substr(expected - kChecksumChars)) {
        read.problem = "its checksum does not match its content";
    } else {
        std::memcpy(&read.renderMs, bytes.data() + sizeof kMagic + sizeof size, sizeof(double));
        read.frame = Frame(width, height);
        std::memcpy(read.frame.rgba.data(), bytes.data() + header,
                    read.frame.rgba.size() * sizeof(glm::vec4));
        read.valid = true;
    }
    return read;
}

Result<Frame> renderReference(const Scene& scene, const ReferenceRequest& r) {
    reference::Options options;
    options.width = r.width;
    options.height = r.height;
    options.samplesPerAxis = r.samplesPerAxis;
    options.samplePhase = r.samplePhase;
    options.mirroredPhase = r.mirroredPhase;
    options.exactShapes = r.exactShapes;
    options.positionTolerance = 0.0;  // the picture only: no bounds
    options.footprintBounds = false;
    Frame environment;
    if (!scene.environment.image.empty()) {
        TEXMAP_TRY_ASSIGN(TextureImage image,
                          loadTextureImage(scene.environment.image, ColorRole::Color));
        environment = textureToLinearFrame(image);
        options.environment = &environment;
    }
    return reference::render(scene, options);
}

}  // namespace

std::string samplePatternName(const ReferenceRequest& r) {
    char phase[32];
    std::snprintf(phase, sizeof phase, "%.17g", r.samplePhase);
    return std::to_string(r.samplesPerAxis) + "x" + std::to_string(r.samplesPerAxis) + " phase " +
           phase + (r.mirroredPhase ? " mirrored" : "");
}

std::vector<glm::dvec2> referenceSampleOffsets(const ReferenceRequest& r) {
    return reference::pixelSampleOffsets(r.samplesPerAxis, r.samplePhase, r.mirroredPhase);
}

std::vector<glm::dvec2> gpuSampleOffsets(int k) {
    std::vector<glm::dvec2> offsets;
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) offsets.emplace_back((i + 0.5) / k, (j + 0.5) / k);
    return offsets;
}

bool sharesSamplePositions(const ReferenceRequest& request, int gpuSamplesPerAxis) {
    const std::vector<glm::dvec2> gpu = gpuSampleOffsets(gpuSamplesPerAxis);
    for (const glm::dvec2& a : referenceSampleOffsets(request))
        for (const glm::dvec2& b : gpu)
            if (std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9) return true;
    return false;
}

std::string defaultReferenceCacheDir() {
    if (const char* env = std::getenv("TEXMAP_REFERENCE_CACHE"); env && *env) return env;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return (fs::path(xdg) / "texmap" / "reference").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (fs::path(home) / ".cache" / "texmap" / "reference").string();
    return "";
}

ReferenceCache::ReferenceCache(std::string dir) : dir_(std::move(dir)), codeHash_(sourceHash()) {}

Result<std::string> ReferenceCache::key(const ReferenceRequest& r) const {
    std::string sceneText;
    if (!readFile(r.scenePath, sceneText)) return makeError(r.scenePath + ": cannot read");
    TEXMAP_TRY_ASSIGN(const Scene scene, parseScene(sceneText, r.scenePath, r.overrides));
    Hash128 h;
    h.add(std::string(kCacheFormat));
    h.add(codeHash_);
    h.add(sceneText);
    for (const std::string& o : r.overrides) h.add(o);
    h.add(std::to_string(r.width) + "x" + std::to_string(r.height) + " k" +
          std::to_string(r.samplesPerAxis) + (r.exactShapes ? " exact" : ""));
    h.add(samplePatternName(r));
    for (const std::string& file : sceneFiles(scene)) {
        std::string content;
        if (!readFile(file, content)) return makeError(file + ": cannot read");
        h.add(content);
    }
    return h.hex();
}

bool ReferenceCache::contains(const ReferenceRequest& request) const {
    if (dir_.empty()) return false;
    auto k = key(request);
    std::error_code ec;
    return k && fs::is_regular_file(fs::path(dir_) / (*k + ".tref"), ec);
}

Result<ReferenceResult> ReferenceCache::get(const ReferenceRequest& r) {
    ReferenceResult result;
    TEXMAP_TRY_ASSIGN(result.key, key(r));
    const fs::path file = fs::path(dir_) / (result.key + ".tref");
    const fs::path note = fs::path(dir_) / (result.key + ".txt");
    if (!dir_.empty()) {
        EntryRead cached = readEntry(file, r.width, r.height);
        if (cached.valid) {
            result.frame = std::move(cached.frame);
            result.renderMs = cached.renderMs;
            result.fromCache = true;
            return result;
        }
        // Never trusted: rendered again, and the new entry renamed over it.
        result.discarded = cached.problem;
        if (!cached.problem.empty())
            std::fprintf(stderr, "reference cache: %s: discarded (%s); rendering it again\n",
                         file.string().c_str(), cached.problem.c_str());
    }
    TEXMAP_TRY_ASSIGN(const Scene scene, loadScene(r.scenePath, r.overrides));
    const auto start = std::chrono::steady_clock::now();
    TEXMAP_TRY_ASSIGN(result.frame, renderReference(scene, r));
    result.renderMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (dir_.empty()) return result;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) return makeError("cannot create the reference cache " + dir_ + ": " + ec.message());
    TEXMAP_TRY(writeEntry(file, result.frame, result.renderMs));
    // What the entry is, for a person looking at the cache (the key alone says nothing).
    std::ostringstream out;
    out << "scene " << r.scenePath << "\nsize " << r.width << "x" << r.height << "\nk "
        << r.samplesPerAxis << (r.exactShapes ? "\nexact shapes" : "") << "\nrender_ms "
        << result.renderMs << "\n";
    for (const std::string& o : r.overrides) out << "set " << o << "\n";
    TEXMAP_TRY(writeFileAtomically(note.string(), out.str()));
    return result;
}

}  // namespace texmap::report
