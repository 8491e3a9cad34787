// The short version of `texmap bench paths` (tools/texmap/bench_paths.h): two scenes at a small
// size with validation on, so the command stays runnable; no time is asserted (timed tests are
// not benchmarks). The CSV must hold one raster and one compute row per scene, each with a finite
// error against the truth, and the compute path's exact sphere must be closer to the truth than
// the coarse tessellation it replaces (a check that can fail: it compares the two paths' errors).
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "cli_runner.h"

namespace texmap {
namespace {

class BenchPaths : public test::CliTest {};

std::vector<std::vector<std::string>> readCsv(const std::string& file) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ',')) cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

TEST_F(BenchPaths, ShortRunPrintsBothPathsWithTheirErrors) {
    const std::string scenes = std::string("'") + TEXMAP_SOURCE_DIR +
                               "/assets/scenes/stripes_hard.json' '" + TEXMAP_SOURCE_DIR +
                               "/assets/scenes/phong.json'";
    const std::string csv = path("paths.csv");
    const test::CommandResult run =
        test::runTexmap("bench paths " + scenes + " --validate --size 64x36 --out '" + csv + "'",
                        "TEXMAP_REFERENCE_CACHE='" TEXMAP_BINARY_DIR "/test-reference-cache'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("LP_NUM_THREADS"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("stripes_hard"), std::string::npos) << run.output;
    const auto rows = readCsv(csv);
    ASSERT_EQ(rows.size(), 5u) << "a header and two rows per scene";
    EXPECT_EQ(rows[0][0], "scene");
    double phongRaster = -1, phongCompute = -1;
    for (size_t r = 1; r < rows.size(); ++r) {
        ASSERT_GE(rows[r].size(), 12u);
        const double rmse = std::stod(rows[r][6]);
        EXPECT_TRUE(std::isfinite(rmse) && rmse >= 0.0) << rows[r][0];
        // The truth's own error (its 2 x 2 twin against it) and whether the RMSE is at least
        // twice it (issue 26).
        const double truthRmse = std::stod(rows[r][10]);
        EXPECT_TRUE(std::isfinite(truthRmse) && truthRmse > 0.0) << rows[r][0];
        EXPECT_EQ(rows[r][11], rmse >= 2.0 * truthRmse ? "1" : "0") << rows[r][0];
        EXPECT_EQ(rows[r][9], "0") << "NaN pixels in " << rows[r][0] << " " << rows[r][2];
        if (rows[r][0] == "phong") (rows[r][2] == "raster" ? phongRaster : phongCompute) = rmse;
    }
    // phong.json's spheres are 8 x 12 (one Gouraud, one Phong): the compute path casts the
    // Phong one exactly, so its silhouette is the truth's.
    EXPECT_LT(phongCompute, phongRaster) << "the exact sphere should beat the 8 x 12 facets";
}

}  // namespace
}  // namespace texmap
