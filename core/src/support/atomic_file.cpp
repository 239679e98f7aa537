#include "tutrace/atomic_file.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "tutrace/error.h"

namespace tutrace {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxLinkHops = 40;  // as the kernel's own limit (ELOOP)

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw Error(ErrorKind::OutputFailed, "refusing to write " + path + ": " + why, path);
}

[[noreturn]] void cannot(const std::string& path, const std::string& why) {
  throw Error(ErrorKind::OutputFailed, "cannot write " + path + ": " + why, path);
}

const char* kindOfNode(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string folderOf(const std::string& file) {
  const fs::path p(file);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

std::string readLink(const std::string& link, const std::string& path) {
  std::string target(256, '\0');
  for (;;) {
    const ssize_t n = ::readlink(link.c_str(), target.data(), target.size());
    if (n < 0) cannot(path, "cannot read the symbolic link " + link + ": " + std::strerror(errno));
    if (static_cast<std::size_t>(n) < target.size()) {
      target.resize(static_cast<std::size_t>(n));
      break;
    }
    target.resize(target.size() * 2);
  }
  if (!target.empty() && target[0] == '/') return target;
  return (fs::path(folderOf(link)) / target).string();
}

// A file that does not exist yet: its folder must.
void checkNewFileFolder(const std::string& path, const std::string& file) {
  const std::string folder = folderOf(file);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    if (errno == ENOENT) cannot(path, "the folder " + folder + " does not exist");
    if (errno == ENOTDIR) cannot(path, folder + " is not a folder");
    cannot(path, folder + ": " + std::strerror(errno));
  }
  if (!S_ISDIR(st.st_mode)) cannot(path, folder + " is not a folder");
}

std::string errorText(int error) {
  if (error == EFBIG) return std::string(std::strerror(error)) + " (over the file size limit)";
  return std::strerror(error);
}

// The names of the temporary files being written, for a signal handler to unlink:
// slots of plain pointers, claimed and released with atomics, so the handler reads
// them without locks or allocation. A write with no free slot goes unregistered.
constexpr int kInProgressSlots = 64;
std::atomic<const char*> g_in_progress[kInProgressSlots];

int registerInProgress(const char* name) {
  for (int i = 0; i < kInProgressSlots; ++i) {
    const char* empty = nullptr;
    if (g_in_progress[i].compare_exchange_strong(empty, name)) return i;
  }
  return -1;
}

void releaseInProgress(int slot) {
  if (slot >= 0) g_in_progress[slot].store(nullptr);
}

// The temporary file, removed unless committed.
class Temporary {
 public:
  Temporary(const std::string& path, const std::string& file) : path_(path) {
    const fs::path target(file);
    const std::string stem = (fs::path(folderOf(file)) / ("." + target.filename().string() + ".tmp-")).string();
    std::random_device random;
    static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    // A terminating signal between creating the file and registering it would leave it
    // behind: the signals a caller ends on wait until it is registered.
    sigset_t ending, previous;
    sigemptyset(&ending);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&ending, sig);
    pthread_sigmask(SIG_BLOCK, &ending, &previous);
    int error = 0;
    for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
      name_ = stem;
      for (int i = 0; i < 8; ++i) name_ += kAlphabet[random() % (sizeof kAlphabet - 1)];
      // 0666: the kernel applies the umask, as for any new file.
      fd_ = ::open(name_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      error = errno;
      if (fd_ < 0 && error != EEXIST) break;
    }
    if (fd_ >= 0) slot_ = registerInProgress(name_.c_str());
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    if (fd_ < 0) {
      name_.clear();
      cannot(path, "cannot create a temporary file in the folder " + folderOf(file) + ": " + std::strerror(error));
    }
  }
  ~Temporary() {
    releaseInProgress(slot_);
    if (fd_ >= 0) ::close(fd_);
    if (!name_.empty()) ::unlink(name_.c_str());
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;

  int fd() const { return fd_; }
  const std::string& name() const { return name_; }
  [[noreturn]] void fail(int error) const { cannot(path_, errorText(error)); }
  void close() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno);
  }
  // Called after the rename, so a signal before it still finds the name to unlink.
  void committed() {
    releaseInProgress(slot_);
    slot_ = -1;
    name_.clear();
  }

 private:
  std::string path_;
  std::string name_;
  int fd_ = -1;
  int slot_ = -1;  // in g_in_progress
};

}  // namespace

OutputTarget checkOutputTarget(const std::string& path) {
  if (path.empty()) cannot(path, "the path is empty");
  OutputTarget target;
  target.path = path;
  std::string current = path;
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0) {
      const int error = errno;
      if (error != ENOENT && error != ENOTDIR) cannot(path, (current == path ? "" : current + ": ") + std::strerror(error));
      if (current != path) refuse(path, "it is a symbolic link to " + current + ", which does not exist");
      checkNewFileFolder(path, current);
      target.file = current;
      return target;
    }
    if (S_ISLNK(st.st_mode)) {
      if (hops >= kMaxLinkHops) refuse(path, "too many levels of symbolic links");
      current = readLink(current, path);
      target.through_link = true;
      continue;
    }
    const std::string via = current == path ? "" : " (" + current + ", where its symbolic link points)";
    if (S_ISDIR(st.st_mode)) cannot(path, "it is a folder" + via);
    if (!S_ISREG(st.st_mode))
      refuse(path, "it is " + std::string(kindOfNode(st.st_mode)) + via + ", not a regular file; only regular files are replaced");
    if (st.st_nlink > 1)
      refuse(path, "it has " + std::to_string(st.st_nlink) + " hard links" + via +
                       ": a new file would detach it from its other names; remove the other links or write elsewhere");
    target.file = current;
    target.exists = true;
    target.device = st.st_dev;
    target.inode = st.st_ino;
    target.mode = st.st_mode & 0777;
    target.owner = st.st_uid;
    target.group = st.st_gid;
    return target;
  }
}

void writeFileAtomically(const std::string& path, std::string_view data) {
  const OutputTarget target = checkOutputTarget(path);
  Temporary temp(path, target.file);
  if (target.exists) {
    // Owner first: changing it clears set-id bits, and fchmod then sets the mode.
    if (target.owner != ::geteuid() || target.group != ::getegid()) {
      if (::fchown(temp.fd(), target.owner, target.group) != 0 &&
          ::fchown(temp.fd(), static_cast<uid_t>(-1), target.group) != 0) {
        // Only root may give a file away: the new file stays the writer's, with the
        // group kept when the writer belongs to it.
      }
    }
    if (::fchmod(temp.fd(), target.mode) != 0) temp.fail(errno);
  }
  std::size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(temp.fd(), data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      temp.fail(errno);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(temp.fd()) != 0) temp.fail(errno);
  temp.close();
  // The destination may have changed since it was checked: never rename over a node.
  struct stat st {};
  if (::lstat(target.file.c_str(), &st) == 0 && (!S_ISREG(st.st_mode) || st.st_nlink > 1))
    refuse(path, target.file + " was replaced by another kind of file while it was being written");
  if (std::rename(temp.name().c_str(), target.file.c_str()) != 0) temp.fail(errno);
  temp.committed();
}

void removeTemporaryFilesInProgress() noexcept {
  for (std::atomic<const char*>& slot : g_in_progress)
    if (const char* name = slot.load()) ::unlink(name);
}

}  // namespace tutrace
