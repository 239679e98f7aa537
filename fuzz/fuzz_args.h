// Fuzz input -> argument list: words separated by NUL or newline bytes, at most
// kMaxFuzzArgs of them (a real argv never holds a NUL, and an endless list only
// slows the fuzzer down).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

inline constexpr std::size_t kMaxFuzzArgs = 64;

inline std::vector<std::string> fuzzArgs(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  if (size == 0) return args;
  args.emplace_back();
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0 || data[i] == '\n') {
      if (args.size() == kMaxFuzzArgs) break;
      args.emplace_back();
    } else {
      args.back() += static_cast<char>(data[i]);
    }
  }
  return args;
}
