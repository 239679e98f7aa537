// Project file reader and writer (see project_file.h). The reader checks every field's
// type and range before use so any byte string gives a project or an Error.
#include "tutrace/project_file.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/parameters.h"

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
  double number(const json& v, const std::string& field, const ValueRange& range) const {
    if (!v.is_number()) fail(field, "is not a number");
    const std::string problem = valueProblem(range, v.get<double>());
    if (!problem.empty()) fail(field, problem);
    return v.get<double>();
  }
  double number(const json& v, const std::string& field, double lo, double hi) const {
    return number(v, field, ValueRange{.min = lo, .max = hi});
  }
  int integer(const json& v, const std::string& field, long long lo, long long hi, const char* unit = "") const {
    if (!v.is_number_integer()) fail(field, "is not an integer");
    // As a double only to describe it: the range is checked on the integer itself.
    const double shown = v.get<double>();
    const ValueRange range{.min = static_cast<double>(lo), .max = static_cast<double>(hi), .integer = true, .unit = unit};
    // Non-negative JSON integers arrive unsigned, and may be past LLONG_MAX (hi >= 0 here).
    const bool too_big = v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi);
    const bool fits = !too_big && v.get<long long>() >= lo && v.get<long long>() <= hi;
    if (!fits) fail(field, "must be " + describeRange(range) + " (got " + formatNumber(shown) + ")");
    return static_cast<int>(v.get<long long>());
  }
  // A parameter's value as its row of the parameter table stores it (see parameterTable()).
  double parameter(const json& v, const std::string& field, const Parameter& p) const {
    switch (p.type) {
      case ParameterType::Real: return number(v, field, valueRange(p));
      case ParameterType::Integer:
        return integer(v, field, static_cast<long long>(p.min), static_cast<long long>(p.max), p.unit);
      case ParameterType::Switch: return boolean(v, field) ? 1.0 : 0.0;
      case ParameterType::Choice: {
        const ParsedValue choice = parseParameterValue(p, string(v, field));
        if (!choice.problem.empty()) fail(field, choice.problem);
        return choice.value;
      }
    }
    fail(field, "has an unknown type");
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

json shapeEditsJson(int index, const ShapeEdits& e) {
  json pins = json::array();
  for (const Pin& pin : e.pins) {
    json one = {{"vertex", pin.vertex},
                {"frame", pin.frame},
                {"position", {pin.position.x, pin.position.y}},
                {"anchor", {pin.anchor.x, pin.anchor.y}},
                {"orphaned", pin.orphaned}};
    if (pin.tangents) {
      one["in"] = {pin.in.x, pin.in.y};
      one["out"] = {pin.out.x, pin.out.y};
    }
    pins.push_back(std::move(one));
  }
  json corners = json::array();
  for (const CornerEdit& c : e.corners)
    corners.push_back({{"vertex", c.vertex},
                       {"corner", c.corner},
                       {"frame", c.frame},
                       {"anchor", {c.anchor.x, c.anchor.y}},
                       {"orphaned", c.orphaned}});
  json out = {{"index", index},         {"name", e.name},
              {"hidden", e.hidden},     {"locked", e.locked},
              {"pins", std::move(pins)}, {"corners", std::move(corners)},
              {"added_keyframes", e.added_keyframes}, {"deleted_keyframes", e.deleted_keyframes}};
  // Only when there are some: projects without point deletions read as they always did.
  if (!e.deleted_points.empty()) {
    json deleted = json::array();
    for (const PointDeletion& d : e.deleted_points)
      deleted.push_back({{"vertex", d.vertex},
                         {"frame", d.frame},
                         {"anchor", {d.anchor.x, d.anchor.y}},
                         {"orphaned", d.orphaned}});
    out["deleted_points"] = std::move(deleted);
  }
  if (!e.inserted_points.empty()) {
    json inserted = json::array();
    for (const PointInsertion& i : e.inserted_points) {
      json one = {{"vertex", i.vertex},
                  {"t", i.t},
                  {"frame", i.frame},
                  {"anchor", {i.anchor.x, i.anchor.y}},
                  {"orphaned", i.orphaned}};
      if (!i.pins.empty()) {
        json pins = json::array();
        for (const InsertedPin& pin : i.pins) {
          json moved = {{"frame", pin.frame}, {"position", {pin.position.x, pin.position.y}}};
          if (pin.tangents) {
            moved["in"] = {pin.in.x, pin.in.y};
            moved["out"] = {pin.out.x, pin.out.y};
          }
          pins.push_back(std::move(moved));
        }
        one["pins"] = std::move(pins);
      }
      inserted.push_back(std::move(one));
    }
    out["inserted_points"] = std::move(inserted);
  }
  if (!e.held_keyframes.empty()) out["held_keyframes"] = e.held_keyframes;
  return out;
}

// Each object of the optional array `key` of `e`, read with its field prefix ("corners[2].").
template <class Read>
void readOptionalObjects(const Reader& r, const json& e, const std::string& at, const char* key, Read read) {
  const auto it = e.find(key);
  if (it == e.end()) return;
  if (!it->is_array()) r.fail(at + key, "is not an array");
  if (it->size() > static_cast<std::size_t>(kProjectMaxPins)) r.fail(at + key, "is too long");
  for (std::size_t i = 0; i < it->size(); ++i) {
    const std::string in = at + key + "[" + std::to_string(i) + "].";
    const json& object = (*it)[i];
    if (!object.is_object()) r.fail(in.substr(0, in.size() - 1), "is not an object");
    read(object, in);
  }
}

// A pin's frame and position, and its tangents, which come as a pair or not at all (of
// a Pin or an InsertedPin, under the field prefix `in`).
template <class AnyPin>
void readPinPlace(const Reader& r, const json& p, const std::string& in, AnyPin& pin) {
  pin.frame = r.integer(r.member(p, "frame", in), in + "frame", -(1LL << 30), 1LL << 30);
  pin.position = r.point(r.member(p, "position", in), in + "position");
  if (p.contains("in") || p.contains("out")) {
    pin.tangents = true;
    pin.in = r.point(r.member(p, "in", in), in + "in");
    pin.out = r.point(r.member(p, "out", in), in + "out");
  }
}

// The edits of one shape from `e`, field names under `at` ("" for a version 1 file's top level).
// `pins`, `added_keyframes` and `deleted_keyframes` are required at the top level of version 1.
ShapeEdits readShapeEdits(const Reader& r, const json& e, const std::string& at, bool version1) {
  ShapeEdits out;
  if (!version1) {
    if (auto it = e.find("name"); it != e.end()) out.name = r.string(*it, at + "name");
    if (auto it = e.find("hidden"); it != e.end()) out.hidden = r.boolean(*it, at + "hidden");
    if (auto it = e.find("locked"); it != e.end()) out.locked = r.boolean(*it, at + "locked");
  }
  static const json kNone = json::array();
  auto list = [&](const char* key) -> const json& {
    if (version1) return r.member(e, key, at);
    auto it = e.find(key);
    return it == e.end() ? kNone : *it;
  };
  const json& pins = list("pins");
  if (!pins.is_array()) r.fail(at + "pins", "is not an array");
  if (pins.size() > static_cast<std::size_t>(kProjectMaxPins)) r.fail(at + "pins", "is too long");
  for (std::size_t i = 0; i < pins.size(); ++i) {
    const std::string in = at + "pins[" + std::to_string(i) + "].";
    const json& p = pins[i];
    if (!p.is_object()) r.fail(in.substr(0, in.size() - 1), "is not an object");
    Pin pin;
    pin.vertex = r.integer(r.member(p, "vertex", in), in + "vertex", 0, 1 << 30);
    readPinPlace(r, p, in, pin);
    pin.anchor = r.point(r.member(p, "anchor", in), in + "anchor");
    pin.orphaned = r.boolean(r.member(p, "orphaned", in), in + "orphaned");
    out.pins.push_back(pin);
  }
  // Optional: files written before corner edits (or point deletions) existed have none.
  readOptionalObjects(r, e, at, "corners", [&](const json& c, const std::string& in) {
    CornerEdit edit;
    edit.vertex = r.integer(r.member(c, "vertex", in), in + "vertex", 0, 1 << 30);
    edit.corner = r.boolean(r.member(c, "corner", in), in + "corner");
    edit.frame = r.integer(r.member(c, "frame", in), in + "frame", -(1LL << 30), 1LL << 30);
    edit.anchor = r.point(r.member(c, "anchor", in), in + "anchor");
    edit.orphaned = r.boolean(r.member(c, "orphaned", in), in + "orphaned");
    out.corners.push_back(edit);
  });
  readOptionalObjects(r, e, at, "deleted_points", [&](const json& d, const std::string& in) {
    PointDeletion deletion;
    deletion.vertex = r.integer(r.member(d, "vertex", in), in + "vertex", 0, 1 << 30);
    deletion.frame = r.integer(r.member(d, "frame", in), in + "frame", -(1LL << 30), 1LL << 30);
    deletion.anchor = r.point(r.member(d, "anchor", in), in + "anchor");
    deletion.orphaned = r.boolean(r.member(d, "orphaned", in), in + "orphaned");
    out.deleted_points.push_back(deletion);
  });
  readOptionalObjects(r, e, at, "inserted_points", [&](const json& i, const std::string& in) {
    PointInsertion insertion;
    insertion.vertex = r.integer(r.member(i, "vertex", in), in + "vertex", 0, 1 << 30);
    insertion.t = r.number(r.member(i, "t", in), in + "t", 0.0, 1.0);
    insertion.frame = r.integer(r.member(i, "frame", in), in + "frame", -(1LL << 30), 1LL << 30);
    insertion.anchor = r.point(r.member(i, "anchor", in), in + "anchor");
    insertion.orphaned = r.boolean(r.member(i, "orphaned", in), in + "orphaned");
    readOptionalObjects(r, i, in, "pins", [&](const json& p, const std::string& at_pin) {
      InsertedPin pin;
      readPinPlace(r, p, at_pin, pin);
      insertion.pins.push_back(pin);
    });
    out.inserted_points.push_back(insertion);
  });
  out.added_keyframes = r.frames(list("added_keyframes"), at + "added_keyframes");
  out.deleted_keyframes = r.frames(list("deleted_keyframes"), at + "deleted_keyframes");
  if (auto it = e.find("held_keyframes"); !version1 && it != e.end()) {
    out.held_keyframes = r.frames(*it, at + "held_keyframes");
    std::sort(out.held_keyframes.begin(), out.held_keyframes.end());
  }
  return out;
}

}  // namespace

