// posix_spawnp with an optional stdout pipe.
#include "process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

extern char** environ;

namespace tutrace::baselines {

ProcessResult runProcess(const std::vector<std::string>& argv, bool capture_stdout, bool quiet_stderr) {
  ProcessResult result;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  int pipe_fd[2] = {-1, -1};
  if (capture_stdout && ::pipe2(pipe_fd, O_CLOEXEC) != 0) return result;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (capture_stdout) posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
  else posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (quiet_stderr) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);

  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (capture_stdout) {
    ::close(pipe_fd[1]);
    if (spawned == 0) {
      char buffer[65536];
      for (ssize_t n; (n = ::read(pipe_fd[0], buffer, sizeof buffer)) > 0;) result.out.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(pipe_fd[0]);
  }
  if (spawned != 0) return result;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return result;
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

namespace {

double childrenCpuSeconds() {
  struct rusage usage {};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

}  // namespace

TimedProcess runTimedProcess(const std::vector<std::string>& argv, bool capture_stdout, bool quiet_stderr) {
  TimedProcess timed;
  const double cpu_before = childrenCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  timed.result = runProcess(argv, capture_stdout, quiet_stderr);
  timed.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timed.cpu_seconds = childrenCpuSeconds() - cpu_before;
  return timed;
}

bool programAvailable(const std::string& program) {
  return runProcess({program, "--version"}, false, true).exit_code == 0;
}

}  // namespace tutrace::baselines
