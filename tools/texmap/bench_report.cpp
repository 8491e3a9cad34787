// texmap bench report and texmap bench merge (bench_report.h). The sweep runs in two phases so
// that nothing else loads the CPU while lavapipe is timed: first every reference the points need
// (from the cache or rendered on all cores), then every point on the GPU.
#include "bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "memory_check.h"
#include "report_error.h"
#include "report_measure.h"
#include "report_output.h"
#include "report_plan.h"
#include "report_progress.h"

namespace texmap::cli {

namespace fs = std::filesystem;
using namespace texmap::report;

const char* const kReportUsage = R"(usage:
  texmap bench report [SCENE...] [--size WxH] [--frames N] [--short] [--shard I/N] [--out DIR]
                      [--knobs NAME,NAME] [--reference-cache DIR|none] [--list] [common options]
  texmap bench merge SHARD.csv... [--out DIR]
Without scenes, every scene in assets/scenes. --size: the points' size (default 320x180);
--frames: timed warm frames per point (default 10, after 2 untimed); --short: the first and last
point of each knob at 64x36 with 2 frames (the ctest); --shard I/N: only the points whose index is
I mod N (0 <= I < N), written to DIR/report-shard-I-of-N.csv for texmap bench merge; --out: the
output folder (default out/report: report.csv, report.md); --knobs: only these knobs; --list:
print the knobs and points each scene has and stop. References are cached in --reference-cache
(default $TEXMAP_REFERENCE_CACHE, $XDG_CACHE_HOME/texmap/reference or ~/.cache/texmap/reference).
Validation is off unless --validate (a benchmark). A run that stops part way (killed, out of
time) leaves its finished points in DIR/<its CSV>.partial; the same command again resumes there,
measuring only the points not finished (docs/report/scale-out.md).
)";

namespace {

struct ReportOptions {
    PlanOptions plan;
    int frames = 10, warmupFrames = 2;
    int shard = 0, shards = 1;
    std::string out = "out/report";
    std::string referenceCache = defaultReferenceCacheDir();
    bool list = false;
    Args common;
};

Status parseShard(const std::string& text, ReportOptions& o) {
    const size_t slash = text.find('/');
    char* end = nullptr;
    o.shard = int(std::strtol(text.c_str(), &end, 10));
    if (slash == std::string::npos || end != text.c_str() + slash)
        return makeError("--shard expects I/N, got \"" + text + "\"");
    o.shards = int(std::strtol(text.c_str() + slash + 1, &end, 10));
    if (*end || o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
        return makeError("--shard expects I/N with 0 <= I < N, got \"" + text + "\"");
    return Ok{};
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> out;
    size_t begin = 0;
    while (begin <= text.size()) {
        const size_t comma = std::min(text.find(',', begin), text.size());
        if (comma > begin) out.push_back(text.substr(begin, comma - begin));
        begin = comma + 1;
    }
    return out;
}

std::vector<std::string> exampleScenes() {
    std::vector<std::string> scenes;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(TEXMAP_SOURCE_DIR) / "assets/scenes", ec))
        if (e.path().extension() == ".json") scenes.push_back(e.path().string());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

// The report's own options are taken out; the rest (size, frames, out, device, validation,
// shaders, cache, scenes) goes through the common parser.
Result<ReportOptions> parseReportOptions(int argc, char** argv) {
    ReportOptions o;
    std::vector<char*> rest = {argv[0], argv[1]};
    bool sized = false, framed = false;
    for (int i = 3; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> Result<std::string> {
            if (i + 1 >= argc) return makeError(arg + " needs a value");
            return std::string(argv[++i]);
        };
        if (arg == "--short") {
            o.plan.shortRun = true;
        } else if (arg == "--list") {
            o.list = true;
        } else if (arg == "--shard") {
            TEXMAP_TRY_ASSIGN(std::string v, value());
            TEXMAP_TRY(parseShard(v, o));
        } else if (arg == "--knobs") {
            TEXMAP_TRY_ASSIGN(std::string v, value());
            o.plan.knobs = splitList(v);
        } else if (arg == "--reference-cache") {
            TEXMAP_TRY_ASSIGN(o.referenceCache, value());
            if (o.referenceCache == "none") o.referenceCache.clear();
        } else {
            sized = sized || arg == "--size";
            framed = framed || arg == "--frames";
            rest.push_back(argv[i]);
        }
    }
    TEXMAP_TRY_ASSIGN(o.common, parseArgs(int(rest.size()), rest.data()));
    if (o.common.validate == -1)
        o.common.validate = 0;  // a benchmark: the layer's overhead is
                                // not part of the figures
    o.plan.width = sized ? o.common.width : o.plan.shortRun ? 64 : 320;
    o.plan.height = sized ? o.common.height : o.plan.shortRun ? 36 : 180;
    o.frames = framed ? o.common.frames : o.plan.shortRun ? 2 : 10;
    if (o.plan.shortRun) o.warmupFrames = 1;
    if (!o.common.out.empty()) o.out = o.common.out;
    o.plan.scenes = o.common.positional.empty() ? exampleScenes() : o.common.positional;
    if (o.plan.scenes.empty()) return makeError("no scenes (none given, none in assets/scenes)");
    return o;
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
    return out;
}

std::string fixed(double v, int digits = 3) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
    return buffer;
}

