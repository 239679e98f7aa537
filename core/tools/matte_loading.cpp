#include "matte_loading.h"

#include <memory>
#include <optional>
#include <string>

#include "tutrace/label_maps.h"
#include "tutrace/parameters.h"

namespace tutrace::cli {

LoadedMatte loadMatte(const Options& o, const Progress& progress) {
  const SequenceParams sequence = sequenceParams(o);
  const bool labels = o.labels == "on" || (o.labels == "auto" && isLabelMapSequence(o.input));
  LoadedMatte matte;
  if (!labels) {
    if (o.object)
      throw Error(ErrorKind::BadUsage, "--object picks an object of a label map, and " + o.input +
                                           " is read as binary masks (palette PNGs are label maps; --labels on reads "
                                           "grey values as ids)");
    matte.layers.push_back({"object 1", -1, std::nullopt,
                            std::make_shared<MaskSequence>(loadMaskSequence(o.input, sequence, progress))});
    return matte;
  }
  std::optional<int> only;
  if (o.object) only = static_cast<int>(*o.object);
  LabelSequence loaded = loadLabelSequence(o.input, sequence, only, progress);
  matte.report = std::move(loaded.report);
  for (LabelLayer& layer : loaded.layers)
    matte.layers.push_back({"object " + std::to_string(layer.id), layer.id, layer.colour,
                            std::make_shared<MaskSequence>(std::move(layer.masks))});
  return matte;
}

std::vector<Diagnostic> matteDiagnostics(const LoadedMatte& matte, bool largest) {
  std::vector<Diagnostic> all = matte.report;
  for (const MatteLayer& layer : matte.layers) {
    all.insert(all.end(), layer.masks->report.begin(), layer.masks->report.end());
    if (largest) all.insert(all.end(), layer.masks->cleaning_report.begin(), layer.masks->cleaning_report.end());
  }
  return all;
}

PipelineParams pipelineParams(const Options& o, const MaskSequence& masks) {
  PipelineParams params = o.preset == "paper" ? paperDefaults() : productDefaults(masks.width, masks.height);
  const std::vector<Parameter>& table = parameterTable();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (o.parameter_values[i]) table[i].field.set(params, *o.parameter_values[i]);
  params.untangle.path_cap = o.untangle_cap;
  return params;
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
