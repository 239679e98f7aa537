// The Export menu's list: each exporter writes the edited shape to a file, atomically.
// Built from the core exporter table (core/include/tutrace/export.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tutrace/animated_shape.h"

namespace tutrace::app {

struct Exporter {
  std::string name;       // menu label
  std::string extension;  // with the dot, e.g. ".json"
  std::string description;
  std::function<void(const std::string& path, const AnimatedShape& shape)> write;  // throws tutrace::Error
};

const std::vector<Exporter>& exporters();

}  // namespace tutrace::app
