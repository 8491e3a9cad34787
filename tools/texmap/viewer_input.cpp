// The viewer's mouse and keys (the list is kViewerHelp, view_options.cpp).
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

#include "view.h"
#include "viewer.h"

namespace texmap::cli {

namespace {

constexpr double kRadiansPerPixel = 0.008;
constexpr double kZoomPerNotch = 0.9;

Viewer& viewerOf(GLFWwindow* w) {
    return *static_cast<Viewer*>(glfwGetWindowUserPointer(w));
}

}  // namespace

void installInput(Viewer& viewer) {
    GLFWwindow* w = viewer.window().handle();
    glfwSetWindowUserPointer(w, &viewer);
    glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
        if (action == GLFW_PRESS) viewerOf(win).onKey(key, mods);
    });
    glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int mods) {
        viewerOf(win).onMouseButton(button, action, mods);
    });
    glfwSetCursorPosCallback(
        w, [](GLFWwindow* win, double x, double y) { viewerOf(win).onCursor(x, y); });
    glfwSetScrollCallback(w,
                          [](GLFWwindow* win, double, double dy) { viewerOf(win).onScroll(dy); });
    glfwSetFramebufferSizeCallback(w, [](GLFWwindow* win, int, int) { viewerOf(win).onResize(); });
}

void Viewer::onKey(int key, int) {
    keys_.push_back(key);  // handled between frames (a key may reload the scene)
}

void Viewer::onMouseButton(int button, int action, int mods) {
    if (action == GLFW_RELEASE) {
        dragging_ = panning_ = false;
        return;
    }
    if (overlay_ && showOverlay_ && overlay_->wantsMouse()) return;
    glfwGetCursorPos(window_->handle(), &cursorX_, &cursorY_);
    const bool pan = button == GLFW_MOUSE_BUTTON_RIGHT ||
                     (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT));
    panning_ = pan;
    dragging_ = !pan && button == GLFW_MOUSE_BUTTON_LEFT;
}

void Viewer::onCursor(double x, double y) {
    const double dx = x - cursorX_, dy = y - cursorY_;
    cursorX_ = x;
    cursorY_ = y;
    if (dragging_) camera_->rotate(-dx * kRadiansPerPixel, dy * kRadiansPerPixel);
    const double height = std::max(1u, swapchain_->extent().height);
    if (panning_) camera_->pan(-dx / height, dy / height);
}

void Viewer::onScroll(double dy) {
    if (overlay_ && showOverlay_ && overlay_->wantsMouse()) return;
    camera_->zoom(std::pow(kZoomPerNotch, dy));
}

void Viewer::handleKey(int key) {
    switch (key) {
        case GLFW_KEY_ESCAPE:
        case GLFW_KEY_Q:
            closeRequested_ = true;
            return;
        case GLFW_KEY_C:
            camera_->reset();
            return;
        case GLFW_KEY_H:
            printKeys();
            return;
        case GLFW_KEY_O:
            showOverlay_ = !showOverlay_ && overlay_;
            return;
        case GLFW_KEY_R:
            say("reloading the shaders and the scene");
            reload_->requestReload();
            return;
        case GLFW_KEY_P:
            screenshot("out/" + renderer_->scene().name + "-view-" +
                       std::to_string(++screenshotCount_) + ".png");
            return;
        case GLFW_KEY_N:
        case GLFW_KEY_B:
            (void)switchScene(key == GLFW_KEY_N ? 1 : -1);  // an error is reported already
            return;
        case GLFW_KEY_W:
            (void)toggleWireframe();  // an error is reported already
            return;
        default:
            break;
    }
    if (key < GLFW_KEY_A || key > GLFW_KEY_Z) return;
    const SceneToggles before = toggles_;
    if (!toggles_.press(char(key), renderer_->scene())) return;
    if (!loadScene(scenePath_, false)) toggles_ = before;  // the scene cannot take the value
}

// The general keys, then only the toggles this scene has, with their state, and the wireframe's.
void Viewer::printKeys() const {
    std::string text = kViewerHelp;
    const size_t from = text.find("mouse and keys:");
    const size_t to = text.find("  F ", from);
    const size_t rest = text.find("  R ", to);
    std::printf("%s", text.substr(from, to - from).c_str());
    for (const ToggleInfo& t : toggles_.available(renderer_->scene()))
        std::printf("  %c                    %s (now %s)\n", t.key, t.name, t.state.c_str());
    std::printf("  W                    wireframe (now %s)\n",
                renderer_->options().wireframe ? "on" : "off");
    const size_t end = text.find("Saving a shader", rest);
    std::printf("%s", text.substr(rest, end - rest).c_str());
    std::fflush(stdout);
}

}  // namespace texmap::cli
