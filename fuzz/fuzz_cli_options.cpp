// `tutrace` command line: a fuzzed argument list -> the parsed options, never the
// pipeline. The parser must return (an exit with its message, or a subcommand whose
// values are all within their ranges); the loader settings and frame rate built from
// the options may only refuse with Error(BadUsage).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli_options.h"
#include "fuzz_args.h"
#include "fuzz_check.h"
#include "tutrace/error.h"
#include "tutrace/export.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tutrace;
  const cli::ParsedCommand parsed = cli::parseCommandLine(fuzzArgs(data, size));
  if (parsed.command == cli::Command::Exit) {
    FUZZ_CHECK(parsed.exit_code == 0 || parsed.exit_code == static_cast<int>(ErrorKind::BadUsage));
    FUZZ_CHECK(!(parsed.exit_code == 0 ? parsed.standard_output : parsed.standard_error).empty());
    return 0;
  }
  if (parsed.command == cli::Command::Params) return 0;
  const cli::Options& o = parsed.options;
  FUZZ_CHECK(o.threshold >= 0.0 && o.threshold <= 1.0);
  FUZZ_CHECK(o.untangle_cap >= 0 && o.untangle_cap <= 1000000000LL);
  FUZZ_CHECK(o.max_frame_pixels >= 1 && o.max_frame_pixels <= (1LL << 30));
  if (o.first_frame_number)
    FUZZ_CHECK(*o.first_frame_number >= -1000000000000000LL && *o.first_frame_number <= 1000000000000000LL);
  const std::vector<Parameter>& table = parameterTable();
  FUZZ_CHECK(o.parameter_values.size() == table.size());
  for (std::size_t i = 0; i < table.size(); ++i)
    if (o.parameter_values[i]) FUZZ_CHECK(std::isfinite(*o.parameter_values[i]));
  try {
    const SequenceParams sequence = cli::sequenceParams(o);
    if (sequence.frames) FUZZ_CHECK(sequence.frames->first <= sequence.frames->last);
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadUsage && *e.what() != 0);
  }
  try {
    const FrameRate fps = parseFrameRate(o.fps);
    FUZZ_CHECK(std::isfinite(fps.value()) && fps.value() > 0.0);
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadUsage && *e.what() != 0);
  }
  return 0;
}
