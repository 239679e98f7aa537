// tutrace-gui: the GLFW window loop (the UI itself is in editor/, and renders into
// whatever GL context is current). `--headless` goes to host/headless.cpp and never
// touches GLFW, which cannot initialise without a display.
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
#include "host/headless.h"
#include "host/offscreen_host.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "tutrace/parameters.h"

namespace {

const char* kUsage =
    "usage: tutrace-gui [SEQUENCE | PROJECT.tutrace]\n"
    "       tutrace-gui --headless [--size 1280x800] [--frame N] [--layers shape,complex,qc,...]\n"
    "                   [--zoom Z] [--plate PLATE_SEQUENCE] [--bench N] --screenshot out.png SEQUENCE\n"
    "Window smoke test: --exit-after SECONDS [--screenshot out.png] grabs the window and quits.\n"
    "SEQUENCE is a folder of mask images or a printf pattern (shots/a.%04d.png).\n";

tutrace::app::Editor* g_editor = nullptr;  // GLFW's C callbacks carry no user data we own
std::atomic<bool> g_terminate{false};      // SIGINT / SIGTERM: quit cleanly (autosave)

struct WindowOptions {
  std::string input;
  double exit_after = 0.0;  // > 0: quit after this many seconds
  std::string screenshot;   // with exit_after: grab the last frame
};

// The value of option `name`, or exit 2 with the accepted range (NaN, infinities,
// trailing text and out-of-range values never reach the editor).
double checkedValue(const std::string& name, const std::string& text, const tutrace::ValueRange& range) {
  const tutrace::ParsedValue parsed = tutrace::parseValue(text, range);
  if (!parsed.problem.empty()) {
    std::fprintf(stderr, "tutrace-gui: %s %s\n%s", name.c_str(), parsed.problem.c_str(), kUsage);
    std::exit(2);
  }
  return parsed.value;
}

void onDrop(GLFWwindow*, int count, const char** paths) {
  if (g_editor) g_editor->onDrop(count, paths);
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
  tutrace::app::theme::apply();
  tutrace::app::theme::loadFonts();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  int status = 0;
  {
    tutrace::app::Editor editor;
    g_editor = &editor;
    editor.worker().setWakeCallback([] { glfwPostEmptyEvent(); });
    glfwSetDropCallback(window, onDrop);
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
        if (glfwWindowShouldClose(window)) editor.quit();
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
  tutrace::app::HeadlessOptions headless;
  WindowOptions window;
  bool is_headless = false;
  std::string input;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "tutrace-gui: %s needs a value\n%s", a.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (a == "--headless") {
      is_headless = true;
    } else if (a == "--size") {
      const std::string v = value();
      const std::size_t x = v.find('x');
      const tutrace::ValueRange width{.min = 320, .max = 8192, .integer = true, .unit = "px"};
      const tutrace::ValueRange height{.min = 240, .max = 8192, .integer = true, .unit = "px"};
      if (x == std::string::npos) {
        std::fprintf(stderr, "tutrace-gui: --size wants WIDTHxHEIGHT (320x240 to 8192x8192), got %s\n", v.c_str());
        return 2;
      }
      headless.width = static_cast<int>(checkedValue("--size width", v.substr(0, x), width));
      headless.height = static_cast<int>(checkedValue("--size height", v.substr(x + 1), height));
    } else if (a == "--frame") {
      headless.frame = static_cast<int>(checkedValue(a, value(), {.min = 0, .max = 1e9, .integer = true}));
    } else if (a == "--layers") {
      const std::string v = value();
      std::size_t start = 0;
      while (start <= v.size()) {
        const std::size_t comma = v.find(',', start);
        const std::string item = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (!item.empty()) headless.layers.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (a == "--screenshot") {
      headless.screenshot = value();
    } else if (a == "--zoom") {
      // The viewport's own zoom range (mouse wheel).
      headless.zoom = checkedValue(a, value(), {.min = 0.05, .max = 64});
    } else if (a == "--exit-after") {
      window.exit_after = checkedValue(a, value(), {.min = 0, .max = 86400, .unit = "s"});
    } else if (a == "--plate") {
      headless.plate = value();
    } else if (a == "--bench") {
      headless.bench_frames = static_cast<int>(checkedValue(a, value(), {.min = 0, .max = 100000, .integer = true}));
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "tutrace-gui: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    } else if (input.empty()) {
      input = a;
    } else {
      std::fprintf(stderr, "tutrace-gui: one input only\n%s", kUsage);
      return 2;
    }
  }
  if (is_headless) {
    if (input.empty()) {
      std::fprintf(stderr, "tutrace-gui: --headless needs a SEQUENCE\n%s", kUsage);
      return 2;
    }
    headless.input = input;
    return tutrace::app::runHeadless(headless);
  }
  window.input = input;
  window.screenshot = headless.screenshot;
  return runWindow(window);
}
