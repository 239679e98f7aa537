// Mask sequence listing: which image files make up a sequence and which frame each
// one shows. Input: a folder of images or a printf pattern (shot.%04d.png).
//
// Frame numbering, used everywhere in Tutrace: frame = file number - first file
// number of the full listing (the 0-based index when there is no gap);
// source_first_frame keeps that first file number (e.g. 1001). The file number is
// the last number in the name, negative when a '-' right before its digits starts
// the name or follows '.' or '_' (shot.-002.png is -2, shot_-1.png is -1; printf's
// %04d writes -2 as -002), while a '-' after a word is a separator (shot-0001.png
// is 1); so handles numbered -5..-1 come before frame 0. A file without a number is
// ordered by name and numbered by its position in the listing.
//
// A single file holding several frames is a sequence too: a multi-page TIFF (one frame
// per page) or a video file (every frame of its video stream), numbered from 0.
#pragma once

#include <string>
#include <vector>

#include "tutrace/error.h"

namespace tutrace {

// Most frames one sequence may span, gaps included (69 minutes at 24 fps): every
// frame, held or not, costs its masks, contour and matches, so a wider listing is
// refused before anything is allocated over its frames.
inline constexpr int kMaxSequenceFrames = 100000;

// File numbers have at most 15 digits, the range of --first-frame: every frame number
// an export writes (first number + frame) is then exact as a double, as Lottie keeps
// it, and every sum or difference of two fits a long long.
inline constexpr long long kMaxFileNumber = 999'999'999'999'999;

struct SequenceFile {
  std::string path;
  long long number = 0;     // number parsed from the name (position if none)
  bool has_number = false;
  int frame = 0;            // number - first number of the listing
  int page = -1;            // a multi-frame file (TIFF pages, video): which of its frames; -1 the whole file
};

struct SequenceListing {
  std::vector<SequenceFile> files;     // sorted by number (then name)
  long long source_first_frame = 0;    // number of the first file of the full listing
  std::vector<int> missing_frames;     // frame numbers with no file, between the first and last
  std::string pattern;                 // printable description, e.g. "dir/shot.%04d.png"
  bool video = false;                  // every frame is a frame of one video file
  long long rate_numerator = 0;        // a video's own frame rate (0: none)
  long long rate_denominator = 1;
};

// Lists the frames of INPUT (a folder, a printf pattern, a multi-page TIFF or a video
// file). Throws
// Error(BadInput) when the folder does not exist or holds no image, for a file
// number of more than 15 digits, two files with the same number, a span over
// kMaxSequenceFrames, and a candidate frame file that is not a readable file (a
// dangling symlink, a symlink loop, a folder).
SequenceListing listSequence(const std::string& input);

// listSequence without reading the disk: `names` are the file names (no folder) of
// the regular files in the folder, in any order; `input` is that folder, or a printf
// pattern when its last component contains '%'. Same filtering, numbering, order,
// gaps and errors as listSequence (which calls the same code), except that every
// name is taken for a regular file.
SequenceListing listSequenceNames(const std::string& input, const std::vector<std::string>& names);

}  // namespace tutrace
