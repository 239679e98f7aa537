// Nothing lost: a write that fails midway (the file size limit, RLIMIT_FSIZE, with
// SIGXFSZ ignored so write() returns EFBIG instead of killing the process) leaves the
// previous output byte for byte, and no temporary file behind. Run in a forked child
// so the limit never touches the test process. And what the checked writer refuses,
// it refuses before creating anything (the CLI cases: test_hostile_outputs.cpp).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <sys/stat.h>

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

TEST(AtomicWrite, RefusalsCreateNothing) {
  TempDir dir;
  namespace fs = std::filesystem;
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0644), 0);
  fs::create_directories(dir.file("folder"));
  testing::writeFile(dir.file("linked"), "two names\n");
  fs::create_hard_link(dir.file("linked"), dir.file("other-name"));
  fs::create_symlink("nothing-here", dir.file("dangling"));
  for (const char* name : {"fifo", "folder", "linked", "dangling", "missing-folder/file"}) {
    SCOPED_TRACE(name);
    EXPECT_THROW(checkOutputTarget(dir.file(name)), Error);
    try {
      writeFileAtomically(dir.file(name), "data");
      ADD_FAILURE() << "written";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::OutputFailed);
      EXPECT_EQ(e.path(), dir.file(name));
    }
  }
  EXPECT_EQ(entriesIn(dir.str()), 5);
  EXPECT_TRUE(fs::is_fifo(dir.file("fifo")));
  EXPECT_EQ(testing::readFile(dir.file("other-name")), "two names\n");
}

TEST(AtomicWrite, WritesThroughASymbolicLinkKeepingTheMode) {
  TempDir dir;
  namespace fs = std::filesystem;
  fs::create_directories(dir.file("real"));
  testing::writeFile(dir.file("real/file.txt"), "old\n");
  ASSERT_EQ(::chmod(dir.file("real/file.txt").c_str(), 0600), 0);
  fs::create_symlink("real/file.txt", dir.file("link.txt"));
  const OutputTarget target = checkOutputTarget(dir.file("link.txt"));
  EXPECT_TRUE(target.through_link);
  EXPECT_TRUE(target.exists);
  writeFileAtomically(dir.file("link.txt"), "new\n");
  EXPECT_TRUE(fs::is_symlink(dir.file("link.txt")));
  EXPECT_EQ(testing::readFile(dir.file("real/file.txt")), "new\n");
  EXPECT_EQ(fs::status(dir.file("real/file.txt")).permissions() & fs::perms::all, fs::perms(0600));
  EXPECT_EQ(entriesIn(dir.file("real")), 1);
  EXPECT_EQ(entriesIn(dir.str()), 2);
}

}  // namespace
}  // namespace tutrace
