// texmap bench filtering: texture lookups per second, side by side in one run on the same lookups:
//  - the GPU's hardware sampler (textureLod / textureGrad) and the lecture's written-out lookups
//    over texelFetch, in the texture probe's compute shader (shaders/texture_probe.comp.glsl);
//  - the CPU reference sampler (double precision, Vulkan's rules) on 1 thread and on all threads;
//  - OpenImageIO's TextureSystem (what a CPU renderer would use instead).
// Then error against run time: each hardware filter mode on a receding plane, its GPU time and its
// RMSE against a 16x-supersampled CPU reference.
#include "bench_filtering.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>
#include <OpenImageIO/ustring.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/scene.h"
#include "gpu/renderer.h"
#include "gpu/texture_probe.h"
#include "reference/parallel.h"
#include "reference/sampler.h"

namespace texmap {
namespace {

namespace ref = reference;
using Clock = std::chrono::steady_clock;

constexpr int kTextureSize = 1024;
constexpr int kCell = 16;              // checker cell, texels
constexpr int kGpuRepeats = 5;         // best of 5 after a cold run
constexpr int kCpuRepeats = 3;         // best of 3 after a pilot run
constexpr double kCpuRunMs = 800.0;    // a CPU run uses a prefix of the lookups that fits this
constexpr double kAngle = 0.1;         // grid rotation, radians
constexpr double kTrilinearLod = 1.5;  // fixed minification of the coherent grid
constexpr double kAnisoRatio = 8.0;    // footprint of the textureGrad rows
constexpr float kAnisotropy = 16.0f;
constexpr int kPlaneSize = 512;  // error against run time: lookups per axis
constexpr int kSuper = 4;        // truth: kSuper x kSuper sub-lookups per lookup

double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// Checker of 16-texel cells (two colours) with per-texel noise of +-24, so that a wrong texel
// index shows in the equal-work check and the checker edges show aliasing in the error table.
std::vector<uint8_t> makeTexels() {
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> noise(-24, 24);
    std::vector<uint8_t> texels(size_t(kTextureSize) * kTextureSize * 4);
    for (int y = 0; y < kTextureSize; ++y)
        for (int x = 0; x < kTextureSize; ++x) {
            const bool odd = ((x / kCell) + (y / kCell)) & 1;
            const int base[3] = {odd ? 210 : 40, odd ? 190 : 70, odd ? 150 : 110};
            uint8_t* t = &texels[(size_t(y) * kTextureSize + x) * 4];
            for (int c = 0; c < 3; ++c) t[c] = uint8_t(std::clamp(base[c] + noise(rng), 0, 255));
            t[3] = 255;
        }
    return texels;
}

ref::Texture toReference(const std::vector<std::vector<uint8_t>>& levels) {
    ref::Texture t;
    t.kind = ref::Texture::Kind::Image2D;
    for (size_t l = 0; l < levels.size(); ++l) {
        ref::TextureLevel level;
        level.width = level.height = std::max(1, kTextureSize >> l);
        level.texels.reserve(levels[l].size() / 4);
        for (size_t i = 0; i < levels[l].size(); i += 4)
            level.texels.push_back(
                glm::dvec4(levels[l][i], levels[l][i + 1], levels[l][i + 2], levels[l][i + 3]) /
                255.0);
        t.levels.push_back(std::move(level));
    }
    return t;
}

// A tiled TIFF with the GPU's own mip levels, so that OIIO filters the same texels (make_texture
// would make its own levels).
Status writeMipTiff(const std::string& path, const std::vector<std::vector<uint8_t>>& levels) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return makeError("OIIO: " + OIIO::geterror());
    // OIIO 2.4's TIFF writer takes MIP levels as subimages (as maketx writes them); its reader
    // turns the reduced-resolution directories of a texture file back into MIP levels.
    const auto append = out->supports("mipmap") ? OIIO::ImageOutput::AppendMIPLevel
                                                : OIIO::ImageOutput::AppendSubimage;
    for (size_t l = 0; l < levels.size(); ++l) {
        const int size = std::max(1, kTextureSize >> l);
        OIIO::ImageSpec spec(size, size, 4, OIIO::TypeDesc::UINT8);
        spec.tile_width = spec.tile_height = 64;
        spec.attribute("compression", "none");
        spec.attribute("wrapmodes", "periodic,periodic");
        spec.attribute("textureformat", "Plain Texture");
        const bool opened = l == 0 ? out->open(path, spec) : out->open(path, spec, append);
        if (!opened || !out->write_image(OIIO::TypeDesc::UINT8, levels[l].data()))
            return makeError("OIIO: writing " + path + ": " + out->geterror());
    }
    if (!out->close()) return makeError("OIIO: closing " + path + ": " + out->geterror());
    return Ok{};
}

struct TempFile {
    std::string path;
    ~TempFile() {
        std::error_code ec;
        if (!path.empty()) std::filesystem::remove(path, ec);
    }
};

// Root mean square difference of the RGB channels over the first n values, in 1/255.
double rmsRgb255(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b, size_t n) {
    double sum = 0;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) sum += double(a[i][c] - b[i][c]) * double(a[i][c] - b[i][c]);
    return n ? 255.0 * std::sqrt(sum / (3.0 * double(n))) : 0.0;
}

