// Bounded memory (docs/memory.md): every command estimates its peak from the request before it
// starts and refuses above --memory-limit with a message naming the estimate and the limit; the
// reference streams its bands, so a size whose whole frame is over the limit is still accepted.
// The limits here are small, so no test allocates much.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

using texmap::test::CommandResult;
using texmap::test::runTexmap;

class Memory : public texmap::test::CliTest {
  protected:
    std::string scene() {
        return write("scene.json", R"({
  "camera": {"position": [0, 0, 4]},
  "objects": [{"mesh": {"type": "sphere", "rings": 8, "segments": 16},
               "material": {"kind": "stripes", "width": 0.3, "colors": [[1,1,1],[0.2,0.2,0.2]]}}],
  "lights": [{"type": "directional", "direction": [0, 0, -1]}]
})");
    }
    // Refused before any work: exit 1 (not a crash), the estimate and the limit named, and no
    // output written.
    void expectRefused(const std::string& args, const std::string& request,
                       const std::string& limit = "1.0 KiB") {
        const std::string out = path("out.png");
        const CommandResult run = runTexmap(args + " --memory-limit 1K");
        EXPECT_EQ(run.exitCode, 1) << args << "\n" << run.output;
        expectCleanFailure(run, out,
                           {request, "needs an estimated ", "above the limit of " + limit,
                            "(--memory-limit)", "largest parts:"});
    }
};

TEST_F(Memory, RenderRefusesAboveTheLimit) {
    expectRefused("render '" + scene() + "' --size 640x480 --spp 4 --out '" + path("out.png") + "'",
                  "render of " + path("scene.json") + " at 640x480, 4 spp");
}

TEST_F(Memory, RenderCheckCountsTheReference) {
    const std::string args =
        "render '" + scene() + "' --size 320x240 --out '" + path("out.png") + "' --memory-limit 1K";
    const CommandResult plain = runTexmap(args);
    const CommandResult checked = runTexmap(args + " --check");
    EXPECT_EQ(plain.exitCode, 1) << plain.output;
    EXPECT_EQ(checked.exitCode, 1) << checked.output;
    EXPECT_EQ(plain.output.find("reference frame with bounds"), std::string::npos) << plain.output;
    EXPECT_NE(checked.output.find("reference frame with bounds"), std::string::npos)
        << checked.output;
}

TEST_F(Memory, RenderWatchRefusesAboveTheLimit) {
    expectRefused("render --watch '" + scene() + "' --out '" + path("out.png") + "'",
                  "render --watch of ");
}

TEST_F(Memory, ExplainRefusesAboveTheLimit) {
    expectRefused("explain '" + scene() + "'", "explain of ");
}

TEST_F(Memory, ReferenceRefusesAboveTheLimit) {
    // The issue's request: refused at once instead of growing until the kernel kills it.
    expectRefused("reference '" + scene() + "' --size 20000x20000 --out '" + path("out.png") + "'",
                  "reference of " + path("scene.json") + " at 20000x20000, 1 spp");
}

TEST_F(Memory, ReferenceStreamsASizeWhoseWholeFrameIsOverTheLimit) {
    // 256x1024 held whole is 256 * 1024 * (53 + 48) bytes = 25.3 MiB beside the process's 140 MiB
    // (memory_estimate.h kProcessBytes): over 160M. Streamed in bands of half what the limit
    // leaves, it fits.
    const std::string out = path("tall.exr");
    const CommandResult run = runTexmap(
        "reference '" + scene() + "' --size 256x1024 --memory-limit 160M --out '" + out + "'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("memory: estimated peak"), std::string::npos) << run.output;
    const size_t bands = run.output.find("(bands of ");
    ASSERT_NE(bands, std::string::npos) << run.output;
    const int rows = std::stoi(run.output.substr(bands + 10));
    EXPECT_GT(rows, 0);
    EXPECT_LT(rows, 1024) << "one band: nothing was streamed";
    auto in = OIIO::ImageInput::open(out);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 256);
    EXPECT_EQ(in->spec().height, 1024);
    EXPECT_EQ(in->spec().nchannels, 12);
    // The same request at 1K is refused: not even the process and a band of one row fit.
    expectRefused("reference '" + scene() + "' --size 256x1024 --out '" + path("out.png") + "'",
                  "reference of ");
}

TEST_F(Memory, CompareRefusesAboveTheLimit) {
    const std::string a = path("a.exr");
    ASSERT_EQ(runTexmap("reference '" + scene() + "' --size 32x24 --out '" + a + "'").exitCode, 0);
    expectRefused("compare '" + a + "' '" + a + "' --diff '" + path("out.png") + "'",
                  "compare of " + a + " and " + a);
}

TEST_F(Memory, ViewRefusesAboveTheLimit) {
    // Before any window opens (no display is needed to be refused).
    expectRefused("view '" + scene() + "' --frames 2", "view of ");
}

TEST_F(Memory, BenchmarksRefuseAboveTheLimit) {
    for (const char* name : {"noise", "filtering", "shading", "meshes", "envmap", "paths"})
        expectRefused(std::string("bench ") + name, std::string("bench ") + name + " at ");
    expectRefused("bench noise --size 4096x4096", "bench noise at 4096x4096");
    expectRefused("bench frames --frames 1 --no-glmark2", "bench frames at ");
    expectRefused("bench sensitivity phong.json", "bench sensitivity at 160x90");
}

TEST_F(Memory, BenchReportRefusesAboveTheLimit) {
    expectRefused("bench report '" + scene() + "' --short --reference-cache none --out '" +
                      path("report") + "'",
                  "bench report of ");
    EXPECT_FALSE(fs::exists(path("report")));
}

TEST_F(Memory, TheOptionTakesSizesWithUnits) {
    const CommandResult bad = runTexmap("reference '" + scene() + "' --memory-limit 4X");
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("--memory-limit expected a size such as 4G"), std::string::npos)
        << bad.output;
}

}  // namespace
