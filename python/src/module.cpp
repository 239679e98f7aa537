// _tutrace: the extension module the `tutrace` package wraps (python/tutrace).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "masks.h"
#include "options.h"
#include "result.h"
#include "trace_run.h"
#include "tutrace/export.h"
#include "tutrace/parameters.h"

namespace py = pybind11;
using namespace tutrace;
using namespace tutrace::python;

namespace {

py::list formatList() {
  py::list out;
  for (const Exporter& e : exporters()) {
    py::dict row;
    row["name"] = std::string(e.name);
    row["extension"] = std::string(e.extension);
    row["description"] = std::string(e.description);
    row["writes_folder"] = e.writes_folder;
    out.append(row);
  }
  return out;
}

py::list parameterList() {
  py::list out;
  for (const Parameter& p : parameterTable()) {
    py::dict row;
    row["name"] = p.key;
    row["stage"] = stageName(p.stage);
    row["help"] = p.help;
    row["unit"] = p.unit;
    const auto value = [&p](double v) -> py::object {
      switch (p.type) {
        case ParameterType::Choice: return py::str(formatParameterValue(p, v));
        case ParameterType::Switch: return py::bool_(v != 0.0);
        case ParameterType::Integer: return py::int_(static_cast<long long>(v));
        default: return py::float_(v);
      }
    };
    if (p.type == ParameterType::Real || p.type == ParameterType::Integer) {
      row["min"] = value(p.min);
      row["max"] = value(p.max);
    }
    py::list choices;
    for (const ParameterChoice& c : p.choices) choices.append(c.name);
    row["choices"] = choices;
    row["paper"] = value(p.paper);
    row["product"] = value(p.product);
    out.append(row);
  }
  return out;
}

// The binarized frames of a folder or pattern as `tutrace run` reads them (before cleaning).
py::array_t<bool> loadMasks(const std::string& path, const py::dict& keywords) {
  for (const auto& [name, value] : keywords) {
    const std::string key = py::str(name);
    if (key == "on_empty" || key == "frames" || key == "on_gap" || key == "threshold" || key == "channel" ||
        key == "max_frame_pixels")
      continue;
    throw py::type_error("load_masks() got an unexpected keyword argument '" + key +
                         "'; valid ones: threshold, channel, frames, on_gap, on_empty, max_frame_pixels");
  }
  cli::Options options = optionsFromKeywords(keywords, true);
  MaskSequence masks;
  {
    py::gil_scoped_release released;
    masks = loadMaskSequence(path, cli::sequenceParams(options));
  }
  const auto frames = static_cast<py::ssize_t>(masks.raw.size());
  py::array_t<bool> out({frames, static_cast<py::ssize_t>(masks.height), static_cast<py::ssize_t>(masks.width)});
  auto view = out.mutable_unchecked<3>();
  for (py::ssize_t f = 0; f < frames; ++f)
    for (int y = 0; y < masks.height; ++y)
      for (int x = 0; x < masks.width; ++x) view(f, y, x) = masks.raw[static_cast<std::size_t>(f)].get(x, y);
  return out;
}

}  // namespace

PYBIND11_MODULE(_tutrace, m) {
  m.doc() = "Tutrace's C++ core: binary mask sequences to animated shapes.";
  registerErrors(m);
  bindResult(m);
  m.def("trace_path", [](const std::string& path, const py::object& progress, const py::dict& keywords) {
    cli::Options options = optionsFromKeywords(keywords, true);
    options.input = path;
    return runTrace(std::move(options), {}, progress);
  }, py::arg("path"), py::arg("progress"), py::arg("keywords"));
  m.def("trace_arrays", [](const py::list& arrays, const py::object& progress, const py::dict& keywords) {
    cli::Options options = optionsFromKeywords(keywords, false);
    std::vector<BitMask> masks;
    masks.reserve(arrays.size());
    for (std::size_t i = 0; i < arrays.size(); ++i) masks.push_back(bitMaskFromArray(arrays[i].cast<MaskArray>(), i));
    if (masks.empty()) throw py::value_error("masks holds no frame");
    return runTrace(std::move(options), std::move(masks), progress);
  }, py::arg("arrays"), py::arg("progress"), py::arg("keywords"));
  m.def("load_masks", &loadMasks, py::arg("path"), py::arg("keywords"));
  m.def("formats", &formatList, "Every export format: name, extension, description, writes_folder.");
  m.def("parameters", &parameterList, "The pipeline parameters trace() takes, with their ranges and defaults.");
  m.def("keyword_names", &keywordNames, "Every keyword argument trace() takes.");
}
