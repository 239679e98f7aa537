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
                            "first_frame", "last_frame", "closed", "vertex_count", "keyframes", "params"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["format"], "tutrace-shape");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["vertex_count"], 3);
  EXPECT_EQ(j["keyframes"][0]["points"][1][0], 100.125);
  for (const char* p : {"d_max", "err_max", "n_iter", "l_max", "w_base", "theta_kf"}) EXPECT_TRUE(j["params"].contains(p));
}

TEST(ShapeJson, RejectsInconsistentFiles) {
  nlohmann::json j = nlohmann::json::parse(shapeToJson(sampleShape()));
  j["keyframes"][1]["points"].erase(0);
  EXPECT_THROW(shapeFromJson(j.dump(), "x.json"), Error);
  j = nlohmann::json::parse(shapeToJson(sampleShape()));
  std::swap(j["keyframes"][0], j["keyframes"][1]);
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
