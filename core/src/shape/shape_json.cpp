#include "tutrace/shape_json.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tutrace/atomic_file.h"
#include "tutrace/error.h"

namespace tutrace {

using nlohmann::json;

// Exports write source_first_frame + frame, and Lottie keeps frame numbers as doubles:
// past 2^53 they would stop being exact (and near the long long limit overflow).
constexpr long long kLargestExactDouble = 1LL << 53;

std::string shapeToJson(const AnimatedShape& shape) {
  json j;
  j["format"] = "tutrace-shape";
  j["version"] = 1;
  j["width"] = shape.width;
  j["height"] = shape.height;
  j["pixel_aspect"] = shape.pixel_aspect;
  j["fps"] = shape.fps;
  j["source_first_frame"] = shape.source_first_frame;
  j["first_frame"] = shape.first_frame;
  j["last_frame"] = shape.last_frame;
  j["closed"] = shape.closed;
  j["vertex_count"] = shape.vertexCount();
  json keys = json::array();
  for (const Keyframe& k : shape.keyframes) {
    json points = json::array();
    for (Vec2 p : k.points) points.push_back({p.x, p.y});
    keys.push_back({{"frame", k.frame}, {"points", std::move(points)}});
  }
  j["keyframes"] = std::move(keys);
  json params = json::object();
  for (const auto& [name, value] : shape.params) params[name] = value;
  j["params"] = std::move(params);
  return j.dump(1) + "\n";
}

AnimatedShape shapeFromJson(const std::string& text, const std::string& source_name) {
  auto fail = [&](const std::string& what) -> AnimatedShape {
    throw Error(ErrorKind::BadInput, source_name + ": not a valid tutrace-shape: " + what, source_name);
  };
  // Integer fields must hold integral values in range: get<int>() on 1e20 is a
  // float-to-int overflow, undefined behaviour (found by fuzz/fuzz_shape_json).
  // An integral float (854.0, from another writer) is accepted.
  auto integer = [&](const json& object, const char* key, long long lo = std::numeric_limits<int>::min(),
                     long long hi = std::numeric_limits<int>::max()) {
    const json& v = object.at(key);
    long long value = 0;
    bool fits = false;
    if (v.is_number_unsigned()) {
      fits = v.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<long long>::max());
      value = fits ? static_cast<long long>(v.get<unsigned long long>()) : 0;
    } else if (v.is_number_integer()) {
      fits = true;
      value = v.get<long long>();
    } else if (v.is_number_float()) {
      const double d = v.get<double>();
      fits = d == std::floor(d) && std::abs(d) < 9.2e18;  // within long long, so the cast is defined
      value = fits ? static_cast<long long>(d) : 0;
    }
    if (!fits || value < lo || value > hi)
      fail(std::string("\"") + key + "\" must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "], got " + v.dump());
    return value;
  };
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    return fail(std::string("JSON syntax error: ") + e.what());
  }
  try {
    if (!j.is_object() || j.value("format", "") != "tutrace-shape") return fail("\"format\" is not \"tutrace-shape\"");
    if (integer(j, "version") != 1) return fail("unsupported version " + j.at("version").dump());
    AnimatedShape shape;
    shape.width = static_cast<int>(integer(j, "width"));
    shape.height = static_cast<int>(integer(j, "height"));
    shape.pixel_aspect = j.at("pixel_aspect").get<double>();
    shape.fps = j.at("fps").get<double>();
    shape.source_first_frame =
        integer(j, "source_first_frame", -kLargestExactDouble, kLargestExactDouble);
    shape.first_frame = static_cast<int>(integer(j, "first_frame"));
    shape.last_frame = static_cast<int>(integer(j, "last_frame"));
    shape.closed = j.at("closed").get<bool>();
    const int n = static_cast<int>(integer(j, "vertex_count"));
    if (shape.width <= 0 || shape.height <= 0) return fail("width and height must be positive");
    if (!(shape.pixel_aspect > 0) || !(shape.fps > 0)) return fail("pixel_aspect and fps must be positive");
    if (shape.last_frame < shape.first_frame) return fail("last_frame is before first_frame");
    if (n < 0) return fail("negative vertex_count");
    const json& keys = j.at("keyframes");
    if (!keys.is_array() || keys.empty()) return fail("\"keyframes\" must be a non-empty array");
    for (const json& k : keys) {
      Keyframe key;
      key.frame = static_cast<int>(integer(k, "frame"));
      if (!shape.keyframes.empty() && key.frame <= shape.keyframes.back().frame)
        return fail("keyframes are not sorted by frame (frame " + std::to_string(key.frame) + ")");
      const json& points = k.at("points");
      if (!points.is_array() || static_cast<int>(points.size()) != n)
        return fail("keyframe " + std::to_string(key.frame) + " has " + std::to_string(points.size()) +
                    " points, vertex_count is " + std::to_string(n));
      for (const json& p : points) {
        if (!p.is_array() || p.size() != 2) return fail("a point is not an [x, y] pair");
        key.points.push_back({p[0].get<double>(), p[1].get<double>()});
      }
      shape.keyframes.push_back(std::move(key));
    }
    if (j.contains("params") && j["params"].is_object())
      for (const auto& [name, value] : j["params"].items())
        if (value.is_number()) shape.params[name] = value.get<double>();
    return shape;
  } catch (const json::exception& e) {
    return fail(std::string("missing or mistyped field: ") + e.what());
  }
}

void saveShape(const std::string& path, const AnimatedShape& shape) { writeFileAtomically(path, shapeToJson(shape)); }

AnimatedShape loadShape(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::BadInput, "cannot read " + path, path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return shapeFromJson(buffer.str(), path);
}

}  // namespace tutrace
