// Project file reader and writer (see project_file.h). The reader checks every field's
// type and range before use so any byte string gives a project or an Error.
#include "tutrace/project_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tutrace/atomic_file.h"
#include "tutrace/error.h"

namespace tutrace {

using nlohmann::json;

namespace {

const char* channelKey(ChannelMode mode) {
  switch (mode) {
    case ChannelMode::Auto: return "auto";
    case ChannelMode::Alpha: return "alpha";
    case ChannelMode::Luma: return "luma";
    case ChannelMode::Any: return "any";
  }
  return "auto";
}
const char* temporalKey(TemporalError e) {
  switch (e) {
    case TemporalError::Boundary: return "boundary";
    case TemporalError::Position: return "position";
    case TemporalError::PaperR2N: return "paper";
  }
  return "boundary";
}

// Field readers: each throws a message naming the field path.
struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(ErrorKind::BadInput, source + ": not a valid tutrace-project: " + field + " " + what, source);
  }
  const json& member(const json& object, const char* key, const std::string& path) const {
    auto it = object.find(key);
    if (it == object.end()) fail(path + key, "is missing");
    return *it;
  }
  double number(const json& v, const std::string& field, double lo, double hi) const {
    if (!v.is_number()) fail(field, "is not a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) fail(field, "is out of range");
    return x;
  }
  int integer(const json& v, const std::string& field, long long lo, long long hi) const {
    if (!v.is_number_integer()) fail(field, "is not an integer");
    long long x = 0;
    if (v.is_number_unsigned()) {
      const auto u = v.get<unsigned long long>();
      if (u > static_cast<unsigned long long>(hi)) fail(field, "is out of range");
      x = static_cast<long long>(u);
    } else {
      x = v.get<long long>();
    }
    if (x < lo || x > hi) fail(field, "is out of range");
    return static_cast<int>(x);
  }
  std::string string(const json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "is not a string");
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& field) const {
    if (!v.is_boolean()) fail(field, "is not a boolean");
    return v.get<bool>();
  }
  Vec2 point(const json& v, const std::string& field) const {
    if (!v.is_array() || v.size() != 2) fail(field, "is not an [x, y] pair");
    return {number(v[0], field + "[0]", -1e9, 1e9), number(v[1], field + "[1]", -1e9, 1e9)};
  }
  std::vector<int> frames(const json& v, const std::string& field) const {
    if (!v.is_array()) fail(field, "is not an array");
    if (v.size() > static_cast<std::size_t>(kProjectMaxKeyframeEdits)) fail(field, "is too long");
    std::vector<int> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(integer(v[i], field + "[" + std::to_string(i) + "]", -(1LL << 30), 1LL << 30));
    return out;
  }
};

}  // namespace

std::string projectToJson(const Project& p) {
  json j;
  j["format"] = "tutrace-project";
  j["version"] = 1;
  j["input"] = p.input;
  j["plate"] = p.plate;
  j["sequence"] = {{"channel", channelKey(p.sequence.channel)},
                   {"threshold", p.sequence.threshold},
                   {"on_gap", p.sequence.on_gap == GapPolicy::Hold ? "hold" : "stop"},
                   {"on_empty", p.sequence.on_empty == EmptyPolicy::Hold ? "hold" : "stop"}};
  j["params"] = {{"d_max", p.params.contour.d_max},
                 {"err_max", p.params.contour.err_max},
                 {"n_iter", p.params.match.n_iter},
                 {"similarity", p.params.match.similarity},
                 {"untangle", p.params.untangle.method == UntangleMethod::Paper ? "paper" : "sequential"},
                 {"l_max", p.params.spatial.l_max},
                 {"w_base", p.params.spatial.w_base},
                 {"theta_kf", p.params.temporal.theta_kf},
                 {"refit_shift", p.params.refit.enabled ? p.params.refit.max_shift : 0.0},
                 {"skip_tolerance", p.params.untangle.skip_tolerance},
                 {"temporal_error", temporalKey(p.params.temporal.error)}};
  json pins = json::array();
  for (const Pin& pin : p.pins)
    pins.push_back({{"vertex", pin.vertex},
                    {"frame", pin.frame},
                    {"position", {pin.position.x, pin.position.y}},
                    {"anchor", {pin.anchor.x, pin.anchor.y}},
                    {"orphaned", pin.orphaned}});
  j["pins"] = std::move(pins);
  j["added_keyframes"] = p.added_keyframes;
  j["deleted_keyframes"] = p.deleted_keyframes;
  j["current_frame"] = p.current_frame;
  return j.dump(1) + "\n";
}

