#include "options.h"

#include <cmath>
#include <set>
#include <string>

#include "tutrace/export.h"
#include "tutrace/parameters.h"

namespace py = pybind11;

namespace tutrace::python {
namespace {

// The options of the loader, the untangler's cap and the plate, beside the table's.
const std::vector<std::string> kLoaderKeywords = {"threshold", "channel", "labels", "object", "frames", "on_gap",
                                                  "on_empty", "max_frame_pixels"};
const std::vector<std::string> kOtherKeywords = {"preset", "untangle_cap", "fps", "first_frame"};

[[noreturn]] void refuse(const std::string& key, const std::string& problem) {
  throw py::value_error(key + " " + problem);
}

bool isNumber(const py::handle& value) {
  return !py::isinstance<py::bool_>(value) && (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value));
}

double numberIn(const std::string& key, const py::handle& value, const ValueRange& range) {
  if (py::isinstance<py::str>(value)) {
    const ParsedValue parsed = parseValue(value.cast<std::string>(), range);
    if (!parsed.problem.empty()) refuse(key, parsed.problem);
    return parsed.value;
  }
  if (!isNumber(value)) throw py::type_error(key + " expects a number (got " + std::string(py::str(value.get_type())) + ")");
  const double number = value.cast<double>();
  const std::string problem = valueProblem(range, number);
  if (!problem.empty()) refuse(key, problem);
  return number;
}

std::string choiceOf(const std::string& key, const py::handle& value, const std::vector<std::string>& names) {
  if (!py::isinstance<py::str>(value)) throw py::type_error(key + " expects a str");
  const std::string text = value.cast<std::string>();
  std::string listed;
  for (const std::string& name : names) {
    if (text == name) return text;
    listed += (listed.empty() ? "" : ", ") + name;
  }
  refuse(key, "must be one of " + listed + " (got \"" + text + "\")");
}

double parameterValue(const Parameter& p, const py::handle& value) {
  const std::string key = p.key;
  if (py::isinstance<py::str>(value)) {
    const ParsedValue parsed = parseParameterValue(p, value.cast<std::string>());
    if (!parsed.problem.empty()) refuse(key, parsed.problem);
    return parsed.value;
  }
  switch (p.type) {
    case ParameterType::Choice: throw py::type_error(key + " expects a str");
    case ParameterType::Switch:
      if (!py::isinstance<py::bool_>(value)) throw py::type_error(key + " expects a bool");
      return value.cast<bool>() ? 1.0 : 0.0;
    default: return numberIn(key, value, valueRange(p));
  }
}

std::string framesText(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  const py::tuple pair = py::tuple(py::reinterpret_borrow<py::object>(value));
  if (pair.size() != 2) throw py::type_error("frames expects (first, last) or \"A:B\"");
  const auto bound = [](const py::handle& v) {
    return std::to_string(static_cast<long long>(numberIn("frames", v, {.min = -1e9, .max = 1e9, .integer = true})));
  };
  return bound(pair[0]) + ":" + bound(pair[1]);
}

void setLoaderOption(cli::Options& o, const std::string& key, const py::handle& value) {
  if (key == "threshold") o.threshold = numberIn(key, value, {.min = 0.0, .max = 1.0});
  else if (key == "channel") o.channel = choiceOf(key, value, {"auto", "alpha", "luma", "any"});
  else if (key == "labels") o.labels = choiceOf(key, value, {"auto", "on", "off"});
  else if (key == "object") o.object = static_cast<long long>(numberIn(key, value, {.min = 0.0, .max = 65535.0, .integer = true}));
  else if (key == "frames") o.frames = framesText(value);
  else if (key == "on_gap") o.on_gap = choiceOf(key, value, {"stop", "hold"});
  else if (key == "on_empty") o.on_empty = choiceOf(key, value, {"stop", "hold"});
  else if (key == "max_frame_pixels")
    o.max_frame_pixels =
        static_cast<long long>(numberIn(key, value, {.min = 1.0, .max = static_cast<double>(1LL << 30), .integer = true}));
}

}  // namespace

std::vector<std::string> keywordNames() {
  std::vector<std::string> names;
  for (const Parameter& p : parameterTable()) names.push_back(p.key);
  names.insert(names.end(), kOtherKeywords.begin(), kOtherKeywords.end());
  names.insert(names.end(), kLoaderKeywords.begin(), kLoaderKeywords.end());
  return names;
}

cli::Options optionsFromKeywords(const py::dict& keywords, bool from_path) {
  cli::Options o;
  const std::vector<Parameter>& table = parameterTable();
  o.parameter_values.assign(table.size(), std::nullopt);
  const std::set<std::string> loader(kLoaderKeywords.begin(), kLoaderKeywords.end());
  for (const auto& [name, value] : keywords) {
    const std::string key = py::str(name);
    bool known = false;
    for (std::size_t i = 0; i < table.size(); ++i)
      if (key == table[i].key) {
        o.parameter_values[i] = parameterValue(table[i], value);
        known = true;
      }
    if (known) continue;
    if (loader.count(key)) {
      if (!from_path) throw py::type_error(key + " applies to masks read from a folder or a pattern only");
      setLoaderOption(o, key, value);
    } else if (key == "preset") {
      o.preset = choiceOf(key, value, {"product", "paper"});
    } else if (key == "untangle_cap") {
      o.untangle_cap = static_cast<long long>(numberIn(key, value, {.min = 0.0, .max = 1e9, .integer = true}));
    } else if (key == "fps") {
      o.fps = py::isinstance<py::str>(value) ? value.cast<std::string>() : std::string(py::str(value));
      try {
        parseFrameRate(o.fps);
      } catch (const std::exception& e) {
        throw py::value_error(e.what());
      }
    } else if (key == "first_frame") {
      o.first_frame_number = static_cast<long long>(numberIn(key, value, {.min = -1e15, .max = 1e15, .integer = true}));
    } else {
      std::string valid;
      for (const std::string& n : keywordNames()) valid += (valid.empty() ? "" : ", ") + n;
      throw py::type_error("trace() got an unexpected keyword argument '" + key + "'; valid ones: " + valid);
    }
  }
  return o;
}

}  // namespace tutrace::python
