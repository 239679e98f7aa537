#include "tutrace/matte_loading.h"

#include <utility>

#include "tutrace/label_maps.h"

namespace tutrace {
namespace {

void addInto(BitMask& into, const BitMask& from) {
  for (int y = 0; y < into.height(); ++y)
    for (int w = 0; w < into.wordsPerRow(); ++w) into.row(y)[w] |= from.row(y)[w];
}

}  // namespace

LoadedMatte loadMatte(const std::string& input, const SequenceParams& params, LabelMapMode mode,
                      std::optional<int> only_object, const Progress& progress) {
  LoadedMatte matte;
  matte.label_maps = mode == LabelMapMode::On || (mode == LabelMapMode::Auto && isLabelMapSequence(input));
  if (!matte.label_maps) {
    if (only_object)
      throw Error(ErrorKind::BadUsage, "an object id picks an object of a label map, and " + input +
                                           " is read as binary masks");
    matte.layers.push_back(
        {"object 1", -1, std::nullopt, std::make_shared<MaskSequence>(loadMaskSequence(input, params, progress))});
    return matte;
  }
  LabelSequence loaded = loadLabelSequence(input, params, only_object, progress);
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

std::shared_ptr<const MaskSequence> unionOfLayers(const LoadedMatte& matte) {
  if (!matte.label_maps) return matte.layers.front().masks;
  auto all = std::make_shared<MaskSequence>(*matte.layers.front().masks);
  all->report = matte.report;
  all->cleaning_report.clear();
  for (std::size_t l = 0; l < matte.layers.size(); ++l) {
    const MaskSequence& layer = *matte.layers[l].masks;
    all->report.insert(all->report.end(), layer.report.begin(), layer.report.end());
    all->cleaning_report.insert(all->cleaning_report.end(), layer.cleaning_report.begin(), layer.cleaning_report.end());
    if (l == 0) continue;
    for (std::size_t f = 0; f < all->raw.size(); ++f) {
      addInto(all->raw[f], layer.raw[f]);
      addInto(all->cleaned[f], layer.cleaned[f]);
    }
  }
  return all;
}

}  // namespace tutrace
