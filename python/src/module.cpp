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
  m.def("formats", &formatList, "Every export format: name, extension, description, writes_folder.");
  m.def("parameters", &parameterList, "The pipeline parameters trace() takes, with their ranges and defaults.");
  m.def("keyword_names", &keywordNames, "Every keyword argument trace() takes.");
}