int listPlan(const std::vector<PlannedPoint>& plan) {
    const ReferenceRequest truth;
    std::printf("truth: %s, its own error from %s against it; resolved from %gx that error\n",
                samplePatternName(truth).c_str(), samplePatternName(convergenceTwin(truth)).c_str(),
                kResolvedFactor);
    std::string scene, knob;
    for (const PlannedPoint& p : plan) {
        if (p.sceneName != scene) std::printf("%s:\n", (scene = p.sceneName).c_str()), knob.clear();
        if (p.knob->name != knob)
            std::printf("  %s (truth: %s): %s\n", (knob = p.knob->name).c_str(),
                        truthName(p.knob->truth), p.knob->what);
        std::printf("    %4d %-22s %dx%d, %d spp  %s%s\n", p.index, p.point.label.c_str(), p.width,
                    p.height, p.point.samplesPerAxis * p.point.samplesPerAxis,
                    joined(p.point.overrides, " ").c_str(),
                    p.point.defects.empty() ? "" : (" defect " + *p.point.defects.begin()).c_str());
    }
    return 0;
}

// What a run did, counted for its last line: a rerun after a kill shows there that it measured
// only the points the killed run had not finished, and rendered only the references that were
// not in the cache.
struct RunCounts {
    int pointsResumed = 0, pointsMeasured = 0;
    int referencesFromCache = 0, referencesRendered = 0, entriesDiscarded = 0;
};

// Phase 1: every reference the points need, by request id.
Result<std::map<std::string, ReferenceResult>> references(
    const std::vector<ReferenceRequest>& requests, ReferenceCache& cache, Progress& progress,
    RunCounts& counts) {
    std::map<std::string, ReferenceResult> out;
    for (const ReferenceRequest& r : requests) {
        const std::string id = requestId(r);
        progress.startReference(fs::path(r.scenePath).stem().string() + " " + samplePatternName(r));
        TEXMAP_TRY_ASSIGN(ReferenceResult result, cache.get(r));
        progress.finishReference();
        ++(result.fromCache ? counts.referencesFromCache : counts.referencesRendered);
        if (!result.discarded.empty()) ++counts.entriesDiscarded;
        progress.log(
            "reference " + fs::path(r.scenePath).stem().string() + " " + std::to_string(r.width) +
            "x" + std::to_string(r.height) + " " + samplePatternName(r) + ": " +
            (result.fromCache ? "from the cache"
                              : "rendered in " + fixed(result.renderMs / 1000.0, 1) + " s") +
            " (" + result.key.substr(0, 12) + ")" +
            (result.discarded.empty() ? "" : ", its cache entry discarded: " + result.discarded));
        out[id] = std::move(result);
    }
    return out;
}

