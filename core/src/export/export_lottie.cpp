// Lottie (Bodymovin JSON): one shape layer, one group holding one animated path
// ("sh"), a white fill and the group transform. Reference: lottie/lottie-spec
// docs/specs/properties.md and docs/formats.md section 4
// (rendered back with Debian's librlottie in tests/core/test_export_lottie.cpp).
//
// Composition frames are target frames: ip = first frame of the lifetime, op = one
// past the last; keys at the target frame of each keyframe. Easing handles on the
// diagonal make the timing exactly linear; Lottie holds before the first key and
// after the last. Points are composition pixels, origin top-left, y down (unchanged);
// a non-square pixel aspect becomes the layer's x scale.
#include <cmath>
#include <nlohmann/json.hpp>

#include "tutrace/export.h"

namespace tutrace {

namespace {

using Json = nlohmann::ordered_json;

Json staticValue(Json value) { return Json{{"a", 0}, {"k", std::move(value)}}; }

Json pathValue(const Polygon& points, bool closed) {
  Json vertices = Json::array(), zero_tangents = Json::array();
  for (const Vec2& p : points) {
    vertices.push_back({p.x, p.y});
    zero_tangents.push_back({0, 0});  // straight edges
  }
  return Json{{"c", closed}, {"v", std::move(vertices)}, {"i", zero_tangents}, {"o", zero_tangents}};
}

}  // namespace

std::string exportLottie(const AnimatedShape& shape, const ExportSettings& settings) {
  const long long in_point = settings.targetFrame(shape.first_frame);
  const long long out_point = settings.targetFrame(shape.last_frame) + 1;  // op is exclusive

  Json path;
  if (shape.keyframes.size() == 1) {
    path = staticValue(pathValue(shape.keyframes.front().points, shape.closed));
  } else {
    Json keys = Json::array();
    for (std::size_t k = 0; k < shape.keyframes.size(); ++k) {
      const Keyframe& key = shape.keyframes[k];
      Json entry{{"t", settings.targetFrame(key.frame)}, {"s", Json::array({pathValue(key.points, shape.closed)})}};
      // Linear timing: both handles of the timing curve on the diagonal. The last key
      // starts no segment, so it carries no easing.
      if (k + 1 < shape.keyframes.size()) {
        entry["o"] = {{"x", {0}}, {"y", {0}}};
        entry["i"] = {{"x", {1}}, {"y", {1}}};
      }
      keys.push_back(std::move(entry));
    }
    path = Json{{"a", 1}, {"k", std::move(keys)}};
  }

  const Json group_transform{{"ty", "tr"},
                             {"p", staticValue({0, 0})},
                             {"a", staticValue({0, 0})},
                             {"s", staticValue({100, 100})},
                             {"r", staticValue(0)},
                             {"o", staticValue(100)}};
  const Json group{{"ty", "gr"},
                   {"nm", "Tutrace"},
                   {"it", Json::array({Json{{"ty", "sh"}, {"nm", "TutracePath"}, {"ks", std::move(path)}},
                                       Json{{"ty", "fl"},
                                            {"c", staticValue({1, 1, 1, 1})},
                                            {"o", staticValue(100)},
                                            {"r", 1}},
                                       group_transform})}};
  const Json layer{{"ddd", 0},
                   {"ind", 1},
                   {"ty", 4},
                   {"nm", "TutraceShape"},
                   {"sr", 1},
                   {"ks",
                    {{"o", staticValue(100)},
                     {"r", staticValue(0)},
                     {"p", staticValue({0, 0, 0})},
                     {"a", staticValue({0, 0, 0})},
                     {"s", staticValue({100.0 * shape.pixel_aspect, 100, 100})}}},
                   {"ao", 0},
                   {"shapes", Json::array({group})},
                   {"ip", in_point},
                   {"op", out_point},
                   {"st", 0},
                   {"bm", 0}};
  const Json document{{"v", "5.7.0"},
                      {"nm", "Tutrace"},
                      {"fr", settings.fps.value()},
                      {"ip", in_point},
                      {"op", out_point},
                      {"w", std::lround(shape.width * shape.pixel_aspect)},
                      {"h", shape.height},
                      {"ddd", 0},
                      {"assets", Json::array()},
                      {"layers", Json::array({layer})}};
  return document.dump() + "\n";
}

}  // namespace tutrace
