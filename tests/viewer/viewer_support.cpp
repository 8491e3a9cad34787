#include "viewer_support.h"

#include <fstream>
#include <random>
#include <sstream>

namespace texmap::test {

namespace {

const char* const kScreen = "-screen 0 1280x720x24";

std::vector<std::string> underXvfb(std::vector<std::string> command) {
    std::vector<std::string> out = {"xvfb-run", "-a", "-s", kScreen};
    out.insert(out.end(), command.begin(), command.end());
    return out;
}

}  // namespace

const std::string& whyNoXServer() {
    static const std::string why = [] {
        auto p = Process::spawn(underXvfb({"true"}));
        if (!p) return std::string("cannot start xvfb-run");
        const int status = p->wait(std::chrono::seconds(60));
        if (status == 0) return std::string();
        return "xvfb-run -a -s \"" + std::string(kScreen) + "\" true exited with " +
               std::to_string(status) + ": " + p->output();
    }();
    return why;
}

std::vector<std::string> texmapCommand(const std::vector<std::string>& args) {
    std::vector<std::string> out = {TEXMAP_EXECUTABLE};
    out.insert(out.end(), args.begin(), args.end());
    return out;
}

std::vector<std::string> viewCommand(const std::vector<std::string>& args) {
    std::vector<std::string> command =
        texmapCommand({"view", "--validate", "--sync-validation", "--no-vsync"});
    command.insert(command.end(), args.begin(), args.end());
    return underXvfb(command);
}

Workspace::Workspace() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("texmap-viewer-" + std::to_string(rd()));
    fs::create_directories(dir_);
    fs::copy(fs::path(TEXMAP_SOURCE_DIR) / "shaders", dir_ / "shaders",
             fs::copy_options::recursive);
}

Workspace::~Workspace() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
}

std::string Workspace::read(const std::string& name) const {
    std::ifstream in(dir_ / name, std::ios::binary);
    EXPECT_TRUE(in) << "cannot read " << (dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A write that does not land fails the test here: an edit the command never sees would otherwise
// show up only as a timeout much later.
void Workspace::write(const std::string& name, const std::string& text) const {
    std::ofstream out(dir_ / name, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    EXPECT_TRUE(out) << "cannot write " << (dir_ / name);
}

void Workspace::saveByRename(const std::string& name, const std::string& text) const {
    const fs::path target = dir_ / name;
    const fs::path temp = target.string() + ".new~";
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    EXPECT_TRUE(out) << "cannot write " << temp;
    std::error_code ec;
    fs::rename(target, target.string() + "~", ec);
    EXPECT_FALSE(ec) << "cannot rename " << target << " to its backup: " << ec.message();
    fs::rename(temp, target, ec);
    EXPECT_FALSE(ec) << "cannot rename " << temp << " to " << target << ": " << ec.message();
}

std::string Workspace::replaced(const std::string& name, const std::string& from,
                                const std::string& to) const {
    std::string text = read(name);
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "\"" << from << "\" not in " << name;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

glm::dvec3 meanColor(const Frame& frame) {
    glm::dvec3 sum(0.0);
    for (const glm::vec4& p : frame.rgba) sum += glm::dvec3(p);
    return frame.rgba.empty() ? sum : sum / double(frame.rgba.size());
}

Frame displayed(Frame frame) {
    for (glm::vec4& c : frame.rgba)
        c = glm::vec4(glm::clamp(glm::vec3(c), glm::vec3(0.0f), glm::vec3(1.0f)), c.a);
    return frame;
}

Frame readPng(const std::string& path) {
    auto frame = readFrame(path);
    EXPECT_TRUE(frame) << path << ": " << (frame ? "" : frame.error().message);
    return frame ? *frame : Frame();
}

}  // namespace texmap::test
