// Following a matte's components and holes from frame to frame (component_tracks.h).
// Each frame is labelled once; overlaps are counted in one pass over the pixels of the
// frame and the one before, so the cost is linear in pixels whatever the piece count.
#include "tutrace/component_tracks.h"

#include <bit>
#include <limits>
#include <map>
#include <utility>

#include "tutrace/mask_cleaning.h"

namespace tutrace {

namespace {

// Each row's columns [first, end) from its first foreground pixel to past its last
// (first == end on an empty row): every label of the frame's fills and holes is in
// them (a hole has foreground on both sides in its row, or it would reach the border).
using RowSpans = std::vector<std::pair<int, int>>;

RowSpans foregroundSpans(const BitMask& mask) {
  RowSpans spans(static_cast<std::size_t>(mask.height()), {0, 0});
  const int words = mask.wordsPerRow();
  for (int y = 0; y < mask.height(); ++y) {
    const std::uint64_t* row = mask.row(y);
    int lo = 0, hi = words - 1;
    while (lo < words && row[lo] == 0) ++lo;
    if (lo == words) continue;
    while (row[hi] == 0) --hi;
    spans[static_cast<std::size_t>(y)] = {64 * lo + std::countr_zero(row[lo]), 64 * hi + 64 - std::countl_zero(row[hi])};
  }
  return spans;
}

// One frame's kept pieces of one kind (fills or holes) and the tracks they belong to.
struct Pieces {
  std::vector<int> label;        // [pixel] piece id or -1
  std::vector<long long> area;   // [piece]
  std::vector<int> track;        // [piece] its track, -1 when under the minimum area
  RowSpans rows;                 // [row] where its labels may be
};

// Shared pixels of each (current piece, previous track) pair.
using Overlaps = std::map<std::pair<int, int>, long long>;

Overlaps countOverlaps(const Pieces& current, const Pieces& previous) {
  Overlaps shared;
  if (previous.label.size() != current.label.size() || previous.rows.size() != current.rows.size() ||
      current.rows.empty())
    return shared;
  const std::size_t width = current.label.size() / current.rows.size();
  // Neighbouring pixels mostly share their pair: its count is looked up once per run.
  long long* count = nullptr;
  std::pair<int, int> counted{-1, -1};
  for (std::size_t y = 0; y < current.rows.size(); ++y) {
    const int first = std::max(current.rows[y].first, previous.rows[y].first);
    const int end = std::min(current.rows[y].second, previous.rows[y].second);
    for (int x = first; x < end; ++x) {
      const std::size_t p = y * width + static_cast<std::size_t>(x);
      const int c = current.label[p], q = previous.label[p];
      if (c < 0 || q < 0) continue;
      const int t = previous.track[static_cast<std::size_t>(q)];
      if (t < 0) continue;
      if (counted.first != c || counted.second != t) {
        counted = {c, t};
        count = &shared[counted];
      }
      ++*count;
    }
  }
  return shared;
}

// Each kept piece's continued track, or -1; `allowed(c, t)` filters the pairs.
template <typename Allowed>
std::vector<int> mutualBest(const Overlaps& shared, const Pieces& current, Allowed allowed) {
  std::map<int, std::pair<int, long long>> best_track;  // piece -> (track, shared)
  std::map<int, std::pair<int, long long>> best_piece;  // track -> (piece, shared)
  for (const auto& [pair, count] : shared) {
    const auto [c, t] = pair;
    if (current.track[static_cast<std::size_t>(c)] == -2 || !allowed(c, t)) continue;
    auto bt = best_track.find(c);
    // Ties between tracks: the older one (lower id) continues; pairs come in (c, t) order.
    if (bt == best_track.end() || count > bt->second.second) best_track[c] = {t, count};
    auto bp = best_piece.find(t);
    const auto larger = [&](int a, int b) { return current.area[static_cast<std::size_t>(a)] > current.area[static_cast<std::size_t>(b)]; };
    if (bp == best_piece.end() || count > bp->second.second || (count == bp->second.second && larger(c, bp->second.first)))
      best_piece[t] = {c, count};
  }
  std::vector<int> continued(current.area.size(), -1);
  for (const auto& [c, best] : best_track)
    if (best_piece.at(best.first).first == c) continued[static_cast<std::size_t>(c)] = best.first;
  return continued;
}

// Ors `part` into `mask` with the part's pixel (0, 0) at (x0, y0), a word at a time.
void paste(const BitMask& part, int x0, int y0, BitMask& mask) {
  const int shift = x0 & 63, first = x0 >> 6, words = mask.wordsPerRow();
  for (int y = 0; y < part.height(); ++y) {
    const std::uint64_t* from = part.row(y);
    std::uint64_t* to = mask.row(y0 + y);
    for (int k = 0; k < part.wordsPerRow(); ++k) {
      if (from[k] == 0) continue;
      to[first + k] |= from[k] << shift;
      if (shift != 0 && first + k + 1 < words) to[first + k + 1] |= from[k] >> (64 - shift);
    }
  }
}

// The kept pieces' masks from a label image, in one pass over its runs. Each piece's
// holes are filled within its bounding box: background there reaching the box's edge
// reaches the frame's, as everything outside the box is background.
std::vector<BitMask> pieceMasks(const Pieces& pieces, int width, int height) {
  const std::vector<int>& label = pieces.label;
  const std::vector<int>& track = pieces.track;
  struct Span {
    int y, x0, x1;
  };
  struct Extent {
    int x0 = std::numeric_limits<int>::max(), x1 = 0, y0 = std::numeric_limits<int>::max(), y1 = 0;
    std::vector<Span> spans;
  };
  std::vector<Extent> extents(track.size());
  for (int y = 0; y < height; ++y) {
    const int* row = label.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    const int last = pieces.rows[static_cast<std::size_t>(y)].second;
    for (int x = pieces.rows[static_cast<std::size_t>(y)].first; x < last;) {
      const int id = row[x];
      int end = x + 1;
      while (end < last && row[end] == id) ++end;
      if (id >= 0 && track[static_cast<std::size_t>(id)] >= 0) {
        Extent& e = extents[static_cast<std::size_t>(id)];
        e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, end), e.y0 = std::min(e.y0, y), e.y1 = y + 1;
        e.spans.push_back({y, x, end});
      }
      x = end;
    }
  }
  std::vector<BitMask> masks(track.size());
  for (std::size_t i = 0; i < track.size(); ++i) {
    if (track[i] < 0) continue;
    masks[i] = BitMask(width, height);
    const Extent& e = extents[i];
    if (e.spans.empty()) continue;
    BitMask box(e.x1 - e.x0, e.y1 - e.y0);
    for (const Span& s : e.spans) box.setSpan(s.y - e.y0, s.x0 - e.x0, s.x1 - e.x0);
    paste(fillHoles(box), e.x0, e.y0, masks[i]);
  }
  return masks;
}

class Tracker {
 public:
  Tracker(int first_frame, double min_area) : first_frame_(first_frame), min_area_(min_area) {}

