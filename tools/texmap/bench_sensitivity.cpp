#include "bench_sensitivity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli.h"
#include "core/features.h"
#include "memory_check.h"
// The scene tests' comparison (reference options from the device's limits, the width caps), so
// that the sweep measures exactly what the tests judge.
#include "../../tests/scene_comparison.h"

namespace texmap::cli {

namespace {

const char* const kSensitivityUsage =
    R"(usage: texmap bench sensitivity [SCENE...] [--size WxH] [--spp N] [--path P]
                               [--device D] [--validate|--no-validate]
Graded defects injected into the GPU side only (core/defects.h), each frame compared with the CPU
reference under the scene tests' comparison; one Markdown table per defect family, a row per
scene, a column per size. A cell is "F / R, m": F failing pixels, R of them inside the family's
bound rule, m the point-value layer's largest |mean signed error| / bound over RGB, then "PV"
where the point-value layer fails (mean or RMSE). The last columns name the smallest size with a
failing pixel inside the rule and the smallest the point-value layer catches.
  SCENE       files in assets/scenes/ or paths (default: filtering.json globe.json
              boxtextured.json phong.json)
  --size WxH  frame size (default 160x90)
  --spp N     samples per pixel, a square (default 1)
  --path P    raster (default) or compute
The validation layer is required, as for the tests (--no-validate turns it off).
See docs/sensitivity.md.
)";

const std::vector<std::string> kDefaultScenes = {"filtering.json", "globe.json", "boxtextured.json",
                                                 "phong.json"};

// One size of a graded defect: its label in the table and the defect's name.
struct Grade {
    const char* label;
    const char* defect;
};

// A graded defect family and the bound rule whose pixels it must fail in (-1: any pixel).
struct Family {
    const char* title;
    int rule;              // BoundRule index (frame.h), or -1
    bool needsTextures2D;  // only scenes that sample a 2D texture can see it
    std::vector<Grade> grades;
};

std::vector<Family> families() {
    return {
        {"uv shift, texels of level 0 in u and in v (texture rule)",
         2,
         true,
         {{"1/8", "uv-shift-0.125-texel"},
          {"1/4", "uv-shift-0.25-texel"},
          {"1/2", "uv-shift-0.5-texel"},
          {"1", "uv-shift-1-texel"},
          {"2", "uv-shift-2-texel"}}},
        {"LOD bias, mip levels added to the samplers' (texture rule)",
         2,
         true,
         {{"1/8", "lod-bias-0.125"},
          {"1/4", "lod-bias-0.25"},
          {"1/2", "lod-bias-0.5"},
          {"1", "lod-bias-1"}}},
        {"normal tilt, degrees of the shading normal (no bound rule widens lighting: any pixel)",
         -1,
         false,
         {{"0.5", "normal-tilt-0.5deg"},
          {"1", "normal-tilt-1deg"},
          {"2", "normal-tilt-2deg"},
          {"4", "normal-tilt-4deg"}}},
        {"colour gain, percent on the final colour (every rule; point-value layer)",
         -1,
         false,
         {{"0.5%", "color-gain-0.5pct"},
          {"1%", "color-gain-1pct"},
          {"2%", "color-gain-2pct"},
          {"4%", "color-gain-4pct"}}},
    };
}

// One comparison's figures.
struct Cell {
    size_t failing = 0, inRule = 0;
    double meanRatio = 0;  // max over RGB of |mean signed| / bound
    bool pointCaught = false;
};

Cell cellOf(const CompareStats& s, int rule) {
    Cell c;
    c.failing = s.failing;
    c.inRule = rule < 0 ? s.failing : s.ruleFailing[rule];
    for (int ch = 0; ch < 3; ++ch)
        if (s.point.meanBound[ch] > 0)
            c.meanRatio =
                std::max(c.meanRatio, std::abs(s.point.meanSigned[ch]) / s.point.meanBound[ch]);
    c.pointCaught = !s.point.withinBounds();
    return c;
}

std::string text(const Cell& c) {
    char b[96];
    std::snprintf(b, sizeof b, "%zu / %zu, %.2f%s", c.failing, c.inRule, c.meanRatio,
                  c.pointCaught ? " PV" : "");
    return b;
}

std::string scenePathOf(const std::string& name) {
    return name.find('/') == std::string::npos ? test::scenePath(name) : name;
}

// One scene's row per family: its reference once, the clean GPU frame, then each grade.
struct SceneRows {
    std::string scene;
    std::vector<std::vector<Cell>> cells;  // [family][0 = clean, 1.. = grades]; empty: n/a
};

Result<SceneRows> measureScene(Gpu& gpu, const std::string& name, const Args& a,
                               const std::vector<Family>& fams) {
    SceneRows rows;
    rows.scene = name;
    TEXMAP_TRY_ASSIGN(Scene scene, loadScene(scenePathOf(name)));
    const int k = samplesPerAxis(a);
    TEXMAP_TRY_ASSIGN(test::SceneReference ref,
                      test::renderReference(*gpu.context, scene, a.width, a.height, k, a.path));
    RendererOptions options;
    options.path = a.path;
    TEXMAP_TRY_ASSIGN(test::SceneComparison clean,
                      test::compareGpuFrame(*gpu.context, *gpu.compiler, scene, ref, k, options));
    const bool textured = deriveFeatures(scene).textures2D;
    for (const Family& f : fams) {
        std::vector<Cell> cells;
        if (!f.needsTextures2D || textured) {
            cells.push_back(cellOf(clean.stats, f.rule));
            for (const Grade& g : f.grades) {
                RendererOptions o = options;
                o.defects = {g.defect};
                TEXMAP_TRY_ASSIGN(
                    test::SceneComparison c,
                    test::compareGpuFrame(*gpu.context, *gpu.compiler, scene, ref, k, o));
                cells.push_back(cellOf(c.stats, f.rule));
            }
        }
        rows.cells.push_back(std::move(cells));
    }
    std::fprintf(stderr, "bench sensitivity: %s measured\n", name.c_str());
    return rows;
}

void printFamily(const Family& f, size_t index, const std::vector<SceneRows>& scenes) {
    std::printf("\n%s\n\n| scene | clean |", f.title);
    for (const Grade& g : f.grades) std::printf(" %s |", g.label);
    std::printf(" smallest caught, pixels in rule | smallest caught, point values |\n|---|---|");
    for (size_t i = 0; i < f.grades.size() + 2; ++i) std::printf("---|");
    std::printf("\n");
    for (const SceneRows& s : scenes) {
        const std::vector<Cell>& cells = s.cells[index];
        std::printf("| %s |", s.scene.c_str());
        if (cells.empty()) {
            std::printf(" n/a (no 2D texture) |\n");
            continue;
        }
        std::string byPixels = "none", byPoint = "none";
        for (size_t i = 0; i < cells.size(); ++i) {
            std::printf(" %s |", text(cells[i]).c_str());
            if (i == 0) continue;
            if (byPixels == "none" && cells[i].inRule > 0) byPixels = f.grades[i - 1].label;
            if (byPoint == "none" && cells[i].pointCaught) byPoint = f.grades[i - 1].label;
        }
        std::printf(" %s | %s |\n", byPixels.c_str(), byPoint.c_str());
    }
}

}  // namespace

