// tutrace-gui's command line parsed into plain options, without GL, GLFW or ImGui:
// main.cpp runs what this returns, and fuzz/fuzz_gui_command_line.cpp feeds it
// arbitrary argument lists.
#pragma once

#include <string>
#include <vector>

#include "host/headless.h"

namespace tutrace::app {

struct WindowOptions {
  std::string input;
  double exit_after = 0.0;  // > 0: quit after this many seconds
  std::string screenshot;   // with exit_after: grab the last frame
};

struct GuiCommandLine {
  enum class Mode { Window, Headless, Exit };
  Mode mode = Mode::Window;
  WindowOptions window;      // Window
  HeadlessOptions headless;  // Headless
  // Exit: the process ends with this code (0 after --help, 2 bad usage) and prints these.
  int exit_code = 0;
  std::string standard_output;
  std::string standard_error;
};

// `args` is argv without the program name. Never throws for any argument list: every
// refusal comes back as Mode::Exit with the usage text.
GuiCommandLine parseGuiCommandLine(const std::vector<std::string>& args);

}  // namespace tutrace::app
