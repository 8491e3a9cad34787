// libFuzzer target for the command line (docs/input-rules.md, "The command line"): the common
// argument parser (tools/texmap/cli.cpp parseArgs, with the viewer's options of view_options.cpp)
// and the --set overrides it collects, applied to an example scene (core/scene.h parseScene).
//
// Input: the words after the program name, each ended by a NUL byte or the end of the input
// ("render\0assets/scenes/globe.json\0--set\0camera.fov=30"); at most 64 words.
//
// A crash is: a sanitizer report, an exception, exit() (libFuzzer reports a target that exits), a
// refusal with an empty message, a parsed value outside what the commands rely on (sizes and
// counts positive and bounded, --spp a square, --threshold finite, --keys upper-case letters), or
// a scene error that does not name the scene. This binary links texmap_core only, no Vulkan
// loader and no engine: parsing cannot open a device (docs/input-rules.md).
//
// The scene for the overrides: the example scene the words name (by file name, e.g.
// assets/scenes/globe.json), else globe.json; read once from the working directory
// (assets/scenes/, as the scene target), so no path of the input is ever opened.
//
// Seeds: tests/fuzz/corpus/cli/readme-* (tools/cli_fuzz_seeds.py: every texmap command of
// README.md).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "core/scene.h"
#include "tools/texmap/cli.h"

namespace {

[[noreturn]] void fail(const std::string& why) {
    std::fprintf(stderr, "cli_args_fuzz: %s\n", why.c_str());
    std::abort();
}

// The example scenes' texts by file name, read once from the working directory.
const std::map<std::string, std::string>& exampleScenes() {
    static const std::map<std::string, std::string> scenes = [] {
        std::map<std::string, std::string> out;
        for (const auto& e : std::filesystem::directory_iterator(".")) {
            if (e.path().extension() != ".json") continue;
            std::ifstream in(e.path(), std::ios::binary);
            out[e.path().filename().string()] = std::string(std::istreambuf_iterator<char>(in), {});
        }
        if (!out.count("globe.json")) fail("run in assets/scenes/: globe.json not found");
        return out;
    }();
    return scenes;
}

bool isSquare(int n) {
    const int k = int(std::lround(std::sqrt(double(n))));
    return k * k == n;
}

void checkArgs(const texmap::cli::Args& a) {
    constexpr int kMax = 1 << 20;  // parseInt's bound
    if (a.width < 1 || a.width > kMax || a.height < 1 || a.height > kMax)
        fail("--size out of range");
    if (a.spp < 1 || a.spp > kMax || !isSquare(a.spp)) fail("--spp not a square in range");
    if (a.frames < 1 || a.frames > kMax) fail("--frames out of range");
    if (a.threads < 0 || a.threads > kMax) fail("--threads out of range");
    if (!std::isfinite(a.threshold) || a.threshold < 0) fail("--threshold not finite and >= 0");
    if (a.resizeWidth < 0 || a.resizeWidth > 16384 || a.resizeHeight < 0 ||
        a.resizeHeight > 16384 || (a.resizeWidth == 0) != (a.resizeHeight == 0))
        fail("--resize out of range");
    if (a.reloadEvery < 0 || a.reloadEvery > kMax) fail("--reload-every out of range");
    for (char c : a.keys)
        if (c < 'A' || c > 'Z') fail("--keys holds a character that is not an upper-case letter");
    if (a.validate < -1 || a.validate > 1) fail("validate not -1, 0 or 1");
}

// The --set overrides on the scene the words name (loadScene does the same from the file).
void checkOverrides(const texmap::cli::Args& a) {
    if (a.overrides.empty()) return;
    std::string name = "globe.json";
    for (const std::string& p : a.positional) {
        const std::string file = std::filesystem::path(p).filename().string();
        if (exampleScenes().count(file)) {
            name = file;
            break;
        }
    }
    auto scene = texmap::parseScene(exampleScenes().at(name), name, a.overrides);
    if (!scene && scene.error().message.rfind(name + ":", 0) != 0)
        fail("scene error does not name the scene: " + scene.error().message);
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
    // parseScene's last-resort catch (the fuzz build rethrows instead), as in the scene target.
    if (!scene &&
        scene.error().message.find(": internal error while reading the scene") != std::string::npos)
        fail("exception escaped the scene loader's checks: " + scene.error().message);
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> words;
    for (size_t begin = 0; begin < input.size() && words.size() < 64;) {
        const size_t nul = input.find('\0', begin);
        words.push_back(input.substr(begin, nul == std::string::npos ? nul : nul - begin));
        if (nul == std::string::npos) break;
        begin = nul + 1;
    }
    // argv as main() receives it: the program, the words, a null pointer.
    std::string program = "texmap";
    std::vector<char*> argv = {program.data()};
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const int argc = int(argv.size()) - 1;

    auto args = texmap::cli::parseArgs(argc, argv.data());
    if (!args) {
        if (args.error().message.empty()) fail("refused with an empty message");
        return 0;
    }
    checkArgs(*args);
    checkOverrides(*args);
    return 0;
}
