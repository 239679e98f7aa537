#include "host/command_line.h"

#include <cstddef>

#include "tutrace/parameters.h"

namespace tutrace::app {

namespace {

const char* kUsage =
    "usage: tutrace-gui [SEQUENCE | PROJECT.tutrace]\n"
    "       tutrace-gui --headless [--size 1280x800] [--frame N] [--layers shape,complex,qc,...]\n"
    "                   [--zoom Z] [--plate PLATE_SEQUENCE] [--bench N] [--actions SCRIPT]\n"
    "                   [--screenshot out.png] SEQUENCE\n"
    "--actions runs a script of edits (frame, select, drag, transform, delete-points, add-point,\n"
    "key-move, key-delete, rekey-all, corner, smooth, handle, ripple, ripple-off, key-select,\n"
    "key-shift, keys-delete, copy, paste, set, undo, redo, export, screenshot, save; one a line,\n"
    "see the README) before the screenshot.\n"
    "Window smoke test: --exit-after SECONDS [--screenshot out.png] grabs the window and quits.\n"
    "SEQUENCE is a folder of mask images or a printf pattern (shots/a.%04d.png).\n";

GuiCommandLine refusal(const std::string& message) {
  GuiCommandLine result;
  result.mode = GuiCommandLine::Mode::Exit;
  result.exit_code = 2;
  result.standard_error = "tutrace-gui: " + message;
  return result;
}

// Thrown inside the parser only: the first refusal ends the parse.
struct Refused {
  GuiCommandLine result;
};

// The value of option `name`, or a refusal with the accepted range (NaN, infinities,
// trailing text and out-of-range values never reach the editor).
double checkedValue(const std::string& name, const std::string& text, const ValueRange& range) {
  const ParsedValue parsed = parseValue(text, range);
  if (!parsed.problem.empty()) throw Refused{refusal(name + " " + parsed.problem + "\n" + kUsage)};
  return parsed.value;
}

std::vector<std::string> commaSeparated(const std::string& v) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= v.size()) {
    const std::size_t comma = v.find(',', start);
    const std::string item = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) items.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

GuiCommandLine parse(const std::vector<std::string>& args) {
  HeadlessOptions headless;
  WindowOptions window;
  bool is_headless = false;
  std::string input;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw Refused{refusal(a + " needs a value\n" + kUsage)};
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      GuiCommandLine help;
      help.mode = GuiCommandLine::Mode::Exit;
      help.standard_output = kUsage;
      return help;
    } else if (a == "--headless") {
      is_headless = true;
    } else if (a == "--size") {
      const std::string v = value();
      const std::size_t x = v.find('x');
      const ValueRange width{.min = 320, .max = 8192, .integer = true, .unit = "px"};
      const ValueRange height{.min = 240, .max = 8192, .integer = true, .unit = "px"};
      if (x == std::string::npos) return refusal("--size wants WIDTHxHEIGHT (320x240 to 8192x8192), got " + v + "\n");
      headless.width = static_cast<int>(checkedValue("--size width", v.substr(0, x), width));
      headless.height = static_cast<int>(checkedValue("--size height", v.substr(x + 1), height));
    } else if (a == "--frame") {
      headless.frame = static_cast<int>(checkedValue(a, value(), {.min = 0, .max = 1e9, .integer = true}));
    } else if (a == "--layers") {
      for (std::string& item : commaSeparated(value())) headless.layers.push_back(std::move(item));
    } else if (a == "--screenshot") {
      headless.screenshot = value();
    } else if (a == "--zoom") {
      // The viewport's own zoom range (mouse wheel).
      headless.zoom = checkedValue(a, value(), {.min = 0.05, .max = 64});
    } else if (a == "--exit-after") {
      window.exit_after = checkedValue(a, value(), {.min = 0, .max = 86400, .unit = "s"});
    } else if (a == "--plate") {
      headless.plate = value();
    } else if (a == "--actions") {
      headless.actions = value();
    } else if (a == "--bench") {
      headless.bench_frames = static_cast<int>(checkedValue(a, value(), {.min = 0, .max = 100000, .integer = true}));
    } else if (!a.empty() && a[0] == '-') {
      return refusal("unknown option " + a + "\n" + kUsage);
    } else if (input.empty()) {
      input = a;
    } else {
      return refusal(std::string("one input only\n") + kUsage);
    }
  }
  GuiCommandLine result;
  if (is_headless) {
    if (input.empty()) return refusal(std::string("--headless needs a SEQUENCE\n") + kUsage);
    result.mode = GuiCommandLine::Mode::Headless;
    result.headless = headless;
    result.headless.input = input;
    return result;
  }
  result.mode = GuiCommandLine::Mode::Window;
  result.window = window;
  result.window.input = input;
  result.window.screenshot = headless.screenshot;
  return result;
}

}  // namespace

GuiCommandLine parseGuiCommandLine(const std::vector<std::string>& args) {
  try {
    return parse(args);
  } catch (const Refused& refused) {
    return refused.result;
  }
}

}  // namespace tutrace::app
