// Mask sequence loading, in phases that loadMaskSequence runs one after the other:
// select the frames -> decode them (on the worker pool) and check their sizes ->
// binarize (one channel decision for the whole sequence) -> hold gaps -> trim and
// hold empty frames -> clean. Each phase appends its warnings to the report, so
// their order is the phases' order.
//
// Decisions (see also mask_sequence.h):
// - --frames A:B must lie inside the listing's frames; gaps only matter inside it.
//   With GapPolicy::Hold, missing frames at the very start of the range (no previous
//   frame to hold) are trimmed with a warning.
// - A frame held for a gap or for emptiness repeats the previous frame's raw mask and
//   path.
// - Of several bad frames, the error names the lowest one, whichever thread decoded it.
#include "tutrace/mask_sequence.h"

#include <algorithm>
#include <utility>

#include "input/image_bytes.h"
#include "input/mask_decode.h"
#include "input/sequence_listing_detail.h"
#include "input/sequence_loading.h"
#include "input/video_decode.h"

namespace tutrace {
namespace {

using detail::DetailedListing;
using detail::FrameRun;
using detail::FrameSelection;
using detail::formatFrames;
using detail::plural;

[[noreturn]] void badInput(const std::string& message, const std::string& path = {}, int frame = -1) {
  throw Error(ErrorKind::BadInput, message, path, frame);
}

void warn(MaskSequence& seq, const std::string& message, std::vector<int> frames, std::string path = {}) {
  detail::warn(seq.report, message, std::move(frames), std::move(path));
}

// Every frame of `held` with the mask of the file it shows, from `masks` (consumed, one
// per selected file).
FrameRun heldMasks(detail::HeldFrames& held, std::vector<BitMask>& masks) {
  FrameRun run;
  run.first = held.first;
  run.paths = std::move(held.paths);
  for (std::size_t i = 0; i < held.shown.size(); ++i)
    run.raw.push_back(i > 0 && held.shown[i] == held.shown[i - 1] ? run.raw.back() : std::move(masks[held.shown[i]]));
  return run;
}

// How frames are binarized, as messages print it.
struct BinarizationRule {
  std::string test;       // e.g. "max(R,G,B)"
  std::string threshold;  // e.g. "0.5"
};

// Decides the channel for the whole sequence (Auto: alpha when any frame has a
// non-opaque alpha) and turns `decoded` (consumed) into one mask per frame. Sets
// seq.channel_used; reports the decision, and a warning when channel alpha is asked of
// images without one.
std::vector<BitMask> binarize(std::vector<detail::DecodedFrame>& decoded, const std::vector<const SequenceFile*>& files,
                              const SequenceParams& params, MaskSequence& seq, BinarizationRule& rule) {
  const std::size_t n = decoded.size();
  ChannelMode used = params.channel;
  std::string auto_reason;
  if (used == ChannelMode::Auto) {
    used = ChannelMode::Any;
    auto_reason = " (auto: no frame has a non-opaque alpha channel)";
    for (std::size_t k = 0; k < n; ++k)
      if (decoded[k].alpha_non_opaque) {
        used = ChannelMode::Alpha;
        auto_reason = " (auto: " + detail::describeFile(files[k]->path, files[k]->frame) + " has a non-opaque alpha channel)";
        break;
      }
  }
  // A decoder that chose the channel itself (OpenEXR's matte channel, a video's alpha
  // or luma) has put the mask in `color`.
  const std::string& decoder_test = decoded.front().test;
  if (!decoder_test.empty()) auto_reason = "";
  seq.channel_used = used;
  rule.threshold = std::to_string(params.threshold);
  rule.threshold.erase(rule.threshold.find_last_not_of('0') + 1);
  if (rule.threshold.back() == '.') rule.threshold += '0';
  rule.test = used == ChannelMode::Alpha ? "alpha" : used == ChannelMode::Luma ? "Rec.709 luma" : "max(R,G,B)";
  const std::string channel = params.channel_name.empty() ? channelModeName(used) : params.channel_name;
  if (!decoder_test.empty()) rule.test = decoder_test;
  seq.report.push_back({Severity::Info, "binarization: channel " + channel + " (" + rule.test + " >= " + rule.threshold +
                                            ")" + auto_reason, {}, {}});
  std::vector<BitMask> masks(n);
  std::vector<int> no_alpha;
  for (std::size_t k = 0; k < n; ++k) {
    detail::DecodedFrame& d = decoded[k];
    if (used == ChannelMode::Alpha && !d.has_alpha) no_alpha.push_back(files[k]->frame);
    if (params.channel == ChannelMode::Auto && used == ChannelMode::Alpha) {
      if (d.has_alpha) {
        masks[k] = std::move(d.alpha);
      } else {
        masks[k] = BitMask(d.width, d.height);  // no alpha channel: fully opaque
        for (int y = 0; y < d.height; ++y) masks[k].setSpan(y, 0, d.width);
      }
    } else {
      masks[k] = std::move(d.color);
    }
    d = {};
  }
  if (!no_alpha.empty())
    warn(seq, "channel alpha on images without an alpha channel: everything is opaque, so all foreground on " +
                  plural(no_alpha) + formatFrames(no_alpha), no_alpha);
  return masks;
}

// Trims empty frames at the head and tail of `run` and holds (on_empty Hold) or refuses
// empty ones in mid-shot; warns about full frames, which are legal but usually a wrong
// threshold or channel. Throws Error(BadInput) naming `pattern` (the listing, shown)
// and the range up to `last` when every frame is empty. Sets seq.first_frame.
void trimEmptyFrames(FrameRun& run, const std::string& pattern, int last, const SequenceParams& params,
                     const BinarizationRule& rule, const std::string& input, MaskSequence& seq) {
  std::vector<BitMask>& raw = run.raw;
  std::vector<std::string>& paths = run.paths;
  const int start = run.first;
  std::vector<char> empty(raw.size());
  std::vector<int> full;
  const std::size_t frame_pixels = static_cast<std::size_t>(seq.width) * static_cast<std::size_t>(seq.height);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::size_t set = raw[i].countSet();
    empty[i] = set == 0;
    if (set == frame_pixels) full.push_back(start + static_cast<int>(i));
  }
  if (!full.empty())
    warn(seq, "every pixel is foreground on " + plural(full) + formatFrames(full) +
                  ": the shape there is the frame border (check --channel and --threshold)", full);
  auto first_ne = std::find(empty.begin(), empty.end(), 0);
  if (first_ne == empty.end())
    badInput("every frame is empty (no pixel passes " + rule.test + " >= " + rule.threshold + ") in " + pattern +
                 ", frames " + std::to_string(start) + " to " + std::to_string(last),
             input);
  const std::size_t lo = static_cast<std::size_t>(first_ne - empty.begin());
  std::size_t hi = raw.size() - 1;
  while (empty[hi]) --hi;
  std::vector<int> head, tail, empty_held;
  for (std::size_t i = 0; i < lo; ++i) head.push_back(start + static_cast<int>(i));
  for (std::size_t i = hi + 1; i < raw.size(); ++i) tail.push_back(start + static_cast<int>(i));
  if (!head.empty())
    warn(seq, "empty " + plural(head) + formatFrames(head) + " at the head trimmed: the shape starts at frame " +
                  std::to_string(start + static_cast<int>(lo)), head, paths.front());
  if (!tail.empty())
    warn(seq, "empty " + plural(tail) + formatFrames(tail) + " at the tail trimmed: the shape ends at frame " +
                  std::to_string(start + static_cast<int>(hi)), tail, paths.back());
  for (std::size_t i = lo; i <= hi; ++i) {
    if (!empty[i]) continue;
    const int frame = start + static_cast<int>(i);
    if (params.on_empty == EmptyPolicy::Stop)
      badInput(detail::describeFile(paths[i], frame) + ": empty frame (no pixel passes " + rule.test + " >= " +
                   rule.threshold + ") in mid-shot, between non-empty frames " +
                   std::to_string(start + static_cast<int>(lo)) + " and " + std::to_string(start + static_cast<int>(hi)) +
                   "; the empty policy 'hold' would repeat the previous frame",
               paths[i], frame);
    raw[i] = raw[i - 1];
    paths[i] = paths[i - 1];
    empty_held.push_back(frame);
  }
  if (!empty_held.empty())
    warn(seq, "empty " + plural(empty_held) + formatFrames(empty_held) + " in mid-shot: held the previous frame",
         empty_held);
  raw.erase(raw.begin() + static_cast<std::ptrdiff_t>(hi) + 1, raw.end());
  raw.erase(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(lo));
  paths.erase(paths.begin() + static_cast<std::ptrdiff_t>(hi) + 1, paths.end());
  paths.erase(paths.begin(), paths.begin() + static_cast<std::ptrdiff_t>(lo));
  run.first = start + static_cast<int>(lo);
  seq.first_frame = run.first;
}

// The selected files decoded in frame order: a video's frames in one pass through the
// file, other files on the worker pool.
std::vector<detail::DecodedFrame> decodeSelection(const DetailedListing& listing, const FrameSelection& sel,
                                                  const SequenceParams& params, const Progress& progress) {
  detail::DecodeOptions options;
  options.mode = params.channel;
  options.channel_name = params.channel_name;
  options.threshold = params.threshold;
  options.max_pixels = params.max_frame_pixels;
  if (listing.pub.video) {
    const detail::ImageFile file(sel.files.front()->path, sel.first);
    return detail::decodeVideo(file.source(), options, sel.files.front()->page, sel.files.back()->page, progress);
  }
  return detail::decodeInOrder<detail::DecodedFrame>(sel.files, progress, [&options](const SequenceFile& file) {
    detail::DecodeOptions page = options;
    page.page = std::max(file.page, 0);
    return detail::decodeFrame(file.path, file.frame, page);
  });
}

}  // namespace

