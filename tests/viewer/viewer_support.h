// What the viewer and watch tests share: a temporary folder with a copy of shaders/ and a scene,
// edits in place and by rename (as vim and VS Code save), the X server check, and the command
// lines (texmap view under xvfb-run).
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/frame.h"
#include "process.h"

namespace texmap::test {

namespace fs = std::filesystem;

// The viewer's tests may skip only when no X server can be started: empty when one can, else why
// not (xvfb-run's output).
const std::string& whyNoXServer();

// texmap view ARGS... under a virtual X server; the viewer tests' options first (validation and
// synchronization validation on, vsync off).
std::vector<std::string> viewCommand(const std::vector<std::string>& args);
std::vector<std::string> texmapCommand(const std::vector<std::string>& args);

class Workspace {
  public:
    Workspace();  // a fresh temporary folder with shaders/ copied from the source tree
    ~Workspace();
    fs::path path(const std::string& name) const { return dir_ / name; }
    std::string shaders() const { return (dir_ / "shaders").string(); }
    std::string read(const std::string& name) const;
    // Writes in place (truncate and write: IN_CLOSE_WRITE on the same inode).
    void write(const std::string& name, const std::string& text) const;
    // Saves as vim does (backupcopy=no): the new text to a temporary name in the same folder,
    // the old file renamed to a backup, the new one renamed over it (a new inode).
    void saveByRename(const std::string& name, const std::string& text) const;
    // The text with the first `from` replaced (fails the test if absent).
    std::string replaced(const std::string& name, const std::string& from,
                         const std::string& to) const;

  private:
    fs::path dir_;
};

glm::dvec3 meanColor(const Frame& frame);
// Reads a PNG the viewer wrote; fails the test (and returns an empty frame) if it cannot.
Frame readPng(const std::string& path);
// The frame as a window shows it: RGB clamped to [0, 1]. The swapchain is UNORM, so a linear value
// above 1 is shown as 1; compareFrames judges values above 1 unclamped (HDR), which a screenshot
// cannot hold.
Frame displayed(Frame frame);

constexpr std::chrono::seconds kStepTimeout{120};  // one reload step on a loaded 2-core machine

}  // namespace texmap::test