std::vector<ReferenceRequest> neededReferences(const std::vector<PlannedPoint>& points) {
    std::vector<ReferenceRequest> requests;
    std::vector<std::string> ids;
    auto add = [&](const ReferenceRequest& r) {
        const std::string id = requestId(r);
        if (std::find(ids.begin(), ids.end(), id) != ids.end()) return;
        ids.push_back(id);
        requests.push_back(r);
    };
    for (const PlannedPoint& p : points) {
        add(p.truth);
        if (p.convergence) add(convergenceTwin(p.truth));
    }
    return requests;
}

// The columns that say which point of which sweep a row is, and what its truth is: equal in a
// killed run's rows and in this run's for the same point (resumeRows()).
const char* const kIdentityColumns[] = {
    "point",     "points_total", "shard",  "scene",   "knob",      "truth",
    "setting",   "group",        "x",      "width",   "height",    "spp",
    "overrides", "defects",      "frames", "truth_k", "truth_key", "truth_overrides"};

Row pointIdentity(const PlannedPoint& p, const ReportOptions& o, int total,
                  const std::string& truthKey) {
    Row r;
    r["point"] = std::to_string(p.index);
    r["points_total"] = std::to_string(total);
    r["shard"] = std::to_string(o.shard) + "/" + std::to_string(o.shards);
    r["scene"] = p.sceneName;
    r["knob"] = p.knob->name;
    r["truth"] = truthName(p.knob->truth);
    r["setting"] = p.point.label;
    r["group"] = p.point.group;
    char x[32];
    std::snprintf(x, sizeof x, "%.10g", p.point.x);
    r["x"] = x;
    r["width"] = std::to_string(p.width);
    r["height"] = std::to_string(p.height);
    r["spp"] = std::to_string(p.point.samplesPerAxis * p.point.samplesPerAxis);
    r["overrides"] = joined(p.point.overrides, " ; ");
    r["defects"] =
        joined(std::vector<std::string>(p.point.defects.begin(), p.point.defects.end()), " ");
    r["frames"] = std::to_string(o.frames);
    r["truth_k"] = std::to_string(p.truth.samplesPerAxis);
    r["truth_key"] = truthKey;
    r["truth_overrides"] = joined(p.truth.overrides, " ; ");
    return r;
}

Row pointRow(const PlannedPoint& p, const ReportOptions& o, int total, const Measurement& m,
             const ErrorStats& e, const ReferenceResult& truth, const ErrorStats* convergence) {
    const Spread gpu = spreadOf(m.gpuMs), wall = spreadOf(m.wallMs);
    Row r = pointIdentity(p, o, total, truth.key);
    r["frames"] = std::to_string(m.gpuMs.size());
    r["gpu_ms"] = fixed(gpu.median, 4);
    r["gpu_ms_q1"] = fixed(gpu.q1, 4);
    r["gpu_ms_q3"] = fixed(gpu.q3, 4);
    r["gpu_ms_min"] = fixed(gpu.min, 4);
    r["gpu_ms_max"] = fixed(gpu.max, 4);
    r["wall_ms"] = fixed(wall.median, 4);
    r["build_ms"] = fixed(m.buildMs, 1);
    r["point_ms"] = fixed(m.pointMs, 1);
    r["rmse_255"] = fixed(e.rmse, 4);
    r["p999_255"] = fixed(e.p999, 4);
    r["max_255"] = fixed(e.max, 4);
    r["nan_pixels"] = std::to_string(e.nanPixels);
    r["truth_ms"] = fixed(truth.renderMs, 0);
    r["conv_rmse_255"] = convergence ? fixed(convergence->rmse, 4) : "";
    r["conv_max_255"] = convergence ? fixed(convergence->max, 4) : "";
    char phase[32];
    std::snprintf(phase, sizeof phase, "%.10g", p.truth.samplePhase);
    r["truth_phase"] = phase;
    return r;
}

