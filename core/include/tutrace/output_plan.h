// Every file one command writes, checked together before the first byte is written
// and before the work whose result they hold: each file passes checkOutputTarget
// (atomic_file.h: no device, FIFO, socket or folder replaced, links written through,
// hard-linked files refused), no two outputs are the same file once links are
// followed, and no output is one of the command's inputs (compared by device and
// inode, so another spelling, a symbolic link or a hard link of an input is caught).
#pragma once

#include <sys/types.h>

#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tutrace {

class OutputPlan {
 public:
  // A file the command must never write; `description` names it in the refusal, e.g.
  // "input frame 3 (shot/m.0003.png)". A path that does not exist protects nothing.
  void protect(const std::string& path, const std::string& description);
  // Every file of a mask or plate sequence (mask_sequence.h's listing), each described
  // as "<role> frame N (path)"; and the sequence itself: a new file its listing would
  // take as a frame (an overlay PNG written into the mask folder) is refused too, as it
  // would break the next load. An input that cannot be listed protects nothing: its
  // loader reports it.
  void protectSequence(const std::string& input, const std::string& role = "input");

  // A file the command will write. Throws Error(OutputFailed) when it is a protected
  // file, would join a protected sequence, or checkOutputTarget refuses it;
  // Error(BadUsage) when an earlier file or folder of the plan is the same file.
  void addFile(const std::string& path);

  // A folder the command will write files into (created when missing). Throws
  // Error(OutputFailed) when it exists and is not a folder; Error(BadUsage) when a
  // planned file is that same path.
  void addFolder(const std::string& folder);

 private:
  struct Planned {
    std::string path;  // as given
    bool folder;
  };
  // `key`: the absolute path written, links and ".." resolved.
  void addPlanned(const std::string& path, const std::string& key, bool folder);

  struct Sequence {
    std::string input;
    std::string folder_key;
    std::string role;
  };
  void refuseNewFrame(const std::string& path) const;

  std::map<std::pair<dev_t, ino_t>, std::string> protected_;  // device, inode -> description
  std::vector<Sequence> sequences_;
  std::unordered_map<std::string, Planned> planned_;           // by key
};

}  // namespace tutrace
