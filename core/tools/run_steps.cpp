#include "run_steps.h"

#include <optional>
#include <string>

#include "tutrace/label_maps.h"

namespace tutrace::cli {

LoadedMatte loadMatte(const Options& o, const Progress& progress) {
  const LabelMapMode mode = o.labels == "on" ? LabelMapMode::On : o.labels == "off" ? LabelMapMode::Off : LabelMapMode::Auto;
  if (o.object && (mode == LabelMapMode::Off || (mode == LabelMapMode::Auto && !isLabelMapSequence(o.input))))
    throw Error(ErrorKind::BadUsage, "--object picks an object of a label map, and " + o.input +
                                         " is read as binary masks (palette PNGs are label maps; --labels on reads "
                                         "grey values as ids)");
  std::optional<int> only;
  if (o.object) only = static_cast<int>(*o.object);
  return tutrace::loadMatte(o.input, sequenceParams(o), mode, only, progress);
}

void stampPlate(ShapeSetResult& result, const Options& o, const FrameRate& fps) {
  ShapeSet& set = result.set;
  set.params["threshold"] = o.threshold;
  set.fps = fps.value();
  if (o.first_frame_number) set.source_first_frame = *o.first_frame_number;
  for (AnimatedShape& shape : set.shapes) {
    shape.params["threshold"] = o.threshold;
    shape.fps = set.fps;
    shape.source_first_frame = set.source_first_frame;
  }
  // The first shape is the one --shapes largest makes: its stages are reported in full.
  result.sources.front().result.shape = set.shapes.front();
}

}  // namespace tutrace::cli
