// The `tutrace` command line parsed into plain options, without running anything:
// main() in cli.cpp runs what this returns, and fuzz/fuzz_cli_options.cpp feeds it
// arbitrary argument lists.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tutrace/parameters.h"
#include "tutrace/mask_sequence.h"

namespace tutrace::cli {

struct Options {
  std::string input;
  std::string output;
  std::string frames;
  std::string channel = "auto";     // a mode, or an OpenEXR channel or layer name
  std::string labels = "auto";      // label maps: auto (palette PNGs), on, off
  std::optional<long long> object;  // the one label map id to trace
  std::string on_gap = "stop";
  std::string on_empty = "stop";
  double threshold = 0.5;
  long long untangle_cap = 0;
  std::string format;                // format of -o when its extension does not say (.py)
  std::vector<std::string> exports;  // FORMAT=PATH
  std::string fps = "24";
  bool fps_typed = false;  // --fps given: it overrides a video input's own rate
  std::optional<long long> first_frame_number;
  bool nuke_set_project = false;                // the Nuke script also sets format, fps and range
  std::optional<long long> fxs_session_start;  // Silhouette's session start frame number
  long long max_frame_pixels = SequenceParams{}.max_frame_pixels;
  std::string report_json;
  std::string overlay_dir;
  bool quiet = false;
  std::string preset = "product";
  // One per row of parameterTable(): the value typed (a switch: 1 or 0), which overrides
  // the preset, or nothing.
  std::vector<std::optional<double>> parameter_values;
};

// `tutrace batch`: the manifest and which of its shots to run.
struct BatchOptions {
  std::string manifest;
  std::optional<long long> shot;  // --shot N: only the Nth shot, counted from 1
  std::string only;               // --only NAME: only the shot of that name
  bool quiet = false;
  std::string progress = "auto";  // bar (a TTY), lines (a log, a host's parser), auto
};

enum class Command { Run, Eval, Params, Batch, Exit };

struct ParsedCommand {
  Command command = Command::Exit;
  Options options;               // Run and Eval
  bool markdown = false;         // Params: --markdown
  std::string readme;            // Params: --update-readme
  BatchOptions batch;            // Batch
  // Exit: the process ends with this code (0 after --help / --version, 2 bad usage)
  // and prints these texts, exactly as CLI11 words them.
  int exit_code = 0;
  std::string standard_output;
  std::string standard_error;
};

// `args` is argv without the program name; `tutrace INPUT ...` is `tutrace run INPUT ...`.
// Never throws for any argument list: every refusal comes back as Command::Exit.
ParsedCommand parseCommandLine(const std::vector<std::string>& args);

// What `tutrace batch --help` says of the manifest.
extern const char* const kManifestHelp;

// The listing of every exporter name, as the help and the usage errors word it.
std::string exporterNames();

// The pipeline's parameters for a frame of this size: the preset's, the typed ones over
// them.
PipelineParams pipelineParams(const Options& o, int width, int height);

// The loader's settings from the options; Error(BadUsage) for a malformed --frames.
SequenceParams sequenceParams(const Options& o);

}  // namespace tutrace::cli