const char* channelModeName(ChannelMode mode) {
  switch (mode) {
    case ChannelMode::Auto: return "auto";
    case ChannelMode::Alpha: return "alpha";
    case ChannelMode::Luma: return "luma";
    case ChannelMode::Any: return "any";
  }
  return "unknown";
}

MaskSequence loadMaskSequence(const std::string& input, const SequenceParams& params, const Progress& progress) {
  detail::checkParams(params);
  const DetailedListing listing = detail::listSequenceDetailed(input);
  const FrameSelection sel = detail::selectFrames(listing, params, input);
  std::vector<detail::DecodedFrame> decoded = decodeSelection(listing, sel, params, progress.sub("decode", 0.0, 0.8));

  MaskSequence seq;
  seq.width = decoded.front().width;
  seq.height = decoded.front().height;
  seq.source_first_frame = listing.pub.source_first_frame;
  seq.rate_numerator = listing.pub.rate_numerator;
  seq.rate_denominator = listing.pub.rate_denominator;
  BinarizationRule rule;
  std::vector<BitMask> masks = binarize(decoded, sel.files, params, seq, rule);
  detail::HeldFrames held = detail::holdGaps(listing, sel, seq.report);
  FrameRun run = heldMasks(held, masks);
  seq.plate = FrameRange{sel.first, sel.last};
  trimEmptyFrames(run, listing.pub.pattern, sel.last, params, rule, input, seq);
  detail::cleanFrames(run, seq, progress.sub("clean", 0.8, 1.0));
  return seq;
}

