// `texmap bench report` survives being killed (issue 25, part 2; docs/report/scale-out.md): a
// short sharded report is killed with SIGKILL at several points and run again until it ends, and
// then
//   - its merged results equal those of an uninterrupted run (every column but the timings),
//   - no point and no reference was computed twice (the runs' own lines: each point prints
//     "[i/N]" once it is saved, each rendered reference "rendered in ... (KEY)"), and
// a cache entry damaged on disk (truncated, a flipped byte) is discarded with a note and
// rendered again, never read.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "report_csv.h"

namespace {

namespace fs = std::filesystem;

struct ReportRun {
    std::string output;   // stdout and stderr together
    bool killed = false;  // ended by our SIGKILL
    int exitCode = -1;    // when it exited
};

// `texmap ARGS` with stdout and stderr on a pipe, read line by line; at the first line for which
// `killAt` says true, the process gets SIGKILL (no handler, no flush, no atexit: as the OOM
// killer or a job's time limit ends it).
ReportRun runTexmap(const std::vector<std::string>& args,
                    const std::function<bool(const std::string&)>& killAt = {}) {
    ReportRun run;
    int out[2];
    if (pipe(out) != 0) return run;
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(out[1], 1);
        dup2(out[1], 2);
        close(out[0]);
        close(out[1]);
        std::vector<char*> argv = {const_cast<char*>(TEXMAP_EXECUTABLE)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(TEXMAP_EXECUTABLE, argv.data());
        _exit(127);
    }
    close(out[1]);
    FILE* in = fdopen(out[0], "r");
    char buffer[4096];
    bool sent = false;
    while (fgets(buffer, sizeof buffer, in)) {
        run.output += buffer;
        if (!sent && killAt && killAt(buffer)) {
            kill(pid, SIGKILL);
            sent = true;
        }
    }
    fclose(in);
    int status = 0;
    waitpid(pid, &status, 0);
    run.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    if (WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
    return run;
}

std::string scene(const char* name) {
    return std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + name;
}

// The short report: one procedural scene, four knobs (8 points; three references: the fixed
// truth, its k = 4 convergence twin, and the finest sphere mesh's truth), the first and last point
// of each at 32x18, one timed frame: 3 s a run here.
std::vector<std::string> reportArgs(const fs::path& out, const fs::path& cache,
                                    const std::string& shard = "") {
    std::vector<std::string> args = {"bench",
                                     "report",
                                     scene("tiles.json"),
                                     "--short",
                                     "--validate",
                                     "--knobs",
                                     "spp,tiles antialias,sphere mesh,shading",
                                     "--size",
                                     "32x18",
                                     "--frames",
                                     "1",
                                     "--out",
                                     out.string(),
                                     "--reference-cache",
                                     cache.string()};
    if (!shard.empty()) args.insert(args.end(), {"--shard", shard});
    return args;
}

using Rows = texmap::test::CsvRows;

Rows readCsv(const fs::path& path) {
    return texmap::test::readReportCsv(path.string());
}

// Every column but those that differ between two runs of the same point by nature: the times
// (and the Pareto flag and the shard, which follow from them and from how the sweep was split).
void expectSameResults(const Rows& a, const Rows& b) {
    const std::set<std::string> varying = {"gpu_ms",     "gpu_ms_q1", "gpu_ms_q3", "gpu_ms_min",
                                           "gpu_ms_max", "wall_ms",   "build_ms",  "point_ms",
                                           "truth_ms",   "pareto",    "shard"};
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].size(), b[i].size()) << "row " << i;
        for (const auto& [column, value] : a[i]) {
            if (!varying.count(column)) {
                EXPECT_EQ(value, b[i].at(column)) << "row " << i << ", column " << column;
            }
        }
    }
}

// Each match of `pattern`'s first group in `text`.
std::vector<std::string> matches(const std::string& text, const std::string& pattern) {
    std::vector<std::string> out;
    const std::regex re(pattern);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
         ++it)
        out.push_back((*it)[1]);
    return out;
}

// "bench report: R points resumed, M measured; references: C from the cache, N rendered, D
// cache entries discarded" as {R, M, C, N, D}.
std::vector<int> counts(const ReportRun& run) {
    std::smatch m;
    const std::regex re(
        "bench report: (\\d+) points resumed, (\\d+) measured; references: (\\d+) from the "
        "cache, (\\d+) rendered, (\\d+) cache entries discarded");
    if (!std::regex_search(run.output, m, re)) return {};
    return {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), std::stoi(m[5])};
}

bool startsWith(const std::string& line, const char* prefix) {
    return line.rfind(prefix, 0) == 0;
}

