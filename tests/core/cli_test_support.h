// Running programs from a test (the `tutrace` executable, python3, blender, chromium):
// exit code, whether a signal killed it, and the combined output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace tutrace::testing {

struct CommandResult {
  int exit_code = -1;
  bool signalled = false;  // killed by a signal: never acceptable
  std::string output;      // stdout and stderr
};
using CliResult = CommandResult;

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// `command` is shell text: quote paths with shellQuote.
inline CommandResult runCommand(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.signalled = WIFSIGNALED(status);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // sh reports a child killed by signal N as exit status 128 + N.
  if (r.exit_code >= 128) r.signalled = true;
  return r;
}

#ifdef TUTRACE_CLI_PATH
// The tutrace CLI with `args` (shell text).
inline CliResult runCli(const std::string& args) { return runCommand(shellQuote(TUTRACE_CLI_PATH) + " " + args); }
#endif

}  // namespace tutrace::testing
