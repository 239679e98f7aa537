// Hostile output paths: devices, FIFOs and sockets, symbolic and hard links, two
// outputs naming one file, outputs over the inputs, the file size limit. Every case
// through the `tutrace` executable with its exit code, and a snapshot of the whole
// folder tree before and after: nothing outside the named outputs changes, no
// temporary file is left, and no case ends by a signal.
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "hostile_test_support.h"
#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/shape_json.h"

namespace tutrace {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::contains;
using testing::runCli;
using testing::shellQuote;
using testing::TempDir;

// root/in: four frames named `prefix`0000.png ...; root/out: an empty folder.
struct Workspace {
  TempDir root;
  std::string in, out;
  explicit Workspace(const std::string& prefix = "m.") : in(root.file("in")), out(root.file("out")) {
    fs::create_directories(in);
    fs::create_directories(out);
    for (int f = 0; f < 4; ++f) {
      char name[64];
      std::snprintf(name, sizeof name, "%s%04d.png", prefix.c_str(), f);
      EXPECT_TRUE(testing::writePng(in + "/" + name, testing::squareMask(64, 48, 10 + f, 10, 40 + f, 36)));
    }
  }
  std::string inFile(const std::string& name) const { return in + "/" + name; }
  std::string outFile(const std::string& name) const { return out + "/" + name; }
};

// Runs `args` (shell text), expects `exit_code` and `message`, and that nothing under the
// workspace changed except `allowed` and no temporary file is left.
CliResult expectRun(const Workspace& w, const std::string& args, int exit_code, const std::string& message,
                    const std::vector<std::string>& allowed = {}) {
  const testing::TreeSnapshot before = testing::snapshotTree(w.root.str());
  const CliResult r = runCli(args);
  EXPECT_FALSE(r.signalled) << r.output;
  EXPECT_EQ(r.exit_code, exit_code) << args << "\n" << r.output;
  EXPECT_TRUE(contains(r.output, message)) << r.output;
  for (const std::string& path : testing::changedPaths(before, testing::snapshotTree(w.root.str())))
    EXPECT_TRUE(std::find(allowed.begin(), allowed.end(), path) != allowed.end()) << "changed: " << path;
  EXPECT_FALSE(testing::anyTemporaryFile(w.root.str())) << "a temporary file was left";
  return r;
}

std::string q(const std::string& s) { return shellQuote(s); }

void makeSocket(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof address.sun_path);
  std::strcpy(address.sun_path, path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0) << std::strerror(errno);
  ::close(fd);
}

// --- Nodes are refused before anything is created -------------------------------------

TEST(HostileOutputs, FifosSocketsAndFoldersAreRefused) {
  Workspace w;
  ASSERT_EQ(::mkfifo(w.outFile("fifo").c_str(), 0644), 0);
  makeSocket(w.outFile("sock"));
  fs::create_directories(w.outFile("folder.json"));
  expectRun(w, q(w.in) + " -o " + q(w.outFile("fifo")), 4, "named pipe (FIFO), not a regular file");
  expectRun(w, q(w.in) + " --export svg=" + q(w.outFile("sock")), 4, "it is a socket");
  expectRun(w, "eval " + q(w.in) + " --json " + q(w.outFile("fifo")), 4, "named pipe (FIFO)");
  expectRun(w, q(w.in) + " -o " + q(w.outFile("folder.json")), 4, "it is a folder");
  expectRun(w, q(w.in) + " -o " + q(w.in), 4, "it is a folder");
  // A FIFO where svg-frames will write one of its files: refused before any output.
  fs::create_directories(w.outFile("frames"));
  ASSERT_EQ(::mkfifo(w.outFile("frames/frame.0002.svg").c_str(), 0644), 0);
  expectRun(w, q(w.in) + " -o " + q(w.outFile("s.json")) + " --export svg-frames=" + q(w.outFile("frames")), 4,
            "frame.0002.svg: it is a named pipe");
  EXPECT_TRUE(fs::is_fifo(w.outFile("fifo")));
  EXPECT_TRUE(fs::is_socket(w.outFile("sock")));
}

