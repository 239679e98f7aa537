// Where the tests find the real DAVIS mask sequences: ../shared/data/real beside the
// checkout, or the folder TUTRACE_REAL_DATA names (for a checkout elsewhere).
#pragma once

#include <cstdlib>
#include <filesystem>

namespace tutrace {

inline std::filesystem::path realDataFolder() {
  if (const char* env = std::getenv("TUTRACE_REAL_DATA"); env && *env) return env;
  return std::filesystem::path(TUTRACE_SOURCE_DIR) / ".." / "shared" / "data" / "real";
}

}  // namespace tutrace
