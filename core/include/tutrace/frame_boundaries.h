// The traced boundary of every frame (the crack midpoints of its mask), together with
// a spatial index over each that vertex re-placement and temporal pruning query for
// point-to-boundary distances. Building the indexes costs about as much as both
// stages' own work, so it is done once per set of contours, frames in parallel on the
// threads the caller gives it, and shared: the pipeline keeps it with its cached contours, so re-running the
// pruning stages (the editor's sliders) reuses it. The index type is private to core.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

class FrameBoundaries {
 public:
  // How the frames get indexed: for_each(count, index) must call index(f) once for
  // every f in [0, count), on any threads, and return once all have returned. The
  // default runs them in parallel on every core; the pipeline starts them in the
  // background while untangling (one thread) runs and helps finish them after.
  using ForEachFrame = std::function<void(int count, const std::function<void(int)>& index)>;
  explicit FrameBoundaries(std::vector<Polygon> boundaries, const ForEachFrame& for_each = {});
  // Polygons owned elsewhere, kept alive by `owner` (the pipeline's cached contours,
  // which hold the traced boundaries already: no copy of them).
  FrameBoundaries(std::shared_ptr<const void> owner, std::vector<const Polygon*> boundaries,
                  const ForEachFrame& for_each = {});
  ~FrameBoundaries();
  // The indexes point into the polygons: neither copied nor moved.
  FrameBoundaries(const FrameBoundaries&) = delete;
  FrameBoundaries& operator=(const FrameBoundaries&) = delete;

  int frameCount() const { return static_cast<int>(polygons_.size()); }
  const Polygon& operator[](int f) const { return *polygons_[static_cast<std::size_t>(f)]; }

  struct Index;  // defined in core/src/support/segment_grid.h
  const Index& index() const { return *index_; }

 private:
  // The first constructor's copies, owned through the second.
  FrameBoundaries(std::shared_ptr<const std::vector<Polygon>> copies, const ForEachFrame& for_each);

  std::shared_ptr<const void> owner_;  // keeps the polygons alive
  std::vector<const Polygon*> polygons_;
  std::unique_ptr<const Index> index_;
};

}  // namespace tutrace
