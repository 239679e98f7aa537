// The traced boundary of every frame (the crack midpoints of its mask), together with
// a spatial index over each that vertex re-placement and temporal pruning query for
// point-to-boundary distances. Building the indexes costs about as much as both
// stages' own work, so it is done once per set of contours, in parallel over frames,
// and shared: the pipeline keeps it with its cached contours, so re-running the
// pruning stages (the editor's sliders) reuses it. The index type is private to core.
#pragma once

#include <memory>
#include <vector>

#include "tutrace/geometry.h"

namespace tutrace {

class FrameBoundaries {
 public:
  // `parallel`: index the frames on every core, or on the calling thread only (when
  // another stage runs on the other cores meanwhile).
  explicit FrameBoundaries(std::vector<Polygon> boundaries, bool parallel = true);
  ~FrameBoundaries();
  // The indexes point into the polygons: neither copied nor moved.
  FrameBoundaries(const FrameBoundaries&) = delete;
  FrameBoundaries& operator=(const FrameBoundaries&) = delete;

  int frameCount() const { return static_cast<int>(polygons_.size()); }
  const Polygon& operator[](int f) const { return polygons_[static_cast<std::size_t>(f)]; }

  struct Index;  // defined in core/src/segment_grid.h
  const Index& index() const { return *index_; }

 private:
  std::vector<Polygon> polygons_;
  std::unique_ptr<const Index> index_;
};

}  // namespace tutrace
