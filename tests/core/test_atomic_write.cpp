// Nothing lost: a write that fails midway (the file size limit, RLIMIT_FSIZE, with
// SIGXFSZ ignored so write() returns EFBIG instead of killing the process) leaves the
// previous output byte for byte, and no temporary file behind. Run in a forked child
// so the limit never touches the test process.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "mask_test_support.h"
#include "tutrace/atomic_file.h"
#include "tutrace/error.h"

namespace tutrace {
namespace {

using testing::TempDir;

constexpr rlim_t kSizeLimit = 256;  // bytes: less than any shape JSON (its header alone is longer)

void limitFileSize() {
  std::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec
  const struct rlimit limit {kSizeLimit, kSizeLimit};
  ::setrlimit(RLIMIT_FSIZE, &limit);
}

// Exit status of `child` run in a forked process with the file size limit.
template <typename Child>
int runLimited(Child&& child) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    limitFileSize();
    ::_exit(child());
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int entriesIn(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicWrite, FailureMidwayKeepsThePreviousFile) {
  TempDir dir;
  const std::string path = dir.file("shape.json");
  const std::string previous = "{\"previous\": true}\n";
  writeFileAtomically(path, previous);
  const int code = runLimited([&] {
    try {
      writeFileAtomically(path, std::string(1 << 20, 'x'));  // 1 MiB: fails after 256 bytes
      return 10;  // must not succeed
    } catch (const Error& e) {
      const bool names_file = std::string(e.what()).find(path) != std::string::npos;
      return e.kind() == ErrorKind::OutputFailed && names_file ? 0 : 11;
    }
  });
  EXPECT_EQ(code, 0);
  EXPECT_EQ(testing::readFile(path), previous);
  EXPECT_EQ(entriesIn(dir.str()), 1) << "a temporary file was left behind";
}

TEST(AtomicWrite, CliKeepsThePreviousShapeAndExitsFour) {
  TempDir input, out;
  for (int f = 0; f < 4; ++f) {
    testing::Image img(64, 48);
    img.fillRect(10 + f, 10, 40 + f, 36, {255});
    ASSERT_TRUE(testing::writePng(input.file("m.000" + std::to_string(f) + ".png"), img));
  }
  const std::string path = out.file("shape.json");
  const std::string previous = "previous shape\n";
  testing::writeFile(path, previous);
  const int code = runLimited([&] {
    ::execl(TUTRACE_CLI_PATH, TUTRACE_CLI_PATH, input.str().c_str(), "-q", "-o", path.c_str(),
            static_cast<char*>(nullptr));
    return 99;  // exec failed
  });
  EXPECT_EQ(code, 4);
  EXPECT_EQ(testing::readFile(path), previous);
  EXPECT_EQ(entriesIn(out.str()), 1) << "a temporary file was left behind";
}

}  // namespace
}  // namespace tutrace