std::string fmt(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

struct GpuTiming {
    double ms = 1e30, coldMs = 0;
    std::vector<glm::vec4> values;  // of the cold run
};

Result<GpuTiming> timeGpu(TextureProbe& probe, ProbeMode mode, const ProbeSampler& sampler,
                          const std::vector<ProbeLookup>& lookups) {
    GpuTiming t;
    for (int r = 0; r <= kGpuRepeats; ++r) {
        double ms = 0;
        TEXMAP_TRY_ASSIGN(std::vector<glm::vec4> values, probe.run(mode, sampler, lookups, &ms));
        if (r == 0) {
            t.coldMs = ms;
            t.values = std::move(values);
        } else {
            t.ms = std::min(t.ms, ms);
        }
    }
    return t;
}

struct CpuTiming {
    double ms = 1e30;
    int rows = 0;  // the prefix of grid rows timed
};

// Times body(row) over a prefix of the grid's rows on `threads` threads: a pilot run of about
// 16k lookups (warms caches; OIIO reads its tiles) sizes the prefix to about kCpuRunMs, then the
// best of kCpuRepeats runs.
CpuTiming timeCpu(int totalRows, int width, int threads, const std::function<void(int)>& body) {
    auto runRows = [&](int rows) {
        const auto start = Clock::now();
        ref::parallelFor(rows, threads, body);
        return msSince(start);
    };
    const int pilotRows = std::min(totalRows, std::max(threads, 16384 / width));
    const double perRowMs = std::max(runRows(pilotRows) / pilotRows, 1e-6);
    CpuTiming t;
    t.rows = std::clamp(int(kCpuRunMs / perRowMs), pilotRows, totalRows);
    for (int r = 0; r < kCpuRepeats; ++r) t.ms = std::min(t.ms, runRows(t.rows));
    return t;
}

ProbeSampler probeSampler(VkFilter filter, VkSamplerMipmapMode mip, float anisotropy = 0.0f) {
    ProbeSampler s;
    s.magFilter = s.minFilter = filter;
    s.mipmapMode = mip;
    s.anisotropy = anisotropy;
    return s;
}

ref::SamplerState refSampler(ref::Filter filter, ref::MipmapMode mip) {
    ref::SamplerState s;
    s.magFilter = s.minFilter = filter;
    s.mipmapMode = mip;
    return s;
}

struct Row {
    std::string name;
    double lookups = 0, ms = 0, coldMs = -1;
    std::string check;
};

// The receding plane of the error table: screen position (sx, sy) in [0, n)^2, far at the top.
// Depth z = 1 / (sy / n + 0.25) runs from 0.8 to 4; u = (sx / n - 0.5) z / 2, v = z / 2, rotated
// by kAngle. The LOD runs from about -0.3 (bottom) to 4 (top, 4:1 anisotropic).
struct PlanePoint {
    glm::dvec2 uv, dx, dy;  // d uv / d screen x, d uv / d screen y
};
PlanePoint planeAt(double sx, double sy, int n) {
    const double px = sx / n - 0.5, w = sy / n + 0.25, z = 1.0 / w;
    const double a = 0.5, b = 0.5;
    const glm::dvec2 uv(px * z * a, z * b);
    const glm::dvec2 dx(z * a / n, 0.0);
    const glm::dvec2 dy(-px * a / (w * w * n), -b / (w * w * n));
    const double c = std::cos(kAngle), s = std::sin(kAngle);
    auto rot = [&](glm::dvec2 v) { return glm::dvec2(c * v.x - s * v.y, s * v.x + c * v.y); };
    return {rot(uv) + glm::dvec2(0.123, 0.377), rot(dx), rot(dy)};
}

Status runBench(Context& ctx, ShaderCompiler& compiler, int width, int height) {
    const char* lpThreads = std::getenv("LP_NUM_THREADS");
    const int cpuThreads = int(std::max(1u, std::thread::hardware_concurrency()));
    const float maxAniso = ctx.limits().maxSamplerAnisotropy;
    const float aniso = std::min(kAnisotropy, maxAniso);

    TEXMAP_TRY_ASSIGN(std::unique_ptr<TextureProbe> probe, TextureProbe::create(ctx, compiler));
    TEXMAP_TRY_ASSIGN(
        std::vector<std::vector<uint8_t>> levels,
        probe->setTexture(ImageKind::Image2D, kTextureSize, kTextureSize, 1, makeTexels(), true));
    const ref::Texture texture = toReference(levels);
    TempFile tiff;
    tiff.path = (std::filesystem::temp_directory_path() /
                 ("texmap-bench-filtering-" + std::to_string(getpid()) + ".tif"))
                    .string();
    TEXMAP_TRY(writeMipTiff(tiff.path, levels));

    // The coherent grid: lookup (x, y) at uv = R(kAngle) * (x + 0.5, y + 0.5) * step + offset, with
    // step = 2^1.5 texels of level 0, so that an isotropic footprint has LOD 1.5.
    const double step = std::exp2(kTrilinearLod) / kTextureSize;
    const double c = std::cos(kAngle), s = std::sin(kAngle);
    const glm::vec4 dIsoX(float(c * step), float(s * step), 0, 0),
        dIsoY(float(-s * step), float(c * step), 0, 0);
    const glm::vec4 dAnX = dIsoX * float(kAnisoRatio), dAnY = dIsoY;
    const size_t count = size_t(width) * height;
    std::vector<ProbeLookup> lookups(count);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double px = (x + 0.5) * step, py = (y + 0.5) * step;
            ProbeLookup& l = lookups[size_t(y) * width + x];
            l.coord =
                glm::vec4(float(c * px - s * py + 0.123), float(s * px + c * py + 0.377), 0, 0);
            l.dx = dAnX;
            l.dy = dAnY;
        }
    auto setLod = [&](float lod) {
        for (ProbeLookup& l : lookups) l.coord.w = lod;
    };

    std::printf(
        "texture %dx%d RGBA8 UNORM, %zu levels (GPU blit mips; the CPU reference and OIIO read the "
        "same levels back), checker of %d-texel cells + noise\n",
        kTextureSize, kTextureSize, levels.size(), kCell);
    std::printf(
        "lookups: %dx%d = %.2f M, coherent grid rotated %.1f deg, %.2f texels per step (LOD %.1f); "
        "textureGrad rows: %.0f:1 footprint (plain trilinear LOD %.1f, anisotropic LOD %.1f)\n",
        width, height, count / 1e6, kAngle * 180 / M_PI, step * kTextureSize, kTrilinearLod,
        kAnisoRatio, kTrilinearLod + std::log2(kAnisoRatio), kTrilinearLod);
    std::printf(
        "maxSamplerAnisotropy %.0f (aniso rows use %.0fx); LP_NUM_THREADS=%s; CPU threads %d\n\n",
        maxAniso, aniso, lpThreads ? lpThreads : "(unset: all cores)", cpuThreads);

    std::vector<Row> rows;
    // --- GPU, hardware sampler and lecture lookups.
    const ProbeSampler nearest = probeSampler(VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST),
                       bilinear = probeSampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST),
                       trilinear = probeSampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR),
                       anisotropic =
                           probeSampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, aniso);
    struct GpuRow {
        std::string name;
        ProbeMode mode;
        ProbeSampler sampler;
        float lod;
    };
    const std::string anisoName = "GPU hw anisotropic " + fmt("%.0f", aniso) + "x (textureGrad, " +
                                  fmt("%.0f", kAnisoRatio) + ":1)";
    const GpuRow gpuRows[] = {
        {"GPU hw nearest (textureLod 0)", ProbeMode::Lod2D, nearest, 0.0f},
        {"GPU hw bilinear, mip nearest (textureLod 0)", ProbeMode::Lod2D, bilinear, 0.0f},
        {"GPU hw trilinear (textureLod 1.5)", ProbeMode::Lod2D, trilinear, float(kTrilinearLod)},
        {anisoName, ProbeMode::Grad2D, anisotropic, 0.0f},
        {"GPU hw trilinear (textureGrad, " + fmt("%.0f", kAnisoRatio) + ":1)", ProbeMode::Grad2D,
         trilinear, 0.0f},
        {"GPU lecture nearest (texelFetch, level 0)", ProbeMode::LectureNearest, nearest, 0.0f},
        {"GPU lecture bilinear (texelFetch, level 0)", ProbeMode::LectureBilinear, nearest, 0.0f},
        {"GPU lecture trilinear (texelFetch, LOD 1.5)", ProbeMode::LectureTrilinear, nearest,
         float(kTrilinearLod)},
    };
    std::vector<std::vector<glm::vec4>> gpuValues;  // by gpuRows index
    double hwBilinearMs = 0, lectureBilinearMs = 0;
    for (const GpuRow& g : gpuRows) {
        setLod(g.lod);
        TEXMAP_TRY_ASSIGN(GpuTiming t, timeGpu(*probe, g.mode, g.sampler, lookups));
        rows.push_back({g.name, double(count), t.ms, t.coldMs, ""});
        if (g.mode == ProbeMode::Lod2D && g.sampler.mipmapMode == VK_SAMPLER_MIPMAP_MODE_NEAREST &&
            g.sampler.magFilter == VK_FILTER_LINEAR)
            hwBilinearMs = t.ms;
        if (g.mode == ProbeMode::LectureBilinear) lectureBilinearMs = t.ms;
        gpuValues.push_back(std::move(t.values));
    }
    setLod(0.0f);

    // --- CPU reference, sampleLod in double precision, on the same (float) coordinates.
    struct CpuFilter {
        const char* name;
        ref::SamplerState sampler;
        double lod;
        size_t gpuRow, lectureRow;  // the GPU rows doing the same work
    };
    const CpuFilter cpuFilters[] = {
        {"nearest", refSampler(ref::Filter::Nearest, ref::MipmapMode::Nearest), 0.0, 0, 5},
        {"bilinear", refSampler(ref::Filter::Linear, ref::MipmapMode::Nearest), 0.0, 1, 6},
        {"trilinear", refSampler(ref::Filter::Linear, ref::MipmapMode::Linear), kTrilinearLod, 2,
         7},
    };
    std::vector<std::vector<glm::vec4>> cpuValues;
    std::vector<int> cpuRowsDone;
    for (const CpuFilter& f : cpuFilters) {
        std::vector<glm::vec4> values(count);
        int done = 0;
        for (int threads : {1, cpuThreads}) {
            if (threads == cpuThreads && threads == 1 && done) break;
            auto body = [&](int y) {
                for (int x = 0; x < width; ++x) {
                    const size_t i = size_t(y) * width + x;
                    const glm::vec4& p = lookups[i].coord;
                    values[i] = glm::vec4(
                        ref::sampleLod(texture, f.sampler, glm::dvec3(p.x, p.y, 0.0), f.lod));
                }
            };
            const CpuTiming t = timeCpu(height, width, threads, body);
            done = std::max(done, t.rows);
            rows.push_back({std::string("CPU reference (double) ") + f.name + ", " +
                                std::to_string(threads) + (threads == 1 ? " thread" : " threads"),
                            double(t.rows) * width, t.ms, -1, ""});
        }
        cpuValues.push_back(std::move(values));
        cpuRowsDone.push_back(done);
    }
    // Equal work: the GPU rows against the CPU reference on the lookups the CPU did.
    for (size_t k = 0; k < std::size(cpuFilters); ++k) {
        const size_t n = size_t(cpuRowsDone[k]) * width;
        for (size_t g : {cpuFilters[k].gpuRow, cpuFilters[k].lectureRow})
            rows[g].check = "rms vs CPU " + fmt("%.3f", rmsRgb255(gpuValues[g], cpuValues[k], n)) +
                            "/255 (" + fmt("%.2f", n / 1e6) + " M)";
    }

    // --- OpenImageIO TextureSystem on the same texels and coordinates.
    OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
    if (!ts) return makeError("OIIO: cannot create a TextureSystem");
    struct TsGuard {
        OIIO::TextureSystem* ts;
        ~TsGuard() { OIIO::TextureSystem::destroy(ts); }
    } tsGuard{ts};
    OIIO::TextureSystem::TextureHandle* handle = ts->get_texture_handle(OIIO::ustring(tiff.path));
    if (!handle || !ts->good(handle))
        return makeError("OIIO: cannot open " + tiff.path + ": " + ts->geterror());
    struct OiioFilter {
        std::string name;
        OIIO::TextureOpt::InterpMode interp;
        OIIO::TextureOpt::MipMode mip;
        bool anisoFootprint;
        int cpuFilter;  // index into cpuFilters for the check, or -1
    };
    const OiioFilter oiioFilters[] = {
        {"closest (no mip)", OIIO::TextureOpt::InterpClosest, OIIO::TextureOpt::MipModeNoMIP, false,
         0},
        {"bilinear (no mip)", OIIO::TextureOpt::InterpBilinear, OIIO::TextureOpt::MipModeNoMIP,
         false, 1},
        {"trilinear (LOD 1.5)", OIIO::TextureOpt::InterpBilinear,
         OIIO::TextureOpt::MipModeTrilinear, false, 2},
        {"aniso " + fmt("%.0f", aniso) + "x (" + fmt("%.0f", kAnisoRatio) + ":1 footprint)",
         OIIO::TextureOpt::InterpBilinear, OIIO::TextureOpt::MipModeAniso, true, -1},
    };
    for (const OiioFilter& f : oiioFilters) {
        OIIO::TextureOpt opt;
        opt.swrap = opt.twrap = OIIO::TextureOpt::WrapPeriodic;
        opt.interpmode = f.interp;
        opt.mipmode = f.mip;
        opt.anisotropic = int(aniso);
        const glm::vec4 dx = f.anisoFootprint ? dAnX : dIsoX, dy = f.anisoFootprint ? dAnY : dIsoY;
        std::vector<glm::vec4> values(count);
        std::atomic<bool> failed{false};
        auto body = [&](int y) {
            OIIO::TextureSystem::Perthread* thread = ts->get_perthread_info();
            OIIO::TextureOpt o = opt;
            for (int x = 0; x < width; ++x) {
                const size_t i = size_t(y) * width + x;
                const glm::vec4& p = lookups[i].coord;
                float r[4];
                if (!ts->texture(handle, thread, o, p.x, p.y, dx.x, dx.y, dy.x, dy.y, 4, r))
                    failed = true;
                values[i] = glm::vec4(r[0], r[1], r[2], r[3]);
            }
        };
        int done = 0;
        for (int threads : {1, cpuThreads}) {
            if (threads == cpuThreads && threads == 1 && done) break;
            const CpuTiming t = timeCpu(height, width, threads, body);
            if (failed) return makeError("OIIO: texture lookup failed: " + ts->geterror());
            done = std::max(done, t.rows);
            rows.push_back({"OIIO TextureSystem, " + f.name + ", " + std::to_string(threads) +
                                (threads == 1 ? " thread" : " threads"),
                            double(t.rows) * width, t.ms, -1, ""});
        }
        if (f.cpuFilter >= 0) {
            const size_t n = size_t(std::min(done, cpuRowsDone[f.cpuFilter])) * width;
            rows[rows.size() - (cpuThreads > 1 ? 2 : 1)].check =
                "rms vs CPU " + fmt("%.3f", rmsRgb255(values, cpuValues[f.cpuFilter], n)) +
                "/255 (" + fmt("%.2f", n / 1e6) + " M)";
        }
    }

    const double hwBilinearRate = count / (hwBilinearMs * 1e-3);
    std::printf("%-56s %9s %10s %11s %9s %9s  %s\n", "variant", "Mlookups", "time ms", "Mlookups/s",
                "x hw bil", "cold ms", "equal-work check");
    for (const Row& r : rows) {
        const double rate = r.lookups / (r.ms * 1e-3);
        std::printf("%-56s %9.2f %10.2f %11.1f %9.3f %9s  %s\n", r.name.c_str(), r.lookups / 1e6,
                    r.ms, rate / 1e6, rate / hwBilinearRate,
                    r.coldMs >= 0 ? fmt("%.2f", r.coldMs).c_str() : "-", r.check.c_str());
    }
    const double ratio = lectureBilinearMs / hwBilinearMs;
    std::printf(
        "\nwritten-out GLSL bilinear / hardware bilinear: %.2f ms / %.2f ms = %.2fx (goal <= "
        "1.5x): %s\n",
        lectureBilinearMs, hwBilinearMs, ratio, ratio <= 1.5 ? "PASS" : "MISS");

    // --- Error against run time on the receding plane.
    const size_t planeCount = size_t(kPlaneSize) * kPlaneSize;
    std::vector<ProbeLookup> plane(planeCount), planeLod0(planeCount);
    ref::SamplerState refTrilinear = refSampler(ref::Filter::Linear, ref::MipmapMode::Linear);
    refTrilinear.minLod = -1000.0;  // the printed range shows magnification too
    double lodMin = 1e30, lodMax = -1e30;
    for (int y = 0; y < kPlaneSize; ++y)
        for (int x = 0; x < kPlaneSize; ++x) {
            const PlanePoint p = planeAt(x + 0.5, y + 0.5, kPlaneSize);
            ProbeLookup& l = plane[size_t(y) * kPlaneSize + x];
            l.coord = glm::vec4(float(p.uv.x), float(p.uv.y), 0.0f, 0.0f);
            l.dx = glm::vec4(float(p.dx.x), float(p.dx.y), 0.0f, 0.0f);
            l.dy = glm::vec4(float(p.dy.x), float(p.dy.y), 0.0f, 0.0f);
            const double lod = ref::computeLod(texture, refTrilinear, glm::dvec3(glm::vec3(l.dx)),
                                               glm::dvec3(glm::vec3(l.dy)));
            lodMin = std::min(lodMin, lod);
            lodMax = std::max(lodMax, lod);
            planeLod0[size_t(y) * kPlaneSize + x] = l;
            l.coord.w = float(std::max(lod, 0.0));  // for the lecture's trilinear (clamps it too)
        }
    const ref::SamplerState refBilinear = refSampler(ref::Filter::Linear, ref::MipmapMode::None);
    std::vector<glm::vec4> truth(planeCount);
    const auto truthStart = Clock::now();
    ref::parallelFor(kPlaneSize, cpuThreads, [&](int y) {
        for (int x = 0; x < kPlaneSize; ++x) {
            glm::dvec4 sum(0.0);
            for (int j = 0; j < kSuper; ++j)
                for (int i = 0; i < kSuper; ++i) {
                    const PlanePoint p =
                        planeAt(x + (i + 0.5) / kSuper, y + (j + 0.5) / kSuper, kPlaneSize);
                    sum += ref::sampleLevel(texture, refBilinear, 0, ref::Filter::Linear,
                                            glm::dvec3(p.uv, 0.0));
                }
            truth[size_t(y) * kPlaneSize + x] = glm::vec4(sum / double(kSuper * kSuper));
        }
    });
    const double truthMs = msSince(truthStart);
    std::printf(
        "\nerror against run time: %dx%d lookups of a receding plane (LOD %.1f to %.1f, up to 4:1 "
        "anisotropic), textureGrad with the plane's derivatives;\nRMSE of RGB against a %dx "
        "supersampled CPU reference (box of %dx%d bilinear sub-lookups at level 0; %.0f ms on %d "
        "threads)\n",
        kPlaneSize, kPlaneSize, lodMin, lodMax, kSuper * kSuper, kSuper, kSuper, truthMs,
        cpuThreads);
    struct ErrRow {
        std::string name;
        ProbeMode mode;
        ProbeSampler sampler;
        bool lod0;
    };
    std::vector<ErrRow> errRows = {
        {"GPU hw nearest, level 0 (textureLod 0)", ProbeMode::Lod2D, nearest, true},
        {"GPU hw bilinear, level 0 (textureLod 0)", ProbeMode::Lod2D, bilinear, true},
        {"GPU hw nearest, mip nearest (textureGrad)", ProbeMode::Grad2D, nearest, false},
        {"GPU hw bilinear, mip nearest (textureGrad)", ProbeMode::Grad2D, bilinear, false},
        {"GPU hw trilinear (textureGrad)", ProbeMode::Grad2D, trilinear, false},
    };
    for (float a : {2.0f, 4.0f, 8.0f, 16.0f})
        if (a <= maxAniso)
            errRows.push_back(
                {"GPU hw anisotropic " + fmt("%.0f", a) + "x (textureGrad)", ProbeMode::Grad2D,
                 probeSampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, a), false});
    errRows.push_back({"GPU lecture trilinear (texelFetch, reference's LOD)",
                       ProbeMode::LectureTrilinear, nearest, false});
    std::printf("%-56s %10s %11s %9s %14s\n", "mode", "time ms", "Mlookups/s", "cold ms",
                "RMSE (1/255)");
    for (const ErrRow& e : errRows) {
        TEXMAP_TRY_ASSIGN(GpuTiming t,
                          timeGpu(*probe, e.mode, e.sampler, e.lod0 ? planeLod0 : plane));
        std::printf("%-56s %10.3f %11.1f %9.2f %14.2f\n", e.name.c_str(), t.ms,
                    planeCount / (t.ms * 1e-3) / 1e6, t.coldMs,
                    rmsRgb255(t.values, truth, planeCount));
    }
    std::printf(
        "\n(GPU time: timestamps around one dispatch of one lookup per invocation, which reads its "
        "48-byte lookup and writes 16 bytes; best of %d after a cold run, 'cold' includes "
        "lavapipe's JIT. CPU and OIIO: wall time of a prefix of the same lookups sized to ~%.0f ms "
        "by a pilot run, best of %d; Mlookups/s scales by the count. rms: RGB, over the lookups "
        "the CPU reference did. The probe's per-lookup buffer read and write are part of every "
        "GPU time: they are not separated here.)\n",
        kGpuRepeats, kCpuRunMs, kCpuRepeats);
    return Ok{};
}

}  // namespace

