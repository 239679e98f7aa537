#include "tutrace/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "tutrace/error.h"

namespace tutrace {

void writeFileAtomically(const std::string& path, std::string_view data) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string temp = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  auto fail = [&](const std::string& what) {
    throw Error(ErrorKind::OutputFailed, "cannot write " + path + ": " + what, path);
  };
  int fd = ::mkstemp(temp.data());
  if (fd < 0) fail(std::strerror(errno));
  std::size_t written = 0;
  while (written < data.size()) {
    ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      int saved = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      fail(std::strerror(saved));
    }
    written += static_cast<std::size_t>(n);
  }
  // Files are created 0600 by mkstemp; give them the usual permissions.
  ::fchmod(fd, 0644);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    int saved = errno;
    ::unlink(temp.c_str());
    fail(std::strerror(saved));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    int saved = errno;
    ::unlink(temp.c_str());
    fail(std::strerror(saved));
  }
}

}  // namespace tutrace
