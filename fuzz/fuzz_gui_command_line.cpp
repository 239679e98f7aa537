// tutrace-gui command line: a fuzzed argument list -> window or headless options, or
// an exit with its message. Every value that reaches the editor is within the range
// its option documents.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_args.h"
#include "fuzz_check.h"
#include "host/command_line.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using tutrace::app::GuiCommandLine;
  const GuiCommandLine parsed = tutrace::app::parseGuiCommandLine(fuzzArgs(data, size));
  switch (parsed.mode) {
    case GuiCommandLine::Mode::Exit:
      FUZZ_CHECK(parsed.exit_code == 0 || parsed.exit_code == 2);
      FUZZ_CHECK(!(parsed.exit_code == 0 ? parsed.standard_output : parsed.standard_error).empty());
      break;
    case GuiCommandLine::Mode::Headless: {
      const tutrace::app::HeadlessOptions& h = parsed.headless;
      FUZZ_CHECK(!h.input.empty());
      FUZZ_CHECK(h.width >= 320 && h.width <= 8192 && h.height >= 240 && h.height <= 8192);
      FUZZ_CHECK(h.frame >= -1 && h.frame <= 1000000000);
      FUZZ_CHECK(h.zoom == 0.0 || (h.zoom >= 0.05 && h.zoom <= 64.0));
      FUZZ_CHECK(h.bench_frames >= 0 && h.bench_frames <= 100000);
      for (const std::string& layer : h.layers) FUZZ_CHECK(!layer.empty() && layer.find(',') == std::string::npos);
      break;
    }
    case GuiCommandLine::Mode::Window:
      FUZZ_CHECK(std::isfinite(parsed.window.exit_after) && parsed.window.exit_after >= 0.0 &&
                 parsed.window.exit_after <= 86400.0);
      break;
  }
  return 0;
}