bool isSensitivityCommand(const char* word) {
    return std::strcmp(word, "sensitivity") == 0;
}

int commandBenchSensitivity(int argc, char** argv) {
    for (int i = 3; i < argc; ++i)
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            std::fputs(kSensitivityUsage, stdout);
            return 0;
        }
    auto parsed = parseArgs(argc, argv);
    if (!parsed) return fail(parsed.error().message + "\n" + kSensitivityUsage, kExitUsage);
    Args a = *parsed;
    if (a.width == 1280 && a.height == 720) a.width = 160, a.height = 90;  // the default size
    std::vector<std::string> names(a.positional.begin() + 1, a.positional.end());
    if (names.empty()) names = kDefaultScenes;
    if (int refused = refuseBenchOverLimit(a, "sensitivity")) return refused;
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    printDevice(*gpu->context);
    std::printf("bench sensitivity: %dx%d, %d sample(s) per pixel, %s path\n", a.width, a.height,
                a.spp, a.path == RenderPath::Compute ? "compute" : "raster");
    const std::vector<Family> fams = families();
    std::vector<SceneRows> scenes;
    for (const std::string& name : names) {
        auto rows = measureScene(*gpu, name, a, fams);
        if (!rows) return fail("bench sensitivity: " + name + ": " + rows.error().message);
        scenes.push_back(std::move(*rows));
    }
    for (size_t i = 0; i < fams.size(); ++i) printFamily(fams[i], i, scenes);
    return checkValidation(*gpu->context);
}

}  // namespace texmap::cli