MaskSequence maskSequenceFromMasks(std::vector<BitMask> masks, const std::string& name, const SequenceParams& params,
                                   const Progress& progress) {
  detail::checkParams(params);
  if (masks.empty()) throw Error(ErrorKind::BadInput, name + " holds no frame", name);
  if (static_cast<long long>(masks.size()) > kMaxSequenceFrames)
    throw Error(ErrorKind::BadInput, name + " spans " + std::to_string(masks.size()) + " frames, more than " +
                                         std::to_string(kMaxSequenceFrames), name);
  MaskSequence seq;
  seq.width = masks.front().width();
  seq.height = masks.front().height();
  seq.channel_used = ChannelMode::Any;
  FrameRun run;
  for (std::size_t k = 0; k < masks.size(); ++k) {
    const std::string frame_name = name + "[" + std::to_string(k) + "]";
    if (masks[k].width() != seq.width || masks[k].height() != seq.height)
      badInput(detail::describeFile(frame_name, static_cast<int>(k)) + ": frame size differs from the first frame: expected " +
                   std::to_string(seq.width) + "x" + std::to_string(seq.height) + ", found " +
                   std::to_string(masks[k].width()) + "x" + std::to_string(masks[k].height()),
               name, static_cast<int>(k));
    run.paths.push_back(frame_name);
  }
  if (seq.width <= 0 || seq.height <= 0) badInput(name + " has frames of no pixels", name);
  if (static_cast<std::int64_t>(seq.width) * seq.height > params.max_frame_pixels)
    badInput(name + ": frames of " + std::to_string(seq.width) + "x" + std::to_string(seq.height) +
                 " pixels, more than the largest accepted (" + std::to_string(params.max_frame_pixels) + ")",
             name);
  run.raw = std::move(masks);
  const int last = static_cast<int>(run.raw.size()) - 1;
  seq.plate = FrameRange{0, last};
  trimEmptyFrames(run, name, last, params, BinarizationRule{"value", "1"}, name, seq);
  detail::cleanFrames(run, seq, progress);
  return seq;
}

FrameSize probeFrameSize(const std::string& input) {
  const SequenceListing listing = listSequence(input);
  const SequenceFile& first = listing.files.front();
  if (listing.video) {
    const detail::ImageFile file(first.path, first.frame);
    const detail::VideoInfo info = detail::probeVideo(file.source(), kMaxSequenceFrames);
    return {info.width, info.height};
  }
  return detail::readFrameSize(first.path, first.frame, std::max(first.page, 0));
}

}  // namespace tutrace
