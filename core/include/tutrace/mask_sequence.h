// Mask sequence loading: decoding, binarization, validation and cleaning of the files
// a sequence listing names (sequence_listing.h; every frame number here is in its
// frame numbering). Output: one 1-bit-per-pixel mask per frame (raw and cleaned) plus
// a validation report.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tutrace/bitmask.h"
#include "tutrace/error.h"
#include "tutrace/progress.h"
#include "tutrace/sequence_listing.h"

namespace tutrace {

enum class ChannelMode {
  Auto,   // alpha if any frame has a non-opaque alpha channel, else Any
  Alpha,  // alpha >= threshold
  Luma,   // Rec.709 luma of RGB >= threshold
  Any,    // max(R, G, B) >= threshold (dark-red palette masks count as foreground)
};
enum class GapPolicy { Stop, Hold };    // a missing file number mid-sequence
enum class EmptyPolicy { Stop, Hold };  // an all-background frame mid-shot

struct FrameRange {
  int first = 0;  // inclusive, in the frame numbering of sequence_listing.h
  int last = 0;   // inclusive
  bool operator==(const FrameRange&) const = default;
};

struct SequenceParams {
  ChannelMode channel = ChannelMode::Auto;
  // An OpenEXR channel (A, matte.R) or layer (matte: its A, else Y, else R) to read
  // instead of `channel`; other formats refuse it.
  std::string channel_name;
  double threshold = 0.5;  // in [0, 1] of the channel's full scale (8 or 16 bit)
  GapPolicy on_gap = GapPolicy::Stop;
  EmptyPolicy on_empty = EmptyPolicy::Stop;
  std::optional<FrameRange> frames;                    // restrict to these frames
  std::int64_t max_frame_pixels = 16384LL * 16384LL;   // larger frames are refused
  bool operator==(const SequenceParams&) const = default;
};

struct MaskSequence {
  int width = 0;
  int height = 0;
  long long source_first_frame = 0;  // see the frame numbering of sequence_listing.h
  int first_frame = 0;               // frame number of raw[0] / cleaned[0] (after trimming)
  std::vector<std::string> paths;    // file shown for each frame (a held frame repeats its source)
  std::vector<BitMask> raw;          // binarized input, one per frame
  std::vector<BitMask> cleaned;      // one 8-connected component, holes filled
  ChannelMode channel_used = ChannelMode::Any;  // the decision made for the whole sequence
  std::vector<Diagnostic> report;    // warnings and notes (errors are thrown)
  // What making `cleaned` changed (components left out, holes filled): news only for a
  // single shape (--shapes largest); a shape set keeps every part.
  std::vector<Diagnostic> cleaning_report;
  // Every frame of the selected files, the trimmed empty head and tail included (unset:
  // first_frame..lastFrame()).
  std::optional<FrameRange> plate;
  // The input's own frame rate (a video's); numerator 0 when it has none.
  long long rate_numerator = 0;
  long long rate_denominator = 1;

  int frameCount() const { return static_cast<int>(cleaned.size()); }
  int lastFrame() const { return first_frame + frameCount() - 1; }
  FrameRange plateRange() const { return plate.value_or(FrameRange{first_frame, lastFrame()}); }
};

// Loads, binarizes, validates and cleans a sequence. Errors (Error(BadInput),
// message naming the file and frame): unreadable/corrupt file, no images, a frame of
// another size, a gap (unless on_gap == Hold), an empty frame mid-shot (unless
// on_empty == Hold), every frame empty, a frame over max_frame_pixels.
// Warnings in `report`: trimmed empty head/tail frames, several components (kept one),
// holes filled, a flip of the chosen component.
MaskSequence loadMaskSequence(const std::string& input, const SequenceParams& params,
                              const Progress& progress = {});

// A sequence from masks already in memory (frame k is masks[k], source_first_frame 0),
// trimmed, held and cleaned as loadMaskSequence does with the on_empty and
// max_frame_pixels of `params`; `name` stands for the files in messages ("NAME[k]").
// Errors as loading: no frame, frames of different sizes, every frame empty.
MaskSequence maskSequenceFromMasks(std::vector<BitMask> masks, const std::string& name, const SequenceParams& params,
                                   const Progress& progress = {});

const char* channelModeName(ChannelMode mode);

// Width and height of the first frame of INPUT, read from its header only (e.g. to
// pick size-dependent defaults before loading). Throws Error(BadInput) like loading.
struct FrameSize {
  int width = 0;
  int height = 0;
};
FrameSize probeFrameSize(const std::string& input);

}  // namespace tutrace
