// Inputs found by the fuzz targets (fuzz/) that broke a promise, kept as plain tests.
// Each input is also in the target's seed corpus, so every fuzz run replays it too.
#include <gtest/gtest.h>

#include <string>

#include "tutrace/error.h"
#include "tutrace/shape_json.h"

namespace tutrace {
namespace {

std::string shapeWith(const std::string& field, const std::string& value) {
  std::string fields[][2] = {{"width", "4"}, {"height", "3"}, {"first_frame", "0"}, {"last_frame", "2"},
                             {"vertex_count", "1"}, {"version", "1"}, {"source_first_frame", "0"}, {"frame", "0"}};
  for (auto& f : fields)
    if (f[0] == field) f[1] = value;
  auto get = [&](const char* name) {
    for (auto& f : fields)
      if (f[0] == name) return f[1];
    return std::string();
  };
  return R"({"format":"tutrace-shape","version":)" + get("version") + R"(,"width":)" + get("width") +
         R"(,"height":)" + get("height") + R"(,"pixel_aspect":1,"fps":24,"source_first_frame":)" +
         get("source_first_frame") + R"(,"first_frame":)" + get("first_frame") + R"(,"last_frame":)" +
         get("last_frame") + R"(,"closed":true,"vertex_count":)" + get("vertex_count") +
         R"(,"keyframes":[{"frame":)" + get("frame") + R"(,"points":[[1,2]]}]})";
}

// fuzz_shape_json: "width": 1e20 reached nlohmann's get<int>(), a float-to-int
// overflow (undefined behaviour, UBSan abort). Every integer field is now range-checked.
TEST(FuzzRegression, ShapeJsonIntegerFieldsOutOfRangeAreBadInput) {
  ASSERT_NO_THROW(shapeFromJson(shapeWith("width", "4")));
  for (const char* field : {"width", "height", "first_frame", "last_frame", "vertex_count", "version", "frame"})
    for (const char* value : {"1e20", "-1e300", "2147483648", "18446744073709551615", "2.5", "\"4\""}) {
      try {
        shapeFromJson(shapeWith(field, value), "s.json");
        ADD_FAILURE() << field << " = " << value << " was accepted";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::BadInput) << field << " = " << value;
        EXPECT_EQ(e.path(), "s.json");
      }
    }
  EXPECT_THROW(shapeFromJson(shapeWith("source_first_frame", "1e19")), Error);
  // Exports write first number + frame: past 2^53 no longer exact, near 2^63 overflowing.
  EXPECT_THROW(shapeFromJson(shapeWith("source_first_frame", "9223372036854775807")), Error);
  EXPECT_THROW(shapeFromJson(shapeWith("source_first_frame", "9007199254740993")), Error);
  EXPECT_EQ(shapeFromJson(shapeWith("source_first_frame", "-9007199254740992")).source_first_frame, -9007199254740992LL);
  // An integral float, as another writer may produce, still reads.
  EXPECT_EQ(shapeFromJson(shapeWith("width", "854.0")).width, 854);
}

}  // namespace
}  // namespace tutrace
