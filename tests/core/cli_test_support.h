// Running the `tutrace` executable from a test: exit code, signal, combined output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace tutrace::testing {

struct CliResult {
  int exit_code = -1;
  bool signalled = false;  // killed by a signal: never acceptable
  std::string output;      // stdout and stderr
};

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// `args` is shell text: quote paths with shellQuote.
inline CliResult runCli(const std::string& args) {
  CliResult r;
  const std::string command = shellQuote(TUTRACE_CLI_PATH) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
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

}  // namespace tutrace::testing
