#include "tutrace/shape_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tutrace/error.h"

namespace tutrace {
namespace {

AnimatedShape sampleShape() {
  AnimatedShape s;
  s.width = 854;
  s.height = 480;
  s.source_first_frame = 1001;
  s.first_frame = 2;
  s.last_frame = 40;
  s.keyframes = {{2, {{1.25, 2.5}, {100.125, 3}, {50, 60.0625}}}, {40, {{2, 3}, {101, 4}, {51, 61}}}};
  s.params = {{"d_max", 20}, {"err_max", 2}, {"n_iter", 20}, {"l_max", 5}, {"w_base", 0.5}, {"theta_kf", 3}};
  return s;
}

TEST(ShapeJson, RoundTripIsExact) {
  const AnimatedShape s = sampleShape();
  const AnimatedShape back = shapeFromJson(shapeToJson(s));
  EXPECT_EQ(back.width, s.width);
  EXPECT_EQ(back.source_first_frame, 1001);
  EXPECT_EQ(back.first_frame, 2);
  EXPECT_EQ(back.last_frame, 40);
  ASSERT_EQ(back.keyframeCount(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(back.keyframes[k].frame, s.keyframes[k].frame);
    for (int v = 0; v < 3; ++v) EXPECT_EQ(back.keyframes[k].points[v], s.keyframes[k].points[v]);
  }
  EXPECT_EQ(back.params, s.params);
}

TEST(ShapeJson, HasTheRequiredSchema) {
  const nlohmann::json j = nlohmann::json::parse(shapeToJson(sampleShape()));
  for (const char* field : {"format", "version", "width", "height", "pixel_aspect", "fps", "source_first_frame",
                            "first_frame", "last_frame", "params", "shapes"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["format"], "tutrace-shape");
  EXPECT_EQ(j["version"], 2);
  ASSERT_EQ(j["shapes"].size(), 1u);
  const nlohmann::json& shape = j["shapes"][0];
  for (const char* field : {"name", "label", "role", "parent", "first_frame", "last_frame", "curve", "closed",
                            "vertex_count", "keyframes"})
    EXPECT_TRUE(shape.contains(field)) << field;
  EXPECT_EQ(shape["role"], "fill");
  EXPECT_EQ(shape["curve"], "polygon");
  EXPECT_EQ(shape["vertex_count"], 3);
  EXPECT_FALSE(shape.contains("transform"));  // identity: absent
  EXPECT_EQ(shape["keyframes"][0]["points"][1][0], 100.125);
  for (const char* p : {"d_max", "err_max", "n_iter", "l_max", "w_base", "theta_kf"}) EXPECT_TRUE(j["params"].contains(p));
}

TEST(ShapeJson, ReadsVersionOne) {
  const AnimatedShape s = sampleShape();
  nlohmann::json one = nlohmann::json::parse(shapeToJson(s));
  nlohmann::json v1 = one["shapes"][0];
  for (const char* field : {"format", "width", "height", "pixel_aspect", "fps", "source_first_frame", "first_frame",
                            "last_frame", "params"})
    v1[field] = one[field];
  v1["version"] = 1;
  const AnimatedShape back = shapeFromJson(v1.dump(), "v1.json");
  ASSERT_EQ(back.keyframeCount(), s.keyframeCount());
  EXPECT_EQ(back.keyframes[1].points[2], s.keyframes[1].points[2]);
  EXPECT_TRUE(back.transform.isIdentity());
}

TEST(ShapeJson, TransformTrackRoundTripsAndMovesThePoints) {
  AnimatedShape s = sampleShape();
  s.transform.kind = TransformKind::Similarity;
  s.transform.center = {50.0, 60.0};
  s.transform.keyframes = {{2, {0.0, 0.0}, 0.0, 1.0, {}}, {40, {10.0, -4.0}, 90.0, 2.0, {}}};
  const AnimatedShape back = shapeFromJson(shapeToJson(s), "t.json");
  ASSERT_EQ(back.transform.kind, TransformKind::Similarity);
  ASSERT_EQ(back.transform.keyframes.size(), 2u);
  EXPECT_EQ(back.transform.keyframes[1].rotate, 90.0);
  // Frame 40: 90 degrees clockwise on screen and twice the size about the centre, then translated.
  const Vec2 p = s.keyframes[1].points[0];
  const Vec2 expected{50.0 - 2.0 * (p.y - 60.0) + 10.0, 60.0 + 2.0 * (p.x - 50.0) - 4.0};
  const Polygon at40 = back.evaluate(40);
  EXPECT_NEAR(at40[0].x, expected.x, 1e-9);
  EXPECT_NEAR(at40[0].y, expected.y, 1e-9);
  // The local points are unchanged, and the inverse map brings the image point back.
  EXPECT_EQ(back.evaluateLocal(40)[0], p);
  const Vec2 local = back.transform.at(40).applyInverse(at40[0], back.transform.center);
  EXPECT_NEAR(local.x, p.x, 1e-9);
  EXPECT_NEAR(local.y, p.y, 1e-9);
  // Affine: the matrix wins.
  s.transform.kind = TransformKind::Affine;
  s.transform.keyframes[1].linear = {1.0, 0.5, 0.0, 1.0, {}};
  const AnimatedShape affine = shapeFromJson(shapeToJson(s), "a.json");
  const Polygon sheared = affine.evaluate(40);
  EXPECT_NEAR(sheared[0].y, 60.0 + 0.5 * (p.x - 50.0) + (p.y - 60.0) - 4.0, 1e-9);
}

TEST(ShapeJson, RejectsInconsistentFiles) {
  nlohmann::json j = nlohmann::json::parse(shapeToJson(sampleShape()));
  j["shapes"][0]["keyframes"][1]["points"].erase(0);
  EXPECT_THROW(shapeFromJson(j.dump(), "x.json"), Error);
  j = nlohmann::json::parse(shapeToJson(sampleShape()));
  std::swap(j["shapes"][0]["keyframes"][0], j["shapes"][0]["keyframes"][1]);
  EXPECT_THROW(shapeFromJson(j.dump(), "x.json"), Error);
  j = nlohmann::json::parse(shapeToJson(sampleShape()));
  j["shapes"][0]["transform"] = {{"kind", "perspective"}, {"center", {0, 0}}, {"keyframes", nlohmann::json::array()}};
  EXPECT_THROW(shapeFromJson(j.dump(), "x.json"), Error);
  try {
    shapeFromJson("{not json", "broken.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
}

TEST(ShapeJson, SaveIsAtomicAndLoads) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tutrace_json_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "shape.json").string();
  saveShape(path, sampleShape());
  EXPECT_EQ(loadShape(path).vertexCount(), 3);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) { (void)entry; ++files; }
  EXPECT_EQ(files, 1);  // no temporary left behind
  // A destination under a regular file cannot be written, and the error names it.
  try {
    saveShape((dir / "shape.json" / "inner.json").string(), sampleShape());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::OutputFailed);
  }
  EXPECT_EQ(loadShape(path).vertexCount(), 3);  // the previous file is untouched
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tutrace
