// Label map loading: the phases of a mask sequence (sequence_loading.h) with frames that
// decode to one mask per object (label_decode.h), then one layer per id, each cleaned as
// a mask sequence is, the layers in parallel.
//
// Decisions (see also label_maps.h):
// - Every layer has the same frames: those of the selection, a held gap repeating the
//   previous frame's ids, missing frames before the first file trimmed, as for masks.
// - An object missing from a frame leaves an empty mask there. Cleaning follows the
//   object's last frame that showed it, so an object coming out of an occlusion keeps
//   the component that overlaps where it was.
// - A layer's colour is the palette entry on the first frame that shows the id.
// - Palette and grey label maps do not mix in one sequence: an id would name one
//   object on some frames and another on the rest.
#include "tutrace/label_maps.h"

#include <algorithm>
#include <utility>

#include "input/label_decode.h"
#include "input/sequence_listing_detail.h"
#include "input/sequence_loading.h"
#include "support/parallel.h"

namespace tutrace {
namespace {

using detail::LabelFrame;
using detail::LabelObject;

[[noreturn]] void badInput(const std::string& message, const std::string& path = {}, int frame = -1) {
  throw Error(ErrorKind::BadInput, message, path, frame);
}

const char* kindName(const LabelFrame& frame) { return frame.indexed ? "palette" : "grey"; }

void checkSameKind(const std::vector<LabelFrame>& frames, const std::vector<const SequenceFile*>& files) {
  for (std::size_t k = 1; k < frames.size(); ++k)
    if (frames[k].indexed != frames.front().indexed)
      badInput(detail::describeFile(files[k]->path, files[k]->frame) + ": a " + kindName(frames[k]) +
                   " label map in a sequence of " + kindName(frames.front()) + " ones (the first frame is " +
                   files.front()->path + ")",
               files[k]->path, files[k]->frame);
}

// The ids shown on at least one frame, ascending.
std::vector<int> presentIds(const std::vector<LabelFrame>& frames) {
  std::vector<int> ids;
  for (const LabelFrame& frame : frames)
    for (const LabelObject& object : frame.objects) ids.push_back(object.id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

LabelObject* findObject(LabelFrame& frame, int id) {
  auto it = std::lower_bound(frame.objects.begin(), frame.objects.end(), id,
                             [](const LabelObject& object, int value) { return object.id < value; });
  return it != frame.objects.end() && it->id == id ? &*it : nullptr;
}

// The layer of `id` over the frames of `held`, its masks taken from `frames` (consumed
// for that id). `shape` gives the size, the plate and the numbering.
LabelLayer buildLayer(int id, std::vector<LabelFrame>& frames, const detail::HeldFrames& held, const MaskSequence& shape,
                      const Progress& progress) {
  LabelLayer layer;
  layer.id = id;
  MaskSequence& seq = layer.masks;
  seq.width = shape.width;
  seq.height = shape.height;
  seq.source_first_frame = shape.source_first_frame;
  seq.first_frame = held.first;
  seq.plate = shape.plate;
  detail::FrameRun run;
  run.first = held.first;
  run.paths = held.paths;
  std::vector<int> on, off;
  bool shown = false;
  for (std::size_t i = 0; i < held.shown.size(); ++i) {
    if (i > 0 && held.shown[i] == held.shown[i - 1]) {
      run.raw.push_back(run.raw.back());
    } else if (LabelObject* object = findObject(frames[held.shown[i]], id)) {
      if (!layer.colour) layer.colour = object->colour;
      run.raw.push_back(std::move(object->mask));
      shown = true;
    } else {
      run.raw.push_back(BitMask(seq.width, seq.height));
      shown = false;
    }
    (shown ? on : off).push_back(held.first + static_cast<int>(i));
  }
  seq.report.push_back({Severity::Info, "object " + std::to_string(id) + " on " + detail::plural(on) +
                                            detail::formatFrames(on) +
                                            (off.empty() ? "" : "; absent on " + detail::plural(off) + detail::formatFrames(off)),
                        {}, on});
  detail::cleanFrames(run, seq, progress);
  return layer;
}

}  // namespace

bool isLabelMapSequence(const std::string& input) {
  const SequenceListing listing = listSequence(input);
  const SequenceFile& first = listing.files.front();
  return detail::isPalettePng(first.path, first.frame);
}

LabelSequence loadLabelSequence(const std::string& input, const SequenceParams& params, std::optional<int> only_object,
                                const Progress& progress) {
  detail::checkParams(params);
  const detail::DetailedListing listing = detail::listSequenceDetailed(input);
  const detail::FrameSelection sel = detail::selectFrames(listing, params, input);
  std::vector<LabelFrame> frames = detail::decodeInOrder<LabelFrame>(
      sel.files, progress.sub("decode", 0.0, 0.6), [&params](const SequenceFile& file) {
        return detail::decodeLabelFrame(file.path, file.frame, params.max_frame_pixels, file.page);
      });
  checkSameKind(frames, sel.files);

  LabelSequence labels;
  const std::vector<int> ids = presentIds(frames);
  const std::string where = listing.pub.pattern + ", frames " + std::to_string(sel.first) + " to " + std::to_string(sel.last);
  if (ids.empty()) badInput("no object in the label maps " + where + ": every pixel is 0, the background", input);
  std::vector<int> chosen = ids;
  if (only_object) {
    if (!std::binary_search(ids.begin(), ids.end(), *only_object))
      badInput("object " + std::to_string(*only_object) + " is not in the label maps " + where +
                   (*only_object == 0 ? " (0 is the background)" : "") + "; the ids there: " + detail::formatFrames(ids),
               input);
    chosen = {*only_object};
  }
  labels.report.push_back({Severity::Info,
                           "label maps: ids from " + std::string(frames.front().indexed ? "palette indices" : "grey values") +
                               " (0 is the background); " + std::to_string(ids.size()) +
                               (ids.size() == 1 ? " object: " : " objects: ") + detail::formatFrames(ids) +
                               (only_object ? ", loading only " + std::to_string(*only_object) : ""),
                           {}, {}});
  const detail::HeldFrames held = detail::holdGaps(listing, sel, labels.report);

  MaskSequence shape;
  shape.width = frames.front().width;
  shape.height = frames.front().height;
  shape.source_first_frame = listing.pub.source_first_frame;
  shape.plate = FrameRange{sel.first, sel.last};
  labels.layers.resize(chosen.size());
  const Progress clean = progress.sub("clean", 0.6, 1.0);
  Progress quiet = clean;  // the layers report through `counted`, their callbacks not being thread-safe
  quiet.callback = nullptr;
  detail::CountedProgress counted(clean, static_cast<int>(chosen.size()));
  detail::parallelFor(static_cast<int>(chosen.size()), [&](int k) {
    const std::size_t i = static_cast<std::size_t>(k);
    labels.layers[i] = buildLayer(chosen[i], frames, held, shape, quiet);
    counted.itemDone();
  });
  return labels;
}

}  // namespace tutrace