const ShapeEdits& Project::edits(int shape) const {
  static const ShapeEdits kNone;
  return shape >= 0 && shape < static_cast<int>(shapes.size()) ? shapes[static_cast<std::size_t>(shape)] : kNone;
}

ShapeEdits& Project::edits(int shape) {
  if (shape >= static_cast<int>(shapes.size())) shapes.resize(static_cast<std::size_t>(shape) + 1);
  return shapes[static_cast<std::size_t>(std::max(shape, 0))];
}

std::string projectToJson(const Project& p) {
  json j;
  j["format"] = "tutrace-project";
  j["version"] = 2;
  j["input"] = p.input;
  j["plate"] = p.plate;
  j["sequence"] = {{"channel", channelKey(p.sequence.channel)},
                   {"threshold", p.sequence.threshold},
                   {"on_gap", p.sequence.on_gap == GapPolicy::Hold ? "hold" : "stop"},
                   {"on_empty", p.sequence.on_empty == EmptyPolicy::Hold ? "hold" : "stop"}};
  json params = json::object();
  for (const Parameter& row : parameterTable()) {
    const double value = row.field.get(p.params);
    switch (row.type) {
      case ParameterType::Real: params[row.key] = value; break;
      case ParameterType::Integer: params[row.key] = static_cast<long long>(value); break;
      case ParameterType::Switch: params[row.key] = value != 0.0; break;
      case ParameterType::Choice: params[row.key] = formatParameterValue(row, value); break;
    }
  }
  j["params"] = std::move(params);
  json shapes = json::array();
  for (std::size_t i = 0; i < p.shapes.size(); ++i)
    if (!p.shapes[i].empty()) shapes.push_back(shapeEditsJson(static_cast<int>(i), p.shapes[i]));
  j["shapes"] = std::move(shapes);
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
  const int version = r.integer(r.member(j, "version", ""), "version", 0, 1 << 30);
  if (version != 1 && version != 2) r.fail("version", "is not 1 or 2");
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
  // A key missing from the file keeps the paper preset's value (the struct default):
  // files written before a parameter existed still open.
  for (const Parameter& row : parameterTable())
    if (auto it = params.find(row.key); it != params.end())
      row.field.set(p.params, r.parameter(*it, std::string("params.") + row.key, row));

  if (version == 1) {
    ShapeEdits edits = readShapeEdits(r, j, "", true);
    if (!edits.empty()) p.shapes.push_back(std::move(edits));
  } else {
    const json& shapes = r.member(j, "shapes", "");
    if (!shapes.is_array()) r.fail("shapes", "is not an array");
    if (shapes.size() > static_cast<std::size_t>(kProjectMaxShapes)) r.fail("shapes", "is too long");
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const std::string at = "shapes[" + std::to_string(i) + "].";
      const json& e = shapes[i];
      if (!e.is_object()) r.fail(at.substr(0, at.size() - 1), "is not an object");
      const int index = r.integer(r.member(e, "index", at), at + "index", 0, kProjectMaxShapes - 1);
      if (!p.edits(index).empty()) r.fail(at + "index", "repeats an earlier shape's");
      p.edits(index) = readShapeEdits(r, e, at, false);
    }
  }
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
