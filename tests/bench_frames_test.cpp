// The short version of `texmap bench frames` (one frame per scene, validation on): it exits 0 and
// prints one row per equivalent scene, each naming its glmark2 benchmark; without glmark2 every
// row says why its glmark2 time is missing. No time is asserted (timed tests are not benchmarks).
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

using texmap::test::runTexmap;

// The glmark2 benchmarks of the rows, as the benchmark names them (bench_frames.cpp).
const std::vector<std::string> kGlmark2Rows = {"texture:texture-filter=nearest",
                                               "texture:texture-filter=linear",
                                               "texture:texture-filter=mipmap",
                                               "bump:bump-render=normals",
                                               "bump:bump-render=height",
                                               "shading:shading=gouraud",
                                               "shading:shading=phong",
                                               "shading:shading=blinn-phong-inf",
                                               "clear"};

// The table's rows: the lines that end a row with "  BENCHMARK" or carry "  BENCHMARK: why".
std::vector<std::string> rowLines(const std::string& output) {
    std::vector<std::string> lines;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);)
        for (const std::string& b : kGlmark2Rows)
            if (line.size() > b.size() + 2 &&
                (line.compare(line.size() - b.size(), b.size(), b) == 0 ||
                 line.find("  " + b + ": ") != std::string::npos))
                lines.push_back(line);
    return lines;
}

TEST(BenchFrames, OneFramePerSceneWithoutGlmark2) {
    const auto run = runTexmap("bench frames --frames 1 --validate --no-glmark2");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const std::vector<std::string> lines = rowLines(run.output);
    ASSERT_EQ(lines.size(), kGlmark2Rows.size()) << run.output;
    for (size_t i = 0; i < lines.size(); ++i) {
        EXPECT_NE(lines[i].find(kGlmark2Rows[i] + ": not run (--no-glmark2)"), std::string::npos)
            << lines[i];
    }
    EXPECT_NE(run.output.find("device: "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("LP_NUM_THREADS="), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("validation enabled"), std::string::npos) << run.output;
}

// A glmark2 that is not there: every row says so, and the command still succeeds.
TEST(BenchFrames, MissingGlmark2IsSaidPerRow) {
    const auto run = runTexmap("bench frames --frames 1 --validate --size 64x48",
                               "TEXMAP_GLMARK2=/nonexistent/glmark2");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const std::vector<std::string> lines = rowLines(run.output);
    ASSERT_EQ(lines.size(), kGlmark2Rows.size()) << run.output;
    for (const std::string& line : lines)
        EXPECT_NE(line.find("glmark2 is not installed (Debian package glmark2-x11)"),
                  std::string::npos)
            << line;
    EXPECT_NE(run.output.find("bench frames: 64x48"), std::string::npos) << run.output;
}

// A glmark2 whose output has no frame time (here a stand-in that prints nothing useful): the
// rows say that the benchmark is missing instead of printing a ratio.
TEST(BenchFrames, Glmark2WithoutFrameTimeIsMissing) {
    const auto run =
        runTexmap("bench frames --frames 1 --validate --size 64x48", "TEXMAP_GLMARK2=/bin/true");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const std::vector<std::string> lines = rowLines(run.output);
    ASSERT_EQ(lines.size(), kGlmark2Rows.size()) << run.output;
    for (const std::string& line : lines)
        EXPECT_NE(line.find("missing: glmark2 printed no FrameTime"), std::string::npos) << line;
}

TEST(BenchFrames, BadTargetIsAUsageError) {
    const auto run = runTexmap("bench frames --frames 1 --target rgb565");
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("--target expects rgba8 or rgba32f"), std::string::npos)
        << run.output;
}

// --help prints the usage and runs nothing (no device line, no table).
TEST(BenchFrames, HelpPrintsTheUsageAndRunsNothing) {
    const auto run = runTexmap("bench frames --help");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("texmap bench frames"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("device: "), std::string::npos) << run.output;
    EXPECT_TRUE(rowLines(run.output).empty()) << run.output;
}

}  // namespace