Project projectFromJson(const std::string& text, const std::string& source_name) {
  const Reader r{source_name};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    r.fail("file", std::string("has a JSON syntax error: ") + e.what());
  }
  if (!j.is_object()) r.fail("file", "is not a JSON object");
  if (r.string(r.member(j, "format", ""), "format") != "tutrace-project") r.fail("format", "is not \"tutrace-project\"");
  if (r.integer(r.member(j, "version", ""), "version", 0, 1 << 30) != 1) r.fail("version", "is not 1");
  Project p;
  p.input = r.string(r.member(j, "input", ""), "input");
  if (auto it = j.find("plate"); it != j.end()) p.plate = r.string(*it, "plate");

  const json& seq = r.member(j, "sequence", "");
  if (!seq.is_object()) r.fail("sequence", "is not an object");
  const std::string channel = r.string(r.member(seq, "channel", "sequence."), "sequence.channel");
  if (channel == "auto") p.sequence.channel = ChannelMode::Auto;
  else if (channel == "alpha") p.sequence.channel = ChannelMode::Alpha;
  else if (channel == "luma") p.sequence.channel = ChannelMode::Luma;
  else if (channel == "any") p.sequence.channel = ChannelMode::Any;
  else r.fail("sequence.channel", "is not auto, alpha, luma or any");
  p.sequence.threshold = r.number(r.member(seq, "threshold", "sequence."), "sequence.threshold", 0.0, 1.0);
  auto policy = [&](const char* key) {
    const std::string v = r.string(r.member(seq, key, "sequence."), std::string("sequence.") + key);
    if (v != "stop" && v != "hold") r.fail(std::string("sequence.") + key, "is not stop or hold");
    return v == "hold";
  };
  p.sequence.on_gap = policy("on_gap") ? GapPolicy::Hold : GapPolicy::Stop;
  p.sequence.on_empty = policy("on_empty") ? EmptyPolicy::Hold : EmptyPolicy::Stop;

  const json& params = r.member(j, "params", "");
  if (!params.is_object()) r.fail("params", "is not an object");
  auto param = [&](const char* key) -> const json& { return r.member(params, key, "params."); };
  const std::string pp = "params.";
  p.params.contour.d_max = r.number(param("d_max"), pp + "d_max", 1e-3, 1e6);
  p.params.contour.err_max = r.number(param("err_max"), pp + "err_max", 0.0, 1e6);
  p.params.match.n_iter = r.integer(param("n_iter"), pp + "n_iter", 0, 100000);
  p.params.match.similarity = r.boolean(param("similarity"), pp + "similarity");
  const std::string method = r.string(param("untangle"), pp + "untangle");
  if (method != "sequential" && method != "paper") r.fail(pp + "untangle", "is not sequential or paper");
  p.params.untangle.method = method == "paper" ? UntangleMethod::Paper : UntangleMethod::Sequential;
  p.params.spatial.l_max = r.integer(param("l_max"), pp + "l_max", 1, 100000);
  p.params.spatial.w_base = r.number(param("w_base"), pp + "w_base", 0.0, 1e6);
  p.params.temporal.theta_kf = r.number(param("theta_kf"), pp + "theta_kf", 0.0, 1e6);
  const double refit_shift = r.number(param("refit_shift"), pp + "refit_shift", 0.0, 1e6);
  p.params.refit.enabled = refit_shift > 0.0;
  p.params.refit.max_shift = refit_shift > 0.0 ? refit_shift : p.params.refit.max_shift;
  p.params.untangle.skip_tolerance = r.number(param("skip_tolerance"), pp + "skip_tolerance", 0.0, 1e6);
  const std::string terr = r.string(param("temporal_error"), pp + "temporal_error");
  if (terr == "boundary") p.params.temporal.error = TemporalError::Boundary;
  else if (terr == "position") p.params.temporal.error = TemporalError::Position;
  else if (terr == "paper") p.params.temporal.error = TemporalError::PaperR2N;
  else r.fail(pp + "temporal_error", "is not boundary, position or paper");

  const json& pins = r.member(j, "pins", "");
  if (!pins.is_array()) r.fail("pins", "is not an array");
  if (pins.size() > static_cast<std::size_t>(kProjectMaxPins)) r.fail("pins", "is too long");
  for (std::size_t i = 0; i < pins.size(); ++i) {
    const std::string at = "pins[" + std::to_string(i) + "].";
    const json& e = pins[i];
    if (!e.is_object()) r.fail(at.substr(0, at.size() - 1), "is not an object");
    Pin pin;
    pin.vertex = r.integer(r.member(e, "vertex", at), at + "vertex", 0, 1 << 30);
    pin.frame = r.integer(r.member(e, "frame", at), at + "frame", -(1LL << 30), 1LL << 30);
    pin.position = r.point(r.member(e, "position", at), at + "position");
    pin.anchor = r.point(r.member(e, "anchor", at), at + "anchor");
    pin.orphaned = r.boolean(r.member(e, "orphaned", at), at + "orphaned");
    p.pins.push_back(pin);
  }
  p.added_keyframes = r.frames(r.member(j, "added_keyframes", ""), "added_keyframes");
  p.deleted_keyframes = r.frames(r.member(j, "deleted_keyframes", ""), "deleted_keyframes");
  p.current_frame = r.integer(r.member(j, "current_frame", ""), "current_frame", -(1LL << 30), 1LL << 30);
  return p;
}

void saveProject(const std::string& path, const Project& project) { writeFileAtomically(path, projectToJson(project)); }

Project loadProject(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::BadInput, path + ": cannot open the project file", path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(ErrorKind::BadInput, path + ": cannot read the project file", path);
  return projectFromJson(text.str(), path);
}

}  // namespace tutrace
