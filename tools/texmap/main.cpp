// texmap: render, reference, compare, explain, devices, bench. See README.md for the commands; each
// command is in its own file (commands.h).
#include <cstdio>
#include <exception>
#include <string>

#include "bench_envmap.h"
#include "bench_filtering.h"
#include "bench_frames.h"
#include "bench_meshes.h"
#include "bench_noise.h"
#include "bench_paths.h"
#include "bench_report.h"
#include "bench_sensitivity.h"
#include "bench_shading.h"
#include "commands.h"
#include "memory_check.h"
#include "view.h"

namespace {

using namespace texmap;
using namespace texmap::cli;

int runBench(const Args& args) {
    // Each benchmark's request against the memory limit (memory_check.h).
    const std::string name = args.positional.empty() ? "" : args.positional[0];
    if (name == "meshes" || name == "envmap" || name == "paths")
        if (int refused = refuseBenchOverLimit(args, name)) return refused;
    if (args.positional.size() == 1 && args.positional[0] == "meshes")
        return commandBenchMeshes(args);
    if (args.positional.size() == 1 && args.positional[0] == "envmap")
        return commandBenchEnvmap(args);
    // paths takes the scenes to measure after its name (none: every example scene).
    if (!args.positional.empty() && args.positional[0] == "paths") return commandBenchPaths(args);
    if (args.positional.size() != 1 ||
        (args.positional[0] != "noise" && args.positional[0] != "filtering" &&
         args.positional[0] != "shading"))
        return fail(
            "bench takes one benchmark name: noise, filtering, shading, meshes or frames (or "
            "report, merge, sensitivity)\n" +
                std::string(kUsage),
            kExitUsage);
    Args a = args;
    if (a.validate == -1) a.validate = 0;  // the layer's overhead is not part of the figure
    const bool frames = a.positional[0] == "shading";  // whole frames, at the usual 1280x720
    if (!frames && a.width == 1280 && a.height == 720) a.width = a.height = 2048;
    if (int refused = refuseBenchOverLimit(a, a.positional[0])) return refused;
    auto gpu = openGpu(a);
    if (!gpu) return fail(gpu.error().message);
    printDevice(*gpu->context);
    const int status =
        frames ? commandBenchShading(*gpu->context, *gpu->compiler, a.width, a.height, a.path)
        : a.positional[0] == "noise"
            ? commandBenchNoise(*gpu->context, *gpu->compiler, a.width, a.height)
            : commandBenchFiltering(*gpu->context, *gpu->compiler, a.width, a.height);
    if (status) return status;
    return checkValidation(*gpu->context);
}

int run(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? kExitUsage : 0;
    }
    const std::string command = argv[1];
    if (command == "bench" && argc > 2 && isReportCommand(argv[2]))
        return commandBenchReport(argc, argv);
    if (command == "bench" && argc > 2 && isFramesCommand(argv[2]))
        return commandBenchFrames(argc, argv);
    if (command == "bench" && argc > 2 && isSensitivityCommand(argv[2]))
        return commandBenchSensitivity(argc, argv);
    auto args = parseArgs(argc, argv);
    if (!args) return fail(args.error().message + "\n" + kUsage, kExitUsage);
    if (command == "render") return commandRender(*args);
    if (command == "reference") return commandReference(*args);
    if (command == "compare") return commandCompare(*args);
    if (command == "explain") return commandExplain(*args);
    if (command == "devices") return commandDevices();
    if (command == "bench") return runBench(*args);
    if (command == "view") return commandView(*args);
    return fail("unknown command \"" + command + "\"\n" + kUsage, kExitUsage);
}

}  // namespace

// Nothing escapes from main: an exception that reaches here is a bug, reported with the command
// line that caused it (exit 1, and no output file: outputs are written to a temporary name and
// renamed only on success).
int main(int argc, char** argv) {
    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "texmap: internal error: %s\n  while running: %s\n", e.what(),
                     command.c_str());
    } catch (...) {
        std::fprintf(stderr, "texmap: internal error (unknown exception)\n  while running: %s\n",
                     command.c_str());
    }
    return kExitError;
}