// The CSV this run writes: its shard's, or the whole report's.
std::string outputCsv(const ReportOptions& o) {
    return o.shards > 1 ? o.out + "/report-shard-" + std::to_string(o.shard) + "-of-" +
                              std::to_string(o.shards) + ".csv"
                        : o.out + "/report.csv";
}

// The rows finished so far, rewritten (whole, atomic_file.h) after every point: what a rerun
// resumes from when this run is killed. Removed once the CSV itself is written.
std::string partialCsv(const ReportOptions& o) {
    return outputCsv(o) + ".partial";
}

void insertInPointOrder(Table& table, Row row) {
    const long point = std::strtol(row.at("point").c_str(), nullptr, 10);
    auto at = std::find_if(table.rows.begin(), table.rows.end(), [&](const Row& r) {
        return std::strtol(r.at("point").c_str(), nullptr, 10) > point;
    });
    table.rows.insert(at, std::move(row));
}

// The rows of an earlier run of this shard that stopped part way (killed, out of time), from
// its partial CSV. A row is taken only where it is the same point of the same sweep: every
// identity column (the truth's cache key included, so a changed scene, texture or reference
// makes the point new) equal to what this run would write; the others are measured again.
Result<Table> resumeRows(const std::vector<PlannedPoint>& mine, int total, const ReportOptions& o,
                         const ReferenceCache& cache, int& dropped) {
    Table resumed;
    std::error_code ec;
    const std::string partial = partialCsv(o);
    if (!fs::exists(partial, ec)) return resumed;
    auto earlier = readCsv(partial);
    if (!earlier) {
        std::printf("bench report: %s is not readable (%s): every point is measured\n",
                    partial.c_str(), earlier.error().message.c_str());
        return resumed;
    }
    std::map<std::string, const PlannedPoint*> byIndex;
    for (const PlannedPoint& p : mine) byIndex[std::to_string(p.index)] = &p;
    for (Row& row : earlier->rows) {
        auto planned = byIndex.find(row["point"]);
        bool same = planned != byIndex.end();
        if (same) {
            TEXMAP_TRY_ASSIGN(const std::string key, cache.key(planned->second->truth));
            const Row identity = pointIdentity(*planned->second, o, total, key);
            for (const char* column : kIdentityColumns)
                same = same && row[column] == identity.at(column);
        }
        if (!same) {
            ++dropped;
            continue;
        }
        byIndex.erase(planned);  // a point once
        insertInPointOrder(resumed, std::move(row));
    }
    return resumed;
}

// Validation messages of a device the sweep is done with: this error (the messages' count is
// printed), for which the report exits with kExitValidation.
const char* const kValidationStop = "the sweep stops at the validation messages";

Status closeGpu(std::optional<Gpu>& gpu) {
    const int status = gpu ? checkValidation(*gpu->context) : 0;
    gpu.reset();
    if (status != 0) return makeError(kValidationStop);
    return Ok{};
}

