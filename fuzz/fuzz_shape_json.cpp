// Shape JSON reader: any text either is rejected with Error(BadInput) or reads as a
// shape that satisfies the schema, writes back, and reads back identically.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "tutrace/error.h"
#include "tutrace/shape_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tutrace;
  const std::string text(reinterpret_cast<const char*>(data), size);
  AnimatedShape shape;
  try {
    shape = shapeFromJson(text, "fuzz.json");
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadInput && e.path() == "fuzz.json");
    return 0;
  }
  FUZZ_CHECK(shape.width > 0 && shape.height > 0 && shape.first_frame <= shape.last_frame);
  FUZZ_CHECK(!shape.keyframes.empty());
  for (std::size_t k = 0; k < shape.keyframes.size(); ++k) {
    FUZZ_CHECK(shape.keyframes[k].points.size() == shape.keyframes.front().points.size());
    if (k > 0) FUZZ_CHECK(shape.keyframes[k].frame > shape.keyframes[k - 1].frame);
  }
  const AnimatedShape back = shapeFromJson(shapeToJson(shape), "round trip");
  FUZZ_CHECK(back.width == shape.width && back.height == shape.height && back.fps == shape.fps &&
             back.pixel_aspect == shape.pixel_aspect && back.first_frame == shape.first_frame &&
             back.last_frame == shape.last_frame && back.source_first_frame == shape.source_first_frame &&
             back.closed == shape.closed && back.params == shape.params);
  FUZZ_CHECK(back.keyframes.size() == shape.keyframes.size());
  for (std::size_t k = 0; k < shape.keyframes.size(); ++k) {
    FUZZ_CHECK(back.keyframes[k].frame == shape.keyframes[k].frame);
    FUZZ_CHECK(back.keyframes[k].points == shape.keyframes[k].points);
  }
  // Evaluation inside, between and outside the keys.
  for (double f : {static_cast<double>(shape.first_frame) - 1.0, static_cast<double>(shape.first_frame),
                   0.5 * (static_cast<double>(shape.first_frame) + shape.last_frame), static_cast<double>(shape.last_frame) + 1.0})
    FUZZ_CHECK(shape.evaluate(f).size() == shape.keyframes.front().points.size());
  return 0;
}