  void addFrame(const BitMask& mask, bool last) {
    const int frame = first_frame_ + frames_seen_++;
    const std::size_t first_new = result_.tracks.size();
    ComponentLabels components = labelComponents8(mask);
    HoleLabels holes = labelHoles4(mask, components);
    const RowSpans rows = foregroundSpans(mask);
    Pieces fills{std::move(components.label), std::move(components.area), {}, rows};
    Pieces gaps{std::move(holes.label), std::move(holes.area), {}, rows};
    keepLarge(fills);
    keepLarge(gaps);
    for (std::size_t h = 0; h < gaps.area.size(); ++h)  // a hole of a dropped component goes with it
      if (gaps.track[h] == -1 && fills.track[static_cast<std::size_t>(holes.enclosing[h])] == -2) gaps.track[h] = -2;

    const Overlaps fill_shared = countOverlaps(fills, previous_fills_);
    assign(fills, mutualBest(fill_shared, fills, [](int, int) { return true; }), fill_shared, frame, ShapeRole::Fill,
           [](std::size_t) { return -1; });
    const auto parent_of = [&](std::size_t h) { return fills.track[static_cast<std::size_t>(holes.enclosing[h])]; };
    const Overlaps hole_shared = countOverlaps(gaps, previous_holes_);
    assign(gaps,
           mutualBest(hole_shared, gaps,
                      [&](int c, int t) { return result_.tracks[static_cast<std::size_t>(t)].parent == parent_of(static_cast<std::size_t>(c)); }),
           hole_shared, frame, ShapeRole::Hole, parent_of);

    appendMasks(fills, mask.width(), mask.height());
    appendMasks(gaps, mask.width(), mask.height());
    endUnseen(fill_shared, fills, frame, ShapeRole::Fill);
    endUnseen(hole_shared, gaps, frame, ShapeRole::Hole);
    renewAlive(frame, first_new);
    if (last)
      for (int t : alive_) result_.tracks[static_cast<std::size_t>(t)].end = TrackCause::ShotEdge;
    previous_fills_ = std::move(fills);
    previous_holes_ = std::move(gaps);
  }

  ComponentTracking take() { return std::move(result_); }

