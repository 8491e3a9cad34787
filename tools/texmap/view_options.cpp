// The viewer's command-line options and its help text (texmap view --help; the same key list as
// the H key and the README).
#include <cctype>
#include <cstdio>
#include <cstdlib>

#include "view.h"

namespace texmap::cli {

namespace {

bool parseSize(const std::string& v, int& w, int& h) {
    const size_t x = v.find('x');
    if (x == std::string::npos) return false;
    // Named strings: `end` points into them (into a temporary substr() it would dangle; the
    // command-line fuzz target found that, tests/fuzz/crashes/cli/).
    const std::string width = v.substr(0, x), height = v.substr(x + 1);
    char* end = nullptr;
    const long a = std::strtol(width.c_str(), &end, 10);
    if (*end) return false;
    const long b = std::strtol(height.c_str(), &end, 10);
    if (*end || a <= 0 || b <= 0 || a > 16384 || b > 16384) return false;
    w = int(a);
    h = int(b);
    return true;
}

}  // namespace

const char* const kViewerHelp =
    R"(texmap view [SCENE] [options]: the scene in a window (default assets/scenes/globe.json), drawn by
the same renderer as texmap render, with shader and scene hot reload.

mouse and keys:
  left-drag            rotate the camera about its target
  wheel                zoom (towards or away from the target)
  right-drag, shift-left-drag   pan (move the target in the view plane)
  C                    reset the camera to the scene's
  N, B                 next, previous scene (the .json files of the scene's folder, by name)
  F                    cycle the texture filter: nearest, bilinear, trilinear   (image, volume)
  M                    mipmaps on / off                                         (image)
  A                    anisotropic filtering 1x / 8x (capped at the device's limit; linear filters)
  L                    the lecture's written-out lookup / the hardware sampler  (image)
  S                    noise strategy: per-fragment / baked                     (noise family)
  U                    bump mapping off / on (on again: the scene's own bump)   (bump)
  G                    Gouraud / Phong, each material flipped (a bumped or reflecting one
                       stays Phong)
  E                    environment reflection off / on (reflectance 0, then the scene's own)
  W                    wireframe on / off: the triangles' edges as lines (raster path)
  R                    reload the shaders and the scene now
  P                    screenshot: out/<scene>-view-<n>.png (what the window shows)
  O                    overlay on / off
  H                    print the keys (in the window: only the toggles the scene has)
  Esc, Q               close
Saving a shader the pipelines were built from, or the scene file, reloads it (inotify; a burst of
saves compiles once). A shader that does not compile keeps the last good pipelines drawing; the
overlay and the terminal show the compiler's message with the file and line.

options:
  --size WxH           window size (default 1280x720)
  --no-vsync           present without waiting for the vertical blank (IMMEDIATE, else MAILBOX)
  --no-overlay         no overlay (the screenshots that tests compare with headless renders)
  --wireframe          start with the wireframe on (as texmap render --wireframe)
  --set KEY=VALUE, --shaders DIR, --cache DIR, --device D, --validate, --no-validate: as render
  --sync-validation    the validation layer's synchronization validation too
script options (tests, benchmarks):
  --frames N           draw N frames, then close (without it the window stays until closed)
  --screenshot FILE    write the last frame to FILE (PNG)
  --resize WxH         resize the window to WxH after half of the frames
  --keys KEYS          press the keys KEYS (letters) one by one, the i-th before frame i + 1
  --reload-every K     every K frames, print "waiting for a change" and wait (60 s at most) until
                       a watched file changes and its reload is applied or rejected, then go on
  --snapshots DIR      with --reload-every: DIR/wait-<i>.png is the frame before the i-th wait
  --bench [SCENE...]   FPS of each scene (default: every example scene) at --size (1280x720)
                       with vsync off, beside the headless GPU time of the same scene; then the
                       reload latency of the largest shader with a cold and a warm SPIR-V cache
)";

Result<bool> parseViewerOption(const std::string& arg, int& i, int argc, char** argv, Args& a) {
    auto value = [&](const char* name) -> Result<std::string> {
        if (i + 1 >= argc) return makeError(std::string(name) + " needs a value");
        return std::string(argv[++i]);
    };
    if (arg == "--watch") {
        a.watch = true;
    } else if (arg == "--no-vsync") {
        a.vsync = false;
    } else if (arg == "--no-overlay") {
        a.overlay = false;
    } else if (arg == "--sync-validation") {
        a.syncValidation = true;
    } else if (arg == "--bench") {
        a.bench = true;
    } else if (arg == "--help") {
        a.help = true;
    } else if (arg == "--screenshot") {
        TEXMAP_TRY_ASSIGN(a.screenshot, value("--screenshot"));
    } else if (arg == "--snapshots") {
        TEXMAP_TRY_ASSIGN(a.snapshots, value("--snapshots"));
    } else if (arg == "--resize") {
        TEXMAP_TRY_ASSIGN(std::string v, value("--resize"));
        if (!parseSize(v, a.resizeWidth, a.resizeHeight))
            return makeError("--resize expects WxH with positive integers, got \"" + v + "\"");
    } else if (arg == "--keys") {
        TEXMAP_TRY_ASSIGN(a.keys, value("--keys"));
        for (char& c : a.keys) {
            if (!std::isalpha(static_cast<unsigned char>(c)))
                return makeError("--keys expects letters (the viewer's keys), got \"" + a.keys +
                                 "\"");
            c = char(std::toupper(static_cast<unsigned char>(c)));
        }
    } else if (arg == "--reload-every") {
        TEXMAP_TRY_ASSIGN(std::string v, value("--reload-every"));
        char* end = nullptr;
        const long k = std::strtol(v.c_str(), &end, 10);
        if (*end || k <= 0 || k > 1 << 20)
            return makeError("--reload-every expects a positive integer");
        a.reloadEvery = int(k);
    } else {
        return false;
    }
    return true;
}

}  // namespace texmap::cli