// /dev/null itself: replacing it (as root a rename would) would break the whole machine,
// so the library's refusal is checked first and the CLI runs only when it holds.
TEST(HostileOutputs, DevNullAndDevFullAreRefusedAndStayDevices) {
  for (const char* device : {"/dev/null", "/dev/full"}) {
    SCOPED_TRACE(device);
    struct stat before {};
    ASSERT_EQ(::stat(device, &before), 0);
    ASSERT_TRUE(S_ISCHR(before.st_mode));
    try {
      checkOutputTarget(device);
      FAIL() << "the checked writer accepts " << device << ": the CLI is not run";
    } catch (const Error& e) {
      ASSERT_EQ(e.kind(), ErrorKind::OutputFailed);
    }
    Workspace w;
    const std::string message = std::string("refusing to write ") + device + ": it is a character device";
    expectRun(w, q(w.in) + " -o " + device, 4, message);
    expectRun(w, q(w.in) + " -o " + q(w.outFile("s.json")) + " --export lottie=" + device, 4, message);
    expectRun(w, "eval " + q(w.in) + " --json " + device, 4, message);
    struct stat after {};
    ASSERT_EQ(::stat(device, &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    EXPECT_EQ(after.st_rdev, before.st_rdev);
    EXPECT_EQ(after.st_ino, before.st_ino);
  }
}

// --- Links ---------------------------------------------------------------------------

TEST(HostileOutputs, SymbolicLinksAreWrittenThrough) {
  Workspace w;
  fs::create_directories(w.root.file("elsewhere"));
  const std::string target = w.root.file("elsewhere/target.json");
  testing::writeFile(target, "old\n");
  ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
  fs::create_symlink("../elsewhere/target.json", w.outFile("link.json"));
  fs::create_symlink("link.json", w.outFile("link2.json"));  // a chain of two
  for (const char* link : {"link.json", "link2.json"}) {
    SCOPED_TRACE(link);
    expectRun(w, q(w.in) + " -q -o " + q(w.outFile(link)), 0, "", {target});
    EXPECT_TRUE(fs::is_symlink(w.outFile("link.json")));
    EXPECT_EQ(fs::read_symlink(w.outFile("link.json")), "../elsewhere/target.json");
    EXPECT_EQ(loadShape(target).last_frame, 3);
    EXPECT_EQ(fs::status(target).permissions() & fs::perms::all, fs::perms(0640));
    testing::writeFile(target, "old\n");
  }
  fs::create_symlink("nowhere.json", w.outFile("dangling.json"));
  expectRun(w, q(w.in) + " -o " + q(w.outFile("dangling.json")), 4, "which does not exist");
  fs::create_symlink("/dev/null", w.outFile("to-null.json"));
  expectRun(w, q(w.in) + " -o " + q(w.outFile("to-null.json")), 4, "it is a character device (/dev/null");
}

TEST(HostileOutputs, HardLinkedOutputsAreRefused) {
  Workspace w;
  testing::writeFile(w.outFile("a.json"), "old\n");
  fs::create_hard_link(w.outFile("a.json"), w.outFile("b.json"));
  expectRun(w, q(w.in) + " -o " + q(w.outFile("a.json")), 4, "it has 2 hard links");
  EXPECT_EQ(testing::readFile(w.outFile("b.json")), "old\n");
}

TEST(HostileOutputs, AReplacedFileKeepsItsModeAndOwner) {
  Workspace w;
  const std::string path = w.outFile("shape.json");
  testing::writeFile(path, "old\n");
  ASSERT_EQ(::chmod(path.c_str(), 0604), 0);
  const bool root = ::geteuid() == 0;
  if (root) { ASSERT_EQ(::chown(path.c_str(), 1, 1), 0); }
  expectRun(w, q(w.in) + " -q -o " + q(path), 0, "", {path});
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0604u);
  if (root) {
    EXPECT_EQ(st.st_uid, 1u);
    EXPECT_EQ(st.st_gid, 1u);
  }
  // A new file: 0666 less the umask, as any tool creates it.
  const mode_t mask = ::umask(022);
  ::umask(mask);
  expectRun(w, q(w.in) + " -q -o " + q(w.outFile("new.json")), 0, "", {w.outFile("new.json")});
  ASSERT_EQ(::stat(w.outFile("new.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666u & ~mask);
}

// --- One call, one file per output ----------------------------------------------------

TEST(HostileOutputs, TwoOutputsNamingOneFileAreRefusedBeforeAnyWork) {
  Workspace w;
  testing::writeFile(w.outFile("a.json"), "old\n");
  fs::create_symlink("a.json", w.outFile("link.json"));
  const std::string a = q(w.outFile("a.json"));
  expectRun(w, q(w.in) + " -o " + a + " --export json=" + q(w.out + "/./a.json"), 2, "two outputs are the same file");
  expectRun(w, q(w.in) + " -o " + a + " --export json=" + q(w.outFile("link.json")), 2, "two outputs are the same file");
  expectRun(w, q(w.in) + " -o " + a + " --export svg=" + q(w.root.file("in/../out/a.json")), 2, "same file");
  expectRun(w, "eval " + q(w.in) + " -o " + a + " --json " + a, 2, "two outputs are the same file");
  expectRun(w, "eval " + q(w.in) + " -o " + q(w.outFile("d")) + " --overlay " + q(w.outFile("d")), 2,
            "both an output file and an output folder");
  fs::create_directories(w.outFile("ov"));
  expectRun(w, "eval " + q(w.in) + " -o " + q(w.outFile("ov/frame_0002.png")) + " --overlay " + q(w.outFile("ov")), 2,
            "two outputs are the same file");
  EXPECT_EQ(testing::readFile(w.outFile("a.json")), "old\n");
}

// --- Inputs are never written -----------------------------------------------------------

TEST(HostileOutputs, InputFramesAreNeverOverwritten) {
  Workspace w("frame_");  // the overlay's own names: frame_0000.png ...
  expectRun(w, "eval " + q(w.in) + " --overlay " + q(w.in), 4, "it is input frame 0");
  expectRun(w, "eval " + q(w.in) + " --json " + q(w.inFile("frame_0001.png")), 4, "it is input frame 1");
  expectRun(w, q(w.in) + " -o " + q(w.root.file("out/../in/frame_0003.png")), 4, "it is input frame 3");
  // A link in the svg-frames folder pointing at an input frame.
  fs::create_directories(w.outFile("frames"));
  fs::create_symlink(w.inFile("frame_0002.png"), w.outFile("frames/frame.0002.svg"));
  expectRun(w, q(w.in) + " --export svg-frames=" + q(w.outFile("frames")), 4, "it is input frame 2");
  // A pattern input protects its frames too.
  expectRun(w, q(w.in + "/frame_%04d.png") + " -o " + q(w.inFile("frame_0000.png")), 4, "it is input frame 0");
}

TEST(HostileOutputs, NewFilesThatWouldJoinTheInputSequenceAreRefused) {
  Workspace w;
  expectRun(w, "eval " + q(w.in) + " --overlay " + q(w.in), 4, "would become a frame of the input sequence");
  expectRun(w, q(w.in) + " -o " + q(w.inFile("shape.png")), 4, "would become a frame of the input sequence");
  // Files the listing ignores may go there.
  expectRun(w, q(w.in) + " -q -o " + q(w.inFile("shape.json")), 0, "", {w.inFile("shape.json")});
}

// --- The file size limit: exit 4, not SIGXFSZ, and nothing half-written ----------------

TEST(HostileOutputs, TheFileSizeLimitFailsCleanlyWithExitFour) {
  Workspace w;
  testing::writeFile(w.outFile("shape.json"), "previous\n");
  const std::string limited = "prlimit --fsize=100 " + q(TUTRACE_CLI_PATH) + " ";
  struct Limited { std::string args; std::string file; };
  const std::vector<Limited> cases = {
      {q(w.in) + " -q -o " + q(w.outFile("shape.json")), w.outFile("shape.json")},
      {q(w.in) + " -q --export svg-frames=" + q(w.outFile("frames")), w.outFile("frames/frame.0000.svg")},
      {"eval " + q(w.in) + " -q --json " + q(w.outFile("report.json")), w.outFile("report.json")},
      {"eval " + q(w.in) + " -q --overlay " + q(w.outFile("overlay")), w.outFile("overlay/frame_0000.png")},
  };
  for (const Limited& c : cases) {
    SCOPED_TRACE(c.args);
    const testing::TreeSnapshot before = testing::snapshotTree(w.root.str());
    const CliResult r = testing::runCommand(limited + c.args);
    EXPECT_FALSE(r.signalled) << r.output;
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_TRUE(contains(r.output, "cannot write " + c.file + ": File too large")) << r.output;
    EXPECT_FALSE(testing::anyTemporaryFile(w.root.str()));
    for (const std::string& path : testing::changedPaths(before, testing::snapshotTree(w.root.str())))
      EXPECT_TRUE(fs::is_directory(path)) << "changed: " << path;  // only the (empty) output folder appears
  }
  EXPECT_EQ(testing::readFile(w.outFile("shape.json")), "previous\n");
}

// --- A signal mid-write: the handler removes the temporary file ----------------------

void removeTemporariesAndEnd(int sig) {
  removeTemporaryFilesInProgress();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

TEST(HostileOutputs, ASignalMidWriteLeavesNoTemporaryFile) {
  Workspace w;
  const std::string out = w.outFile("big.json");
  testing::writeFile(out, "previous\n");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // writes long enough (256 MiB, then fsync) to be caught mid-write
    std::signal(SIGTERM, removeTemporariesAndEnd);
    try {
      writeFileAtomically(out, std::string(256u << 20, 'x'));
    } catch (...) {
    }
    ::_exit(0);
  }
  // Signal once the temporary file exists (the write is under way). On a loaded machine
  // the child may finish first: then the output must be whole.
  bool seen = false;
  int status = 0;
  bool ended = false;
  for (int i = 0; i < 20000 && !seen && !ended; ++i) {
    seen = testing::anyTemporaryFile(w.root.str());
    if (!seen) {
      ended = ::waitpid(child, &status, WNOHANG) == child;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  if (!ended) {
    ::kill(child, SIGTERM);
    ASSERT_EQ(::waitpid(child, &status, 0), child);
  }
  ASSERT_TRUE(seen || ended) << "the write never started";
  if (WIFSIGNALED(status)) {
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
  }
  // Caught mid-write the output is the previous one; a signal that lands after the
  // rename (or none at all) leaves the new one whole. Never anything in between.
  if (std::filesystem::file_size(out) == std::string("previous\n").size()) {
    EXPECT_EQ(testing::readFile(out), "previous\n");
  } else {
    EXPECT_EQ(std::filesystem::file_size(out), std::size_t{256u << 20}) << "a partial output";
  }
  EXPECT_FALSE(testing::anyTemporaryFile(w.root.str())) << "a temporary file was left";
}

}  // namespace
}  // namespace tutrace
