// `tutrace run` and `tutrace eval` on parsed options, callable by `tutrace batch`.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli_options.h"

namespace tutrace::cli {

// What a batch changes of a run: where its progress goes, and that it writes the run's
// shape JSON itself (with its own record), after every other output.
struct RunHooks {
  std::function<void(const std::string& stage, double fraction)> progress;
  std::function<void(const std::string& path, const std::string& shape_json)> write_shape_json;
};

// Runs the pipeline and writes the outputs (evaluate: also prints and writes the
// metrics); throws Error. Returns the exit code.
int runCommand(const Options& o, bool evaluate, const RunHooks* hooks = nullptr);

// The first output the options write as the shape JSON (-o or --export json=...), or "";
// Error(BadUsage) for an output whose format is not known.
std::string shapeJsonOutput(const Options& o);
// Every output path of -o and --export (a folder format's folder), in order.
std::vector<std::string> outputPaths(const Options& o);

}  // namespace tutrace::cli