// Whole frames of assets/scenes/filtering.json at 1280x720, trilinear beside nearest and bilinear:
// GPU time from timestamps, best of 5 warm frames. (Anisotropic 4x is left out: on lavapipe one
// such frame took 71 s, the horizon's footprints are huge.)
Status frameTimes(Context& ctx, ShaderCompiler& compiler) {
    const std::string path = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/filtering.json";
    std::printf("\nwhole frame: %s at 1280x720, GPU time of the draws (best of 5 warm frames)\n",
                path.c_str());
    const std::pair<const char*, std::vector<std::string>> variants[] = {
        {"nearest", {"materials.floor.filter=nearest", "materials.carved.filter=nearest"}},
        {"bilinear", {"materials.floor.filter=bilinear"}},
        {"trilinear", {}},
    };
    double nearestMs = 0;
    for (const auto& [name, overrides] : variants) {
        TEXMAP_TRY_ASSIGN(Scene scene, loadScene(path, overrides));
        TEXMAP_TRY_ASSIGN(std::unique_ptr<Renderer> renderer,
                          Renderer::create(ctx, compiler, scene));
        double best = 1e30, cold = 0;
        for (int i = 0; i < 6; ++i) {
            RenderTimings t;
            TEXMAP_TRY(renderer->render({1280, 720, 1}, &t).ok()
                           ? Status(Ok{})
                           : Status(makeError("render failed")));
            if (i == 0)
                cold = t.gpuMs;
            else
                best = std::min(best, t.gpuMs);
        }
        if (std::string(name) == "nearest") nearestMs = best;
        std::printf("  %-28s %8.2f ms   (x %.2f of nearest; cold %.1f ms)\n", name, best,
                    nearestMs > 0 ? best / nearestMs : 0.0, cold);
    }
    return Ok{};
}

int commandBenchFiltering(Context& ctx, ShaderCompiler& compiler, int gridWidth, int gridHeight) {
    Status status = runBench(ctx, compiler, gridWidth, gridHeight);
    if (status) status = frameTimes(ctx, compiler);
    if (!status) {
        std::fprintf(stderr, "texmap: bench filtering: %s\n", status.error().message.c_str());
        return 1;
    }
    return 0;
}

}  // namespace texmap
