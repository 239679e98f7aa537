// The one checked writer of every Tutrace output: the CLI's shape, exports, report
// and overlays, and the editor's exports, project files, autosaves and screenshots.
// A write never damages what it must not:
//
// - Atomic: the data goes to a temporary file in the destination's folder, is
//   flushed, then renamed over the destination. A failure at any step (a full disk,
//   the file size limit, EFBIG) leaves the previous file byte for byte and removes
//   the temporary file.
// - Only regular files are replaced. An existing destination that is a device (such
//   as /dev/null or /dev/full), a FIFO, a socket or a folder is refused before
//   anything is created: renaming over it would replace the node itself with a file.
// - A symbolic link is written through: the end of its chain of links is replaced
//   (atomically, in that file's own folder) and the link itself stays. A link that
//   points at nothing is refused, as cp refuses it: where it points may be a mistake.
// - A replaced file keeps its permission bits, and its owner and group when the
//   process may set them (root; anyone else's new file is their own, as with any
//   tool that replaces files). A new file gets 0666 less the umask.
// - A file with several hard links is refused. Replacing it would quietly detach it
//   from its other names (they would keep the old content), and writing into it in
//   place would give up atomicity (a failure midway would damage every name); the
//   message says to remove the other links or write elsewhere.
//
// Every refusal and failure throws Error(OutputFailed) naming the path as given. A
// program ended by a signal mid-write removes the temporary files of the writes in
// progress from its handler (removeTemporaryFilesInProgress).
#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>

namespace tutrace {

// Where a write to `path` would go, checked without changing anything.
struct OutputTarget {
  std::string path;     // as given
  std::string file;     // what is replaced or created: `path`, or the end of its links
  bool exists = false;  // `file` exists (then a regular file with a single link)
  bool through_link = false;
  dev_t device = 0;     // of the existing file
  ino_t inode = 0;
  mode_t mode = 0;      // permission bits of the existing file
  uid_t owner = 0;
  gid_t group = 0;
};

// Throws Error(OutputFailed) naming `path` when a write there must be refused or
// cannot work: see above; also a folder that does not exist or is not a folder.
OutputTarget checkOutputTarget(const std::string& path);

// Checks `path` as checkOutputTarget does, then writes `data` atomically.
void writeFileAtomically(const std::string& path, std::string_view data);

// Unlinks the temporary file of every write in progress, on any thread. Async-signal-
// safe: for a SIGINT/SIGTERM/SIGHUP handler that then ends the process (the writes
// themselves are not resumed).
void removeTemporaryFilesInProgress() noexcept;

}  // namespace tutrace