// Phase 2: the points on the GPU, each scene on a device of its own: one scene's pipelines and
// memory do not carry into the next scene's timings, and lavapipe (Mesa 22.3.6) crashed in
// vkCreateGraphicsPipelines for displacement.json's tessellation pipeline on a device that had
// drawn degenerate.json before (SIGBUS; the scene alone draws). Each finished point goes into
// `table` (which holds the resumed rows) and the partial CSV before its line is printed, so a
// point that printed its line is never measured again.
Status measureAll(const std::vector<PlannedPoint>& points, int total, const ReportOptions& o,
                  const std::map<std::string, ReferenceResult>& refs, Progress& progress,
                  Table& table, RunCounts& counts) {
    std::map<std::string, ErrorStats> convergence;
    std::optional<Gpu> device;
    std::string deviceScene;
    bool devicePrinted = false;
    for (const PlannedPoint& p : points) {
        if (!device || p.scenePath != deviceScene) {
            TEXMAP_TRY(closeGpu(device));
            TEXMAP_TRY_ASSIGN(Gpu opened, openGpu(o.common));
            device = std::move(opened);
            deviceScene = p.scenePath;
            if (!devicePrinted) {
                progress.log("");
                printDevice(*device->context);
                devicePrinted = true;
            }
        }
        Gpu& gpu = *device;
        const std::string what = p.sceneName + ": " + p.knob->name + " = " + p.point.label;
        progress.startPoint(what);
        MeasureOptions mo;
        mo.width = p.width;
        mo.height = p.height;
        mo.frames = o.frames;
        mo.warmupFrames = o.warmupFrames;
        auto m = measurePoint(*gpu.context, *gpu.compiler, p.scenePath, p.point, mo);
        if (!m) return makeError(what + ": " + m.error().message);
        const ReferenceResult& truth = refs.at(requestId(p.truth));
        TEXMAP_TRY_ASSIGN(const ErrorStats e, frameError(m->frame, truth.frame));
        const ErrorStats* conv = nullptr;
        if (p.convergence) {
            const std::string id = requestId(p.truth);
            if (!convergence.count(id)) {
                TEXMAP_TRY_ASSIGN(
                    convergence[id],
                    frameError(refs.at(requestId(convergenceTwin(p.truth))).frame, truth.frame));
                progress.log(p.sceneName + ": the truth's own error (" +
                             samplePatternName(convergenceTwin(p.truth)) + " against " +
                             samplePatternName(p.truth) + ") at " + std::to_string(p.width) + "x" +
                             std::to_string(p.height) + ": RMSE " + fixed(convergence[id].rmse, 4) +
                             "/255, max " + fixed(convergence[id].max, 2) +
                             "; resolved from RMSE " +
                             fixed(kResolvedFactor * convergence[id].rmse, 4));
            }
            conv = &convergence[id];
        }
        const Row r = pointRow(p, o, total, *m, e, truth, conv);
        insertInPointOrder(table, r);
        TEXMAP_TRY(writeCsv(partialCsv(o), table));
        ++counts.pointsMeasured;
        progress.finishPoint();
        progress.log("[" + std::to_string(p.index + 1) + "/" + std::to_string(total) + "] " + what +
                     ": gpu " + r.at("gpu_ms") + " ms [" + r.at("gpu_ms_q1") + "-" +
                     r.at("gpu_ms_q3") + "], RMSE " + fixed(e.rmse, 2) + "/255, p99.9 " +
                     fixed(e.p999, 1) + ", max " + fixed(e.max, 1) +
                     (e.nanPixels ? ", NaN pixels " + std::to_string(e.nanPixels) : ""));
    }
    TEXMAP_TRY(closeGpu(device));
    return Ok{};
}

Status writeOutputs(Table& table, const ReportOptions& o, bool complete) {
    const std::string csv = outputCsv(o);
    if (complete) markPareto(table);
    TEXMAP_TRY(writeCsv(csv, table));
    std::printf("wrote %s\n", csv.c_str());
    if (!complete) return Ok{};
    TEXMAP_TRY(writeText(o.out + "/report.md", markdownReport(table)));
    std::printf("wrote %s\n", (o.out + "/report.md").c_str());
    return Ok{};
}

std::vector<PlannedPoint> notYetMeasured(const std::vector<PlannedPoint>& mine,
                                         const Table& resumed) {
    std::vector<PlannedPoint> left;
    for (const PlannedPoint& p : mine) {
        const bool done = std::any_of(resumed.rows.begin(), resumed.rows.end(), [&](const Row& r) {
            return r.at("point") == std::to_string(p.index);
        });
        if (!done) left.push_back(p);
    }
    return left;
}

void printCounts(const RunCounts& c) {
    std::printf(
        "bench report: %d points resumed, %d measured; references: %d from the cache, %d "
        "rendered, %d cache entries discarded\n",
        c.pointsResumed, c.pointsMeasured, c.referencesFromCache, c.referencesRendered,
        c.entriesDiscarded);
}

