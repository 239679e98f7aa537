// Running a child program without a shell (posix_spawnp): for the VTracer driver and
// the wall-time rows, where a shell's start-up would be timed too.
#pragma once

#include <string>
#include <vector>

namespace tutrace::baselines {

struct ProcessResult {
  int exit_code = -1;      // -1 when the program could not be started or was killed by a signal
  std::string out;         // captured stdout (only when asked for)
};

// Runs argv[0] (looked up in PATH) with its arguments and waits for it. stdout is
// captured when capture_stdout, else discarded; stderr is inherited, or discarded when
// quiet_stderr.
ProcessResult runProcess(const std::vector<std::string>& argv, bool capture_stdout, bool quiet_stderr = false);

// runProcess, timed: its wall time and the child's CPU time (user + system), from
// getrusage(RUSAGE_CHILDREN) before and after (so one child at a time).
struct TimedProcess {
  ProcessResult result;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;
};
TimedProcess runTimedProcess(const std::vector<std::string>& argv, bool capture_stdout, bool quiet_stderr = false);

// True when `program` runs from PATH and exits 0 with `--version`.
bool programAvailable(const std::string& program);

}  // namespace tutrace::baselines
