#include "trace_run.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>

#include "eval_report.h"

namespace py = pybind11;

namespace tutrace::python {
namespace {

PyObject* g_error = nullptr;
PyObject* g_input_error = nullptr;
PyObject* g_limit_error = nullptr;
PyObject* g_output_error = nullptr;
PyObject* g_cancelled = nullptr;

PyObject* newError(py::module_& module, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("tutrace.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  module.add_object(name, py::reinterpret_borrow<py::object>(type));
  return type;
}

// Python is called at most this often (and at the end): each call waits for the GIL,
// which a busy Python thread holds for up to its switch interval (5 ms).
constexpr auto kProgressInterval = std::chrono::milliseconds(20);

// What the progress callable asked for, shared by every thread that reports.
struct ProgressState {
  py::object callable;
  std::atomic<bool> cancel{false};
  std::exception_ptr raised;  // what the callable (or a signal) raised, under the GIL
  std::mutex mutex;           // guards last_call
  std::chrono::steady_clock::time_point last_call = std::chrono::steady_clock::now() - kProgressInterval;

  bool due(double fraction) {
    const auto now = std::chrono::steady_clock::now();
    const std::lock_guard<std::mutex> lock(mutex);
    if (fraction < 0.999 && now - last_call < kProgressInterval) return false;
    last_call = now;
    return true;
  }
};

Progress progressFor(ProgressState& state) {
  Progress progress;
  progress.cancel_flag = &state.cancel;
  progress.callback = [&state](const std::string& stage, double fraction) {
    if (state.cancel.load(std::memory_order_relaxed) || !state.due(fraction)) return;
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!state.callable.is_none()) {
        const py::object answer = state.callable(stage, fraction);
        if (py::isinstance<py::bool_>(answer) && !answer.cast<bool>()) state.cancel = true;
      }
    } catch (py::error_already_set&) {
      state.raised = std::current_exception();
      state.cancel = true;
    }
  };
  return progress;
}

}  // namespace

void registerErrors(py::module_& module) {
  g_error = newError(module, "Error", "A trace that could not be made; `kind` says why.", PyExc_Exception);
  const auto with = [](PyObject* a, PyObject* b) { return py::make_tuple(py::handle(a), py::handle(b)).release().ptr(); };
  g_input_error = newError(module, "InputError", "Unreadable, corrupt or inconsistent masks.", with(g_error, PyExc_ValueError));
  g_limit_error = newError(module, "LimitError", "A configured limit was reached (e.g. the untangling cap).",
                           with(g_error, PyExc_RuntimeError));
  g_output_error = newError(module, "OutputError", "An output could not be written.", with(g_error, PyExc_OSError));
  g_cancelled = newError(module, "Cancelled", "The progress callable cancelled the trace.", PyExc_Exception);
  py::register_exception_translator([](std::exception_ptr raised) {
    try {
      if (raised) std::rethrow_exception(raised);
    } catch (const Error& e) {
      PyObject* type = e.kind() == ErrorKind::BadInput       ? g_input_error
                       : e.kind() == ErrorKind::PipelineLimit ? g_limit_error
                       : e.kind() == ErrorKind::OutputFailed  ? g_output_error
                                                              : PyExc_ValueError;
      PyErr_SetString(type, e.what());
    } catch (const Cancelled&) {
      PyErr_SetString(g_cancelled, "the trace was cancelled");
    }
  });
}

std::shared_ptr<TraceRun> runTrace(cli::Options options, std::vector<BitMask> masks, const py::object& progress) {
  auto run = std::make_shared<TraceRun>();
  run->options = std::move(options);
  run->fps = parseFrameRate(run->options.fps);
  ProgressState state;
  state.callable = progress;
  const Progress reporting = progressFor(state);
  try {
    py::gil_scoped_release released;
    const cli::Options& o = run->options;
    const auto start = std::chrono::steady_clock::now();
    if (masks.empty()) {
      run->matte = cli::loadMatte(o, reporting.sub("loading", 0.0, 0.2));
    } else {
      const SequenceParams sequence = cli::sequenceParams(o);
      run->matte.layers.push_back({"object 1", -1, std::nullopt,
                                   std::make_shared<MaskSequence>(maskSequenceFromMasks(
                                       std::move(masks), "masks", sequence, reporting.sub("loading", 0.0, 0.2)))});
    }
    run->load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run->params = cli::pipelineParams(o, run->matte.layers.front().masks->width, run->matte.layers.front().masks->height);
    ShapeSetPipeline pipeline(run->matte.layers);
    run->result = pipeline.run(run->params, reporting.sub("pipeline", 0.2, 1.0));
    cli::stampPlate(run->result, o, run->fps);
  } catch (const Cancelled&) {
    if (state.raised) std::rethrow_exception(state.raised);
    throw;
  }
  if (state.raised) std::rethrow_exception(state.raised);  // raised after the last stage looked
  if (state.cancel) throw Cancelled{};
  return run;
}

const std::string& evaluationReportJson(TraceRun& run) {
  if (!run.report) {
    py::gil_scoped_release released;
    const cli::Evaluation evaluation = cli::evaluate(run.result, run.matte, run.params);
    run.report = cli::evaluationReport(evaluation, run.result, run.matte, run.params).dump();
  }
  return *run.report;
}

}  // namespace tutrace::python
