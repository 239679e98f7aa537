// Mask sequence listing: which image files make up a sequence and which frame each
// one shows. Input: a folder of images or a printf pattern (shot.%04d.png).
//
// Frame numbering, used everywhere in Tutrace: frame = file number - first file
// number of the full listing (the 0-based index when there is no gap);
// source_first_frame keeps that first file number (e.g. 1001). A file without a
// number is ordered by name and numbered by its position in the listing.
#pragma once

#include <string>
#include <vector>

#include "tutrace/error.h"

namespace tutrace {

struct SequenceFile {
  std::string path;
  long long number = 0;     // number parsed from the name (position if none)
  bool has_number = false;
  int frame = 0;            // number - first number of the listing
};

struct SequenceListing {
  std::vector<SequenceFile> files;     // sorted by number (then name)
  long long source_first_frame = 0;    // number of the first file of the full listing
  std::vector<int> missing_frames;     // frame numbers with no file, between the first and last
  std::string pattern;                 // printable description, e.g. "dir/shot.%04d.png"
};

// Lists the frames of INPUT (a folder or a printf pattern). Throws
// Error(BadInput) when the folder does not exist or holds no image.
SequenceListing listSequence(const std::string& input);

// listSequence without reading the disk: `names` are the file names (no folder) of
// the regular files in the folder, in any order; `input` is that folder, or a printf
// pattern when its last component contains '%'. Same filtering, numbering, order,
// gaps and errors as listSequence (which calls the same code).
SequenceListing listSequenceNames(const std::string& input, const std::vector<std::string>& names);

}  // namespace tutrace
