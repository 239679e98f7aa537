// The one exception type that crosses Tutrace's public API, and the diagnostics
// collected along the way. The kind maps one-to-one onto the CLI's exit codes.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tutrace {

enum class ErrorKind {
  BadInput = 1,       // unreadable, corrupt or inconsistent input data
  BadUsage = 2,       // invalid options or arguments
  PipelineLimit = 3,  // a configured limit was reached (e.g. the untangling cap)
  OutputFailed = 4,   // an output could not be written, or was refused
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message, std::string path = {}, int frame = -1)
      : std::runtime_error(message), kind_(kind), path_(std::move(path)), frame_(frame) {}
  ErrorKind kind() const { return kind_; }
  const std::string& path() const { return path_; }  // file concerned, if any
  int frame() const { return frame_; }                // frame concerned, -1 if none

 private:
  ErrorKind kind_;
  std::string path_;
  int frame_;
};

enum class Severity { Info, Warning, Error };

// One line of a validation or pipeline report. `frames` lists every frame the
// message concerns (frame numbering of the sequence, see sequence_listing.h).
struct Diagnostic {
  Severity severity = Severity::Info;
  std::string message;
  std::string path;
  std::vector<int> frames;
};

}  // namespace tutrace