class ReportCrash : public ::testing::Test {
  protected:
    void SetUp() override {
        std::random_device rd;
        dir_ = fs::temp_directory_path() / ("texmap-report-crash-" + std::to_string(rd()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir_);
    }
    // The sweep run whole, uninterrupted, with a cache of its own.
    Rows wholeRun(const fs::path& out, const fs::path& cache, ReportRun* run = nullptr) {
        const ReportRun r = runTexmap(reportArgs(out, cache));
        EXPECT_EQ(r.exitCode, 0) << r.output;
        if (run) *run = r;
        return readCsv(out / "report.csv");
    }
    fs::path dir_;
};

// The kill points of shard 0/2 (points 0, 2, 4, 6), one per run: as its first line is printed
// (it is rendering the first reference), after its first reference line (twice: the second run
// reads the first from the cache and is killed rendering the second), after its first point, and
// after its first point again (the next run's first point is the shard's second); the sixth run
// ends.
TEST_F(ReportCrash, KilledShardsResumeToTheUninterruptedResult) {
    const fs::path out = dir_ / "shards", cache = dir_ / "cache";
    const std::vector<std::function<bool(const std::string&)>> killPoints = {
        [](const std::string& l) { return startsWith(l, "bench report: "); },
        [](const std::string& l) { return startsWith(l, "reference "); },
        [](const std::string& l) { return startsWith(l, "reference "); },
        [](const std::string& l) { return startsWith(l, "["); },
        [](const std::string& l) { return startsWith(l, "["); },
    };
    std::string all;  // every run's output, in order
    for (size_t i = 0; i < killPoints.size(); ++i) {
        const ReportRun r = runTexmap(reportArgs(out, cache, "0/2"), killPoints[i]);
        all += r.output;
        ASSERT_TRUE(r.killed) << "run " << i + 1 << " ended before its kill point:\n" << r.output;
    }
    const ReportRun last = runTexmap(reportArgs(out, cache, "0/2"));
    all += last.output;
    ASSERT_EQ(last.exitCode, 0) << last.output;
    std::printf("%s", all.c_str());
    EXPECT_FALSE(fs::exists(out / "report-shard-0-of-2.csv.partial")) << "left after the end";
    const std::vector<int> c = counts(last);
    ASSERT_EQ(c.size(), 5u) << last.output;
    EXPECT_GT(c[0], 0) << "the last run resumed no point:\n" << last.output;

    // Nothing twice: each point's line and each rendered reference's key appear once at most
    // over the six runs.
    const auto measured = matches(all, "\\n\\[(\\d+)/\\d+\\]");
    const auto rendered = matches(all, "rendered in [0-9.]+ s \\(([0-9a-f]+)\\)");
    const std::set<std::string> measuredOnce(measured.begin(), measured.end()),
        renderedOnce(rendered.begin(), rendered.end());
    EXPECT_EQ(measuredOnce.size(), measured.size()) << "a point was measured twice:\n" << all;
    EXPECT_EQ(renderedOnce.size(), rendered.size()) << "a reference was rendered twice:\n" << all;
    EXPECT_FALSE(rendered.empty()) << all;

    const ReportRun other = runTexmap(reportArgs(out, cache, "1/2"));
    ASSERT_EQ(other.exitCode, 0) << other.output;
    const ReportRun merge = runTexmap({"bench", "merge", (out / "report-shard-0-of-2.csv").string(),
                                       (out / "report-shard-1-of-2.csv").string(), "--out",
                                       (dir_ / "merged").string()});
    ASSERT_EQ(merge.exitCode, 0) << merge.output;
    const Rows merged = readCsv(dir_ / "merged" / "report.csv");
    const Rows whole = wholeRun(dir_ / "whole", dir_ / "whole-cache");
    ASSERT_EQ(whole.size(), 8u);
    expectSameResults(merged, whole);
}

// Damage, as a disk, a copy or a killed writer could leave it: one entry cut to half its length,
// one with a byte of its pixels flipped, and a killed writer's temporary file. The two are
// discarded with a note naming them and rendered again (the results stay those of the clean
// cache), the temporary is never read, and the entries written again are whole.
TEST_F(ReportCrash, DamagedCacheEntriesAreRenderedAgainNotTrusted) {
    const fs::path cache = dir_ / "cache";
    const Rows clean = wholeRun(dir_ / "clean", cache);
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(cache))
        if (e.path().extension() == ".tref") entries.push_back(e.path());
    std::sort(entries.begin(), entries.end());
    ASSERT_EQ(entries.size(), 3u);
    fs::resize_file(entries[0], fs::file_size(entries[0]) / 2);
    {
        std::fstream f(entries[1], std::ios::in | std::ios::out | std::ios::binary);
        const std::streamoff middle = std::streamoff(fs::file_size(entries[1]) / 2);
        f.seekg(middle);
        const char byte = char(f.get() ^ 0x10);
        f.seekp(middle);
        f.put(byte);
    }
    std::ofstream(entries.back().string() + ".4242-17.tmp") << "a writer killed part way";

    ReportRun damaged;
    const Rows again = wholeRun(dir_ / "again", cache, &damaged);
    expectSameResults(again, clean);
    const std::vector<int> c = counts(damaged);
    ASSERT_EQ(c.size(), 5u) << damaged.output;
    EXPECT_EQ(c[3], 2) << "rendered: the two damaged entries\n" << damaged.output;
    EXPECT_EQ(c[4], 2) << damaged.output;
    EXPECT_EQ(c[2], int(entries.size()) - 2) << damaged.output;
    for (const fs::path& e : {entries[0], entries[1]})
        EXPECT_NE(damaged.output.find(e.string() + ": discarded ("), std::string::npos)
            << e << "\n"
            << damaged.output;
    EXPECT_NE(damaged.output.find("truncated"), std::string::npos) << damaged.output;
    EXPECT_NE(damaged.output.find("checksum"), std::string::npos) << damaged.output;

    ReportRun healed;
    const Rows third = wholeRun(dir_ / "third", cache, &healed);
    expectSameResults(third, clean);
    const std::vector<int> h = counts(healed);
    ASSERT_EQ(h.size(), 5u) << healed.output;
    EXPECT_EQ(h[3], 0) << "the entries written again are whole\n" << healed.output;
    EXPECT_EQ(h[4], 0) << healed.output;
}

}  // namespace