 private:
  // Marks pieces under the minimum area -2 (dropped), the others -1 (no track yet).
  void keepLarge(Pieces& pieces) {
    pieces.track.assign(pieces.area.size(), -1);
    for (std::size_t i = 0; i < pieces.area.size(); ++i) {
      if (static_cast<double>(pieces.area[i]) >= min_area_) continue;
      pieces.track[i] = -2;
      result_.dropped_pixels += pieces.area[i];
      result_.largest_dropped = std::max(result_.largest_dropped, pieces.area[i]);
    }
  }

  template <typename ParentOf>
  void assign(Pieces& pieces, const std::vector<int>& continued, const Overlaps& shared, int frame, ShapeRole role,
              ParentOf parent_of) {
    for (std::size_t i = 0; i < pieces.area.size(); ++i) {
      if (pieces.track[i] == -2) {
        ++(role == ShapeRole::Fill ? result_.dropped_components : result_.dropped_holes);
        continue;
      }
      if (continued[i] >= 0) {
        pieces.track[i] = continued[i];
        continue;
      }
      ComponentTrack track;
      track.role = role;
      track.parent = parent_of(i);
      track.first_frame = frame;
      if (frame > first_frame_) {
        track.start = TrackCause::Appears;
        for (const auto& [pair, count] : shared)
          if (pair.first == static_cast<int>(i)) {
            track.start = TrackCause::Split;
            track.start_other = pair.second;
            break;
          }
        if (track.start == TrackCause::Appears && role == ShapeRole::Hole &&
            result_.tracks[static_cast<std::size_t>(track.parent)].first_frame == frame)
          track.start = TrackCause::Parent;
      }
      pieces.track[i] = static_cast<int>(result_.tracks.size());
      result_.tracks.push_back(std::move(track));
    }
  }

  void appendMasks(const Pieces& pieces, int width, int height) {
    std::vector<BitMask> masks = pieceMasks(pieces, width, height);
    for (std::size_t i = 0; i < pieces.area.size(); ++i) {
      const int t = pieces.track[i];
      if (t < 0) continue;
      ComponentTrack& track = result_.tracks[static_cast<std::size_t>(t)];
      track.masks.push_back(std::move(masks[i]));
      track.area.push_back(pieces.area[i]);
    }
  }

  // Tracks of `role` alive on the frame before and not on `frame` end there.
  void endUnseen(const Overlaps& shared, const Pieces& pieces, int frame, ShapeRole role) {
    for (int t : alive_) {
      ComponentTrack& track = result_.tracks[static_cast<std::size_t>(t)];
      if (track.role != role || track.lastFrame() >= frame) continue;
      track.end = TrackCause::Appears;
      for (const auto& [pair, count] : shared)
        if (pair.second == t) {
          track.end = TrackCause::Merge;
          track.end_other = pieces.track[static_cast<std::size_t>(pair.first)];
          break;
        }
      if (track.end == TrackCause::Appears && role == ShapeRole::Hole &&
          result_.tracks[static_cast<std::size_t>(track.parent)].lastFrame() < frame)
        track.end = TrackCause::Parent;
    }
  }

  // The tracks living on `frame`: those alive before that continued, and the new ones.
  void renewAlive(int frame, std::size_t first_new) {
    std::vector<int> still;
    for (int t : alive_)
      if (result_.tracks[static_cast<std::size_t>(t)].lastFrame() >= frame) still.push_back(t);
    for (std::size_t t = first_new; t < result_.tracks.size(); ++t) still.push_back(static_cast<int>(t));
    alive_ = std::move(still);
  }

  const int first_frame_;
  const double min_area_;
  int frames_seen_ = 0;
  ComponentTracking result_;
  std::vector<int> alive_;
  Pieces previous_fills_, previous_holes_;
};

}  // namespace

const char* trackStartName(TrackCause cause) {
  switch (cause) {
    case TrackCause::ShotEdge: return "there from the first frame";
    case TrackCause::Appears: return "appears";
    case TrackCause::Split: return "splits from";
    case TrackCause::Merge: return "merges";
    case TrackCause::Parent: return "starts with its fill";
  }
  return "";
}

const char* trackEndName(TrackCause cause) {
  switch (cause) {
    case TrackCause::ShotEdge: return "there to the last frame";
    case TrackCause::Appears: return "vanishes";
    case TrackCause::Split: return "splits";
    case TrackCause::Merge: return "merges into";
    case TrackCause::Parent: return "ends with its fill";
  }
  return "";
}

ComponentTracking trackComponents(const std::vector<BitMask>& masks, int first_frame, double min_area,
                                  const Progress& progress) {
  Tracker tracker(first_frame, min_area);
  for (std::size_t i = 0; i < masks.size(); ++i) {
    if (progress.cancelled()) throw Cancelled{};
    tracker.addFrame(masks[i], i + 1 == masks.size());
    progress.report(static_cast<double>(i + 1) / static_cast<double>(masks.size()));
  }
  return tracker.take();
}

}  // namespace tutrace
