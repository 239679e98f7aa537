// The exporters the core offers today (the shape JSON); append new ones here.
#include "editor/exporters.h"

#include "tutrace/shape_json.h"

namespace tutrace::app {

const std::vector<Exporter>& exporters() {
  static const std::vector<Exporter> list = {
      {"Tutrace shape JSON", ".json", "tutrace-shape v1: N points keyed at K keyframes (the interchange file)",
       [](const std::string& path, const AnimatedShape& shape) { saveShape(path, shape); }},
  };
  return list;
}

}  // namespace tutrace::app