int runReport(int argc, char** argv) {
    auto options = parseReportOptions(argc, argv);
    if (!options) return fail(options.error().message + "\n" + kReportUsage, kExitUsage);
    const ReportOptions& o = *options;
    auto plan = planReport(o.plan);
    if (!plan) return fail(plan.error().message);
    if (o.list) return listPlan(*plan);
    std::vector<PlannedPoint> mine;
    for (const PlannedPoint& p : *plan)
        if (p.index % o.shards == o.shard) mine.push_back(p);
    ReferenceCache cache(o.referenceCache);
    RunCounts counts;
    int dropped = 0;
    auto resumed = resumeRows(mine, int(plan->size()), o, cache, dropped);
    if (!resumed) return fail(resumed.error().message);
    Table table = std::move(*resumed);
    counts.pointsResumed = int(table.rows.size());
    const std::vector<PlannedPoint> left = notYetMeasured(mine, table);
    const auto requests = neededReferences(left);
    if (int refused = refuseReportOverLimit(o.common, left, requests)) return refused;
    std::printf(
        "bench report: %zu scenes, %zu of %zu points (shard %d/%d), %zu references, "
        "%dx%d, %d timed frames per point\n",
        o.plan.scenes.size(), mine.size(), plan->size(), o.shard, o.shards, requests.size(),
        o.plan.width, o.plan.height, o.frames);
    if (counts.pointsResumed > 0 || dropped > 0)
        std::printf(
            "bench report: resuming from %s: %d points finished there%s\n", partialCsv(o).c_str(),
            counts.pointsResumed,
            dropped
                ? (", " + std::to_string(dropped) + " rows of another sweep measured again").c_str()
                : "");
    std::fflush(stdout);  // before the first reference: a pipe (a job's log) shows it at once
    const auto start = Clock::now();
    {
        Progress progress(int(requests.size()), int(left.size()));
        auto refs = references(requests, cache, progress, counts);
        if (!refs) return fail(refs.error().message);
        auto measured = measureAll(left, int(plan->size()), o, *refs, progress, table, counts);
        if (!measured && measured.error().message == kValidationStop) return kExitValidation;
        if (!measured) return fail(measured.error().message);
    }
    const bool complete = o.shards == 1;
    if (auto written = writeOutputs(table, o, complete); !written)
        return fail(written.error().message);
    std::error_code ec;
    fs::remove(partialCsv(o), ec);
    printCounts(counts);
    std::printf("bench report: %.1f s\n", elapsedMs(start) / 1000.0);
    return 0;
}

int runMerge(int argc, char** argv) {
    std::string out = "out/report";
    std::vector<std::string> inputs;
    for (int i = 3; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (arg.rfind("--", 0) == 0)
            return fail("bench merge: unknown option " + arg + "\n" + kReportUsage, kExitUsage);
        else
            inputs.push_back(arg);
    }
    if (inputs.empty())
        return fail("bench merge needs the shards' CSV files\n" + std::string(kReportUsage),
                    kExitUsage);
    std::vector<Table> shards;
    for (const std::string& in : inputs) {
        auto t = readCsv(in);
        if (!t) return fail(t.error().message);
        shards.push_back(std::move(*t));
    }
    auto merged = mergeTables(shards);
    if (!merged) return fail("bench merge: " + merged.error().message);
    ReportOptions o;
    o.out = out;
    if (auto written = writeOutputs(*merged, o, true); !written)
        return fail(written.error().message);
    std::printf("merged %zu shards, %zu points\n", inputs.size(), merged->rows.size());
    return 0;
}

}  // namespace

bool isReportCommand(const std::string& subcommand) {
    return subcommand == "report" || subcommand == "merge";
}

int commandBenchReport(int argc, char** argv) {
    if (argc > 3 && (std::string(argv[3]) == "--help" || std::string(argv[3]) == "-h")) {
        std::fputs(kReportUsage, stdout);
        return 0;
    }
    return std::string(argv[2]) == "merge" ? runMerge(argc, argv) : runReport(argc, argv);
}

}  // namespace texmap::cli
