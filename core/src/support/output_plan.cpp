#include "tutrace/output_plan.h"

#include <sys/stat.h>

#include <filesystem>

#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/mask_sequence.h"

namespace tutrace {
namespace {

// The absolute path, links and ".." resolved as far as the path exists.
std::string identityOf(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) resolved = fs::absolute(path, ec).lexically_normal();
  std::string key = resolved.string();
  while (key.size() > 1 && key.back() == '/') key.pop_back();
  return key;
}

}  // namespace

void OutputPlan::protect(const std::string& path, const std::string& description) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) protected_.emplace(std::make_pair(st.st_dev, st.st_ino), description);
}

void OutputPlan::protectSequence(const std::string& input, const std::string& role) {
  try {
    for (const SequenceFile& f : listSequence(input).files)
      protect(f.path, role + " frame " + std::to_string(f.frame) + " (" + f.path + ")");
  } catch (const Error&) {
    return;  // nothing to protect: the loader reports the input itself
  }
  // The folder listSequence reads: a pattern's own folder, or the input folder.
  const std::filesystem::path in(input);
  const bool pattern = in.filename().string().find('%') != std::string::npos;
  sequences_.push_back({input, identityOf(pattern ? (in.has_parent_path() ? in.parent_path().string() : ".") : input), role});
}

void OutputPlan::refuseNewFrame(const std::string& path) const {
  if (sequences_.empty()) return;
  const std::filesystem::path p(path);
  const std::string folder_key = identityOf(p.has_parent_path() ? p.parent_path().string() : ".");
  for (const Sequence& seq : sequences_) {
    if (seq.folder_key != folder_key) continue;
    bool joins = false;
    try {
      joins = !listSequenceNames(seq.input, {p.filename().string()}).files.empty();
    } catch (const Error&) {
      // The name is not a frame of this sequence.
    }
    if (joins)
      throw Error(ErrorKind::OutputFailed,
                  "refusing to write " + path + ": it would become a frame of the " + seq.role + " sequence " + seq.input +
                      " and break its next load",
                  path);
  }
}

void OutputPlan::addFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0)
    if (const auto it = protected_.find({st.st_dev, st.st_ino}); it != protected_.end())
      throw Error(ErrorKind::OutputFailed, "refusing to write " + path + ": it is " + it->second, path);
  refuseNewFrame(path);
  // A file in a planned folder that does not exist yet: nothing is there to check.
  const std::string folder = std::filesystem::path(path).parent_path().string();
  if (!folder.empty() && ::stat(folder.c_str(), &st) != 0) {
    const auto it = planned_.find(identityOf(folder));
    if (it != planned_.end() && it->second.folder) {
      addPlanned(path, identityOf(path), false);
      return;
    }
  }
  addPlanned(path, identityOf(checkOutputTarget(path).file), false);
}

void OutputPlan::addFolder(const std::string& folder) {
  struct stat st {};
  if (::stat(folder.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    throw Error(ErrorKind::OutputFailed, "cannot write frames into " + folder + ": it is not a folder", folder);
  addPlanned(folder, identityOf(folder), true);
}

void OutputPlan::addPlanned(const std::string& path, const std::string& key, bool folder) {
  const auto [it, added] = planned_.emplace(key, Planned{path, folder});
  if (added || (it->second.folder && folder)) return;  // two writers may share a folder
  const Planned& earlier = it->second;
  const std::string both = earlier.path == path ? path : earlier.path + " and " + path;
  throw Error(ErrorKind::BadUsage,
              earlier.folder != folder ? "one path is both an output file and an output folder: " + both
                                       : "two outputs are the same file: " + both + " (" + key + ")",
              path);
}

}  // namespace tutrace
