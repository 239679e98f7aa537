// Document parameters for the worker, and the undo stack.
#include "editor/document.h"

#include <algorithm>
#include <tuple>

namespace tutrace::app {

bool VertexIdSpace::operator==(const VertexIdSpace& o) const {
  return contour.d_max == o.contour.d_max && contour.err_max == o.contour.err_max &&
         std::tie(match.n_iter, match.similarity, match.trim_fraction, match.min_normal_dot, match.candidates) ==
             std::tie(o.match.n_iter, o.match.similarity, o.match.trim_fraction, o.match.min_normal_dot,
                      o.match.candidates) &&
         std::tie(untangle.method, untangle.split_penalty, untangle.skip_tolerance, untangle.max_skip,
                  untangle.retire_tolerance, untangle.path_cap, untangle.memory_budget_bytes) ==
             std::tie(o.untangle.method, o.untangle.split_penalty, o.untangle.skip_tolerance, o.untangle.max_skip,
                      o.untangle.retire_tolerance, o.untangle.path_cap, o.untangle.memory_budget_bytes);
}

VertexIdSpace idSpaceOf(const PipelineParams& params) { return {params.contour, params.match, params.untangle}; }

PipelineParams Document::pipelineParams(int first_frame) const {
  PipelineParams p = project.params;
  p.spatial.forced.clear();
  p.temporal.forced_keyframes.clear();
  for (const Pin& pin : project.pins) {
    if (pin.orphaned) continue;
    p.spatial.forced.push_back(pin.vertex);
    p.temporal.forced_keyframes.push_back(pin.frame - first_frame);
  }
  for (int f : project.added_keyframes) p.temporal.forced_keyframes.push_back(f - first_frame);
  // Canonical order so equal edit sets hit the pipeline cache.
  for (auto* list : {&p.spatial.forced, &p.temporal.forced_keyframes}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  return p;
}

void UndoStack::push(const Document& doc) {
  if (!states_.empty()) states_.resize(cursor_ + 1);
  states_.push_back(doc);
  if (states_.size() > kMaxStates) states_.erase(states_.begin());
  cursor_ = states_.size() - 1;
}

}  // namespace tutrace::app
