// One trace() call: the matte, the parameters and the traced set, kept together so the
// Result can measure and write them later.
#pragma once

#include <pybind11/pybind11.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "run_steps.h"
#include "tutrace/bitmask.h"
#include "tutrace/export.h"

namespace tutrace::python {

struct TraceRun {
  cli::Options options;
  FrameRate fps;
  LoadedMatte matte;
  PipelineParams params;
  ShapeSetResult result;
  double load_seconds = 0.0;  // reading (or converting) and cleaning the masks
  std::optional<std::string> report;  // the eval report as JSON, once measured
};

// Loads (a folder or pattern when `masks` is empty, else those masks) and runs the
// shape set pipeline with the GIL released. `progress` (None or a callable(stage,
// fraction)) is called with the GIL held; returning False or raising cancels the run,
// which then raises tutrace.Cancelled or what the callable raised.
std::shared_ptr<TraceRun> runTrace(cli::Options options, std::vector<BitMask> masks, const pybind11::object& progress);

// The eval report of the run (measured once, with the GIL released).
const std::string& evaluationReportJson(TraceRun& run);

// The exception types of the module, made by registerErrors.
void registerErrors(pybind11::module_& module);

}  // namespace tutrace::python
