// Where the tests and benchmarks find the real DAVIS mask sequences: the folder the
// TUTRACE_REAL_DATA environment variable names, else the one the build was configured
// with (the CMake cache variable of the same name).
#pragma once

#include <cstdlib>
#include <filesystem>

namespace tutrace {

inline std::filesystem::path realDataFolder() {
  if (const char* env = std::getenv("TUTRACE_REAL_DATA"); env && *env) return env;
  return TUTRACE_REAL_DATA_DIR;
}

}  // namespace tutrace
