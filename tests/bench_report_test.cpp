// The short version of the error-against-run-time report (texmap bench report --short: the first
// and last point of each knob at 64x36, 2 timed frames, validation on) on a few example scenes,
// end to end: the CSV's rows, only the knobs each scene has (lists written out by hand), the
// plots tools/plot_report.py draws from the CSV, shards merged back, and render --check. No time
// is asserted (timed tests are not benchmarks).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "report_csv.h"

namespace {

namespace fs = std::filesystem;

struct CommandResult {
    int exitCode = -1;
    std::string output;
};

CommandResult run(const std::string& command) {
    CommandResult r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string scene(const char* name) {
    return std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + name;
}

// The report's CSV as rows of column -> field (the plain subset of CSV the report writes: a
// quoted field may hold commas and doubled quotes, never a newline).
std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
    return texmap::test::readReportCsv(path);
}

// Each check reads the report that BenchReport.ShortReportEndToEnd made (one run: ctest runs
// every test in its own process).
void expectFiniteRows(const fs::path& dir, const CommandResult& report) {
    const auto rows = readCsv((dir / "report.csv").string());
    ASSERT_FALSE(rows.empty());
    EXPECT_TRUE(fs::exists(dir / "report.md"));
    for (size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        EXPECT_EQ(r.at("point"), std::to_string(i));
        EXPECT_EQ(r.at("points_total"), std::to_string(rows.size()));
        EXPECT_EQ(r.at("frames"), "2");
        EXPECT_GT(std::stod(r.at("gpu_ms")), 0.0) << r.at("scene") << " " << r.at("setting");
        for (const char* c : {"rmse_255", "p999_255", "max_255"}) {
            const double v = std::stod(r.at(c));
            EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << c << " " << r.at("setting");
        }
        EXPECT_EQ(r.at("nan_pixels"), "0") << r.at("scene") << " " << r.at("setting");
        EXPECT_LE(std::stod(r.at("p999_255")), std::stod(r.at("max_255")));
        // The scene's own truth (the Fixed knobs', 16 x 16) carries its own error (8 x 8 of its
        // samples against all); the finest-setting, own-setting and same-sample truths none.
        EXPECT_EQ(r.at("conv_rmse_255").empty(), r.at("truth") != "fixed") << r.at("knob");
        if (r.at("truth") == "fixed") EXPECT_EQ(r.at("truth_k"), "16") << r.at("knob");
        // Every point is called resolved or not against a known truth error, and the front
        // holds resolved points only (issue 26).
        EXPECT_TRUE(r.at("resolved") == "0" || r.at("resolved") == "1") << r.at("setting");
        EXPECT_FALSE(r.at("truth_rmse_255").empty()) << r.at("setting");
        if (r.at("pareto") == "1") EXPECT_EQ(r.at("resolved"), "1") << r.at("setting");
    }
    // A fresh cache: the references were rendered, not read.
    EXPECT_NE(report.output.find("rendered in"), std::string::npos) << report.output;
}

void expectOnlyTheScenesKnobs(const fs::path& dir) {
    std::map<std::string, std::set<std::string>> knobs;
    std::map<std::string, int> points;
    for (const auto& r : readCsv((dir / "report.csv").string())) {
        knobs[r.at("scene")].insert(r.at("knob"));
        ++points[r.at("scene") + "/" + r.at("knob")];
    }
    using Set = std::set<std::string>;
    EXPECT_EQ(knobs["filtering"],
              (Set{"spp", "filter", "anisotropy", "lod bias", "lookup", "shading"}));
    EXPECT_EQ(knobs["noise"], (Set{"spp", "octave clamp", "octaves", "weight", "bake",
                                   "sphere mesh", "shading", "noise distance"}));
    EXPECT_EQ(knobs["stripes_smooth"],
              (Set{"spp", "stripes antialias", "sphere mesh", "shading", "stripes distance"}));
    EXPECT_EQ(knobs["tiles"], (Set{"spp", "tiles antialias", "sphere mesh", "shading"}));
    for (const auto& [key, count] : points) EXPECT_EQ(count, 2) << key << ": two points a knob";
}

// The distance sweeps can fail: at 1e7 from the origin the naive float32 paths lose what the
// rebased ones keep (the short run has each sweep's first point, rebased at 1, and its last,
// naive at 1e7). Measured at 320x180: stripes_smooth 24.3/255 against 0.0001, noise 5.06/255
// against 0.04.
void expectNaiveFarPointsLoseThePicture(const fs::path& dir) {
    std::map<std::string, double> rmse;
    for (const auto& r : readCsv((dir / "report.csv").string()))
        if (r.at("knob").find("distance") != std::string::npos)
            rmse[r.at("scene") + " " + r.at("setting")] = std::stod(r.at("rmse_255"));
    for (const char* scene : {"stripes_smooth", "noise"}) {
        const std::string s = scene;
        ASSERT_TRUE(rmse.count(s + " rebased 1e0") && rmse.count(s + " naive 1e7")) << s;
        EXPECT_GT(rmse[s + " naive 1e7"], 1.0) << s;
        EXPECT_GT(rmse[s + " naive 1e7"], 10.0 * rmse[s + " rebased 1e0"]) << s;
    }
}

void expectPlots(const fs::path& dir) {
    const fs::path plots = dir / "plots";
    const CommandResult plot =
        run("/usr/bin/python3 '" TEXMAP_SOURCE_DIR "/tools/plot_report.py' '" +
            (dir / "report.csv").string() + "' --out '" + plots.string() + "'");
    ASSERT_EQ(plot.exitCode, 0) << plot.output
                                << "\n(python3-matplotlib is installed by tools/setup.sh)";
    for (const char* name :
         {"error_vs_time_filtering.png", "error_vs_time_noise.png",
          "error_vs_time_stripes_smooth.png", "error_vs_time_tiles.png", "error_vs_distance.png"}) {
        auto in = OIIO::ImageInput::open((plots / name).string());
        ASSERT_TRUE(in) << name << " was not written:\n" << plot.output;
        EXPECT_GT(in->spec().width, 400) << name;
        EXPECT_GT(in->spec().height, 300) << name;
    }
}

// Two shards made from the whole CSV (every other row), as --shard 0/2 and 1/2 would write them,
// merged back; one shard alone is not the whole sweep, and the missing points are named.
void expectShardsMerge(const fs::path& dir) {
    std::ifstream in(dir / "report.csv");
    std::string header, line;
    std::getline(in, header);
    std::ofstream shard0(dir / "s0.csv"), shard1(dir / "s1.csv");
    shard0 << header << "\n";
    shard1 << header << "\n";
    for (int i = 0; std::getline(in, line); ++i) (i % 2 ? shard1 : shard0) << line << "\n";
    shard0.close();
    shard1.close();
    const fs::path merged = dir / "merged";
    const CommandResult ok =
        run("'" TEXMAP_EXECUTABLE "' bench merge '" + (dir / "s1.csv").string() + "' '" +
            (dir / "s0.csv").string() + "' --out '" + merged.string() + "'");
    ASSERT_EQ(ok.exitCode, 0) << ok.output;
    const auto whole = readCsv((dir / "report.csv").string());
    const auto back = readCsv((merged / "report.csv").string());
    ASSERT_EQ(back.size(), whole.size());
    for (size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(back[i], whole[i]) << "row " << i;
    const CommandResult missing =
        run("'" TEXMAP_EXECUTABLE "' bench merge '" + (dir / "s0.csv").string() + "' --out '" +
            (dir / "half").string() + "'");
    EXPECT_NE(missing.exitCode, 0) << missing.output;
    EXPECT_NE(missing.output.find("missing"), std::string::npos) << missing.output;
}

void expectShardRunsEveryNthPoint(const fs::path& dir) {
    const fs::path out = dir / "shard";
    const CommandResult r =
        run("'" TEXMAP_EXECUTABLE "' bench report --short --validate --shard 1/3 '" +
            scene("tiles.json") + "' --out '" + out.string() + "' --reference-cache '" +
            (dir / "cache").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto rows = readCsv((out / "report-shard-1-of-3.csv").string());
    ASSERT_FALSE(rows.empty());
    for (const auto& row : rows) EXPECT_EQ(std::stoi(row.at("point")) % 3, 1);
    EXPECT_FALSE(fs::exists(out / "report.md")) << "a shard alone writes no report";
    EXPECT_NE(r.output.find("from the cache"), std::string::npos) << r.output;
}

TEST(BenchReport, ShortReportEndToEnd) {
    std::random_device rd;
    const fs::path dir = fs::temp_directory_path() / ("texmap-report-" + std::to_string(rd()));
    fs::create_directories(dir);
    const std::string scenes = "'" + scene("filtering.json") + "' '" + scene("noise.json") + "' '" +
                               scene("stripes_smooth.json") + "' '" + scene("tiles.json") + "'";
    const CommandResult report =
        run("'" TEXMAP_EXECUTABLE "' bench report --short --validate " + scenes + " --out '" +
            dir.string() + "' --reference-cache '" + (dir / "cache").string() + "'");
    ASSERT_EQ(report.exitCode, 0) << report.output;
    std::printf("%s\n", report.output.c_str());
    expectFiniteRows(dir, report);
    expectOnlyTheScenesKnobs(dir);
    expectNaiveFarPointsLoseThePicture(dir);
    expectPlots(dir);
    expectShardsMerge(dir);
    expectShardRunsEveryNthPoint(dir);
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// --list on scenes written here: the knobs added for issue 13 find their targets as the scene
// is written, and only there. Gouraud vs Phong on a material without bump or reflection (not on
// the bumped or the reflecting one), the cube's face size where a material reflects and the
// scene has an environment.cube, the tessellation level on every displacement (on the object or
// on its material), and none of them on a scene without those.
TEST(BenchReport, NewKnobsFindTheirTargets) {
    const fs::path dir = fs::temp_directory_path() / "texmap-report-knobs";
    fs::create_directories(dir);
    auto write = [&](const char* name, const std::string& json) {
        std::ofstream(dir / name) << json;
        return (dir / name).string();
    };
    const std::string with = write("with.json", R"({
      "camera": {"position": [0, 0, 5]},
      "materials": {
        "plain": {"kind": "stripes", "colors": ["#ff0000", "#0000ff"]},
        "bumped": {"kind": "stripes", "bump": {"source": "noise", "strength": 0.1}},
        "mirror": {"kind": "tiles", "reflectance": 0.5},
        "displaced": {"kind": "stripes", "displacement": {"amount": 0.1, "level": 8}}},
      "objects": [
        {"mesh": "plane", "material": "plain"},
        {"mesh": "plane", "material": "bumped"},
        {"mesh": "sphere", "material": "mirror"},
        {"mesh": "sphere", "material": "displaced"},
        {"mesh": "plane", "material": "plain", "displacement": {"level": 2}}],
      "environment": {"image": "x.exr", "cube": {"size": 64}}})");
    const std::string without = write("without.json", R"({
      "camera": {"position": [0, 0, 5]},
      "objects": [{"mesh": "plane", "material": {"kind": "tiles", "reflectance": 0.5}}],
      "environment": {"color": [0, 0, 0]}})");
    const CommandResult r = run("'" TEXMAP_EXECUTABLE "' bench report --list '" + with + "' '" +
                                without + "' --knobs 'spp,shading,cube size,tessellation'");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string& o = r.output;
    const size_t split = o.find("without:");
    ASSERT_NE(split, std::string::npos) << o;
    const std::string first = o.substr(0, split), second = o.substr(split);
    EXPECT_NE(
        first.find("gouraud                320x180, 1 spp  materials.plain.shading=gouraud\n"),
        std::string::npos)
        << first;
    EXPECT_EQ(first.find("materials.bumped.shading"), std::string::npos) << first;
    EXPECT_EQ(first.find("materials.mirror.shading"), std::string::npos) << first;
    EXPECT_EQ(first.find("materials.displaced.shading"), std::string::npos) << first;
    EXPECT_NE(first.find("environment.cube.size=32"), std::string::npos) << first;
    EXPECT_NE(first.find("environment.cube.size=512"), std::string::npos) << first;
    for (const char* level : {"1", "4", "16", "64"}) {
        EXPECT_NE(first.find("objects.4.displacement.level=" + std::string(level) +
                             " materials.displaced.displacement.level=" + level),
                  std::string::npos)
            << first;
    }
    EXPECT_EQ(second.find("shading"), std::string::npos) << second;
    EXPECT_EQ(second.find("cube size"), std::string::npos) << second;
    EXPECT_EQ(second.find("tessellation"), std::string::npos) << second;
    fs::remove_all(dir);
}

TEST(RenderCheck, PrintsTheErrorAgainstTheReference) {
    const fs::path dir = fs::temp_directory_path() / "texmap-render-check";
    fs::create_directories(dir);
    const CommandResult r =
        run("TEXMAP_REFERENCE_CACHE='" + (dir / "cache").string() +
            "' '" TEXMAP_EXECUTABLE "' render '" + scene("stripes_smooth.json") +
            "' --size 48x27 --check --out '" + (dir / "check.png").string() + "'");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("check: RMSE"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the reference's own error RMSE"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("resolved"), std::string::npos) << r.output;
    // The point-value layer (docs/tolerances-point-values.md).
    EXPECT_NE(r.output.find("check: point values"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("gpu "), std::string::npos) << r.output;
    fs::remove_all(dir);
}

}  // namespace
