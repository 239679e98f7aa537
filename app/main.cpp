// tutrace-gui: the GLFW window loop (the UI itself is in editor/, and renders into
// whatever GL context is current). `--headless` goes to host/headless.cpp and never
// touches GLFW, which cannot initialise without a display. host/command_line.cpp parses argv.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "editor/editor.h"
#include "editor/theme.h"
#include "gl/gl_api.h"
#include "host/command_line.h"
#include "host/headless.h"
#include "host/offscreen_host.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"

namespace {

tutrace::app::Editor* g_editor = nullptr;  // GLFW's C callbacks carry no user data we own
std::atomic<bool> g_terminate{false};      // SIGINT / SIGTERM: quit cleanly (autosave)

using tutrace::app::WindowOptions;

void onDrop(GLFWwindow*, int count, const char** paths) {
  if (g_editor) g_editor->onDrop(count, paths);
}

// A high-DPI screen's scale: the window's content scale, else its monitor's, within 1 to 4.
float contentScale(GLFWwindow* window) {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(window, &x, &y);
  if (x <= 0.0f || y <= 0.0f)
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) glfwGetMonitorContentScale(monitor, &x, &y);
  return std::clamp(std::max(x, y), 1.0f, 4.0f);
}

// The window moved to a screen of another content scale.
void onContentScale(GLFWwindow*, float x, float y) {
  if (g_editor) g_editor->setUiScale(std::max(x, y));
}

void* glfwProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

int runWindow(const WindowOptions& options) {
  const std::string& input = options.input;
  glfwSetErrorCallback([](int, const char* message) { std::fprintf(stderr, "tutrace-gui: GLFW: %s\n", message); });
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "tutrace-gui: cannot open a window: no usable display ($DISPLAY / $WAYLAND_DISPLAY).\n"
                 "Use --headless --screenshot out.png SEQUENCE to render without a display.\n");
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(1440, 900, "Tutrace", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (const char* missing = tutrace::gl::load(&glfwProc)) {
    std::fprintf(stderr, "tutrace-gui: OpenGL 3.3 entry point missing: %s\n", missing);
    return 1;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to persist
  tutrace::app::EditorConfig config;
  config.ui_scale = contentScale(window);
  tutrace::app::theme::apply(config.ui_scale);
  tutrace::app::theme::loadFonts(config.ui_scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  int status = 0;
  {
    tutrace::app::Editor editor(config);
    g_editor = &editor;
    editor.worker().setWakeCallback([] { glfwPostEmptyEvent(); });
    glfwSetDropCallback(window, onDrop);
    glfwSetWindowContentScaleCallback(window, onContentScale);
    std::string error;
    if (!editor.initGraphics(&error)) {
      std::fprintf(stderr, "tutrace-gui: %s\n", error.c_str());
      status = 1;
    } else {
      if (!input.empty()) {
        if (input.size() > 8 && input.compare(input.size() - 8, 8, ".tutrace") == 0) editor.openProject(input);
        else editor.openSequence(input);
      }
      std::signal(SIGINT, [](int) { g_terminate = true; });
      std::signal(SIGTERM, [](int) { g_terminate = true; });
      const double start = glfwGetTime();
      while (!editor.quitRequested()) {
        if (g_terminate) editor.quit();
        const bool last = options.exit_after > 0.0 && glfwGetTime() - start >= options.exit_after;
        // Idle: wait for input or a worker wake-up; poll while anything animates.
        if (editor.animating()) glfwPollEvents(); else glfwWaitEventsTimeout(0.1);
        if (glfwWindowShouldClose(window)) {  // the close button asks about unsaved edits, as Ctrl+Q does
          glfwSetWindowShouldClose(window, GLFW_FALSE);
          editor.requestQuit();
        }
        if (glfwGetWindowAttrib(window, GLFW_ICONIFIED)) continue;
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        editor.draw();
        ImGui::Render();
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        glViewport(0, 0, w, h);
        glClearColor(0.1f, 0.1f, 0.11f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (last) {
          if (!options.screenshot.empty()) {
            std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * h * 4), flipped(rows.size());
            glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
            for (int y = 0; y < h; ++y)  // GL rows come bottom-up
              std::copy_n(rows.data() + static_cast<std::size_t>(h - 1 - y) * w * 4, static_cast<std::size_t>(w) * 4,
                          flipped.data() + static_cast<std::size_t>(y) * w * 4);
            if (!tutrace::app::OffscreenHost::writePng(options.screenshot, w, h, flipped)) status = 4;
          }
          editor.quit();
        }
        glfwSwapBuffers(window);
      }
    }
    g_editor = nullptr;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // Past the file size limit a save fails with EFBIG and is reported; SIGXFSZ would end
  // the editor and lose the session.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::vector<std::string> args(argv + 1, argv + argc);
  const tutrace::app::GuiCommandLine command = tutrace::app::parseGuiCommandLine(args);
  switch (command.mode) {
    case tutrace::app::GuiCommandLine::Mode::Exit:
      std::fputs(command.standard_output.c_str(), stdout);
      std::fputs(command.standard_error.c_str(), stderr);
      return command.exit_code;
    case tutrace::app::GuiCommandLine::Mode::Headless:
      return tutrace::app::runHeadless(command.headless);
    case tutrace::app::GuiCommandLine::Mode::Window:
      break;
  }
  return runWindow(command.window);
}
