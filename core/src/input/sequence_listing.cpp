// Mask sequence listing: which files of a folder or printf pattern make up the
// sequence, their numbers and frames, the gaps, and a printable pattern.
//
// Decisions (see also sequence_listing.h):
// - Folder input lists regular files with a png/jpg/jpeg/bmp/tga/pgm/ppm/exr/tif/tiff
//   extension (case-insensitive; a TIFF in a folder is its first page); names
//   starting with '.' are skipped (editor and macOS "._" side files would otherwise
//   break the numbering).
// - A file input is a multi-frame file: a TIFF (.tif, .tiff), one frame per page, or a
//   video (video_decode.h), every frame; numbered from 0, without gaps.
// - The number of a file is the LAST run of digits in its stem (pattern input: the
//   text matched by the pattern's %d field, printf's output: an optional '-' and
//   digits). In a folder a '-' right before that run is a minus sign when it starts
//   the stem or follows '.' or '_' (shot.-002, shot_-1: printf's %04d of -2 and -1);
//   after anything else it separates words (shot-0001 is 1). If any file has no
//   number, ALL files are numbered by their position (0, 1, ...) in natural name
//   order (digit runs compared as numbers), with has_number false; nothing else is
//   reported for that case.
// - A number of more than 15 digits (kMaxFileNumber) is an error; a listing spanning
//   more than kMaxSequenceFrames frames is refused before anything is allocated over
//   the span.
// - Two files with the same number (shot.1.png, shot.01.png) are an error naming both.
// - A candidate frame file (image extension, or matching the pattern) that is not a
//   readable regular file, such as a dangling symlink, a symlink loop or a folder, is
//   an error naming it: leaving it out would shorten the shot or open a gap silently.
#include "tutrace/sequence_listing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>

#include "input/image_bytes.h"
#include "input/sequence_listing_detail.h"
#include "input/tiff_decode.h"
#include "input/video_decode.h"
#include "tutrace/error.h"

namespace tutrace {
namespace detail {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void badInput(const std::string& message, const std::string& path = {}, int frame = -1) {
  throw Error(ErrorKind::BadInput, message, path, frame);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isImageExtension(const fs::path& p) {
  static const char* const kExtensions[] = {".png", ".jpg", ".jpeg", ".bmp", ".tga", ".pgm", ".ppm", ".exr", ".tif", ".tiff"};
  const std::string ext = lower(p.extension().string());
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Natural order: digit runs compare as numbers, so "a9" < "a10"; ties fall back to
// plain comparison so the order is total.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (isDigit(a[i]) && isDigit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && isDigit(a[ie])) ++ie;
      while (je < b.size() && isDigit(b[je])) ++je;
      std::size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((i < a.size()) != (j < b.size())) return j < b.size();
  return a < b;
}

// One listed file plus where its number sits in the file name (to name missing files).
struct Entry {
  SequenceFile file;
  std::string name;           // file name without folder
  std::size_t digit_pos = 0;  // in `name`, the sign included
  std::size_t digit_len = 0;  // 0: no number
  std::string problem;        // why it is not a readable regular file; empty if it is
};

// A folder entry that is not a regular file, and why (e.g. "dangling symlink ...").
struct UnreadableName {
  std::string name;
  std::string problem;
};

constexpr std::size_t kMaxNumberDigits = 15;  // the digits of kMaxFileNumber

// Sets the number of `e` from its field name[pos, pos + len): an optional '-' and digits.
void setNumber(Entry& e, std::size_t pos, std::size_t len) {
  const std::string field = e.name.substr(pos, len);
  const bool negative = field[0] == '-';
  const std::string digits = field.substr(negative ? 1 : 0);
  if (digits.size() > kMaxNumberDigits)
    badInput("file number " + field + " of " + e.file.path + " has more than " + std::to_string(kMaxNumberDigits) +
                 " digits, too long for a frame number",
             e.file.path);
  const long long magnitude = std::stoll(digits);
  e.file.number = negative ? -magnitude : magnitude;
  e.file.has_number = true;
  e.digit_pos = pos;
  e.digit_len = len;
}

// Last digit run of the stem of `name`, with its minus sign: a '-' right before the run
// that starts the stem or follows '.' or '_' (shot.-002, shot_-1); after a word or a
// digit a '-' is a separator (shot-0001 is 1).
void findNumber(Entry& e) {
  // The name without its extension, so that positions in it are positions in the name.
  const std::string stem = e.name.substr(0, e.name.size() - fs::path(e.name).extension().string().size());
  std::size_t end = stem.size();
  while (end > 0 && !isDigit(stem[end - 1])) --end;
  std::size_t begin = end;
  while (begin > 0 && isDigit(stem[begin - 1])) --begin;
  if (begin == end) return;
  if (begin > 0 && stem[begin - 1] == '-' && (begin == 1 || stem[begin - 2] == '.' || stem[begin - 2] == '_')) --begin;
  setNumber(e, begin, end - begin);
}

struct Pattern {
  std::string prefix, suffix;
  std::size_t width = 1;
};

// Parses the file-name part of a printf pattern: exactly one %d, %Nd or %0Nd; "%%" is a
// literal percent sign.
Pattern parsePattern(const std::string& name, const std::string& input) {
  Pattern p;
  std::string* out = &p.prefix;
  bool seen = false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') {
      *out += name[i];
      continue;
    }
    if (i + 1 < name.size() && name[i + 1] == '%') {
      *out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < name.size() && isDigit(name[j])) ++j;
    if (j >= name.size() || name[j] != 'd' || seen)
      badInput("invalid sequence pattern " + input + ": expected exactly one %d, %Nd or %0Nd field", input);
    std::string digits = name.substr(i + 1, j - i - 1);
    p.width = digits.empty() ? 1 : std::max<std::size_t>(1, std::stoul(digits.substr(0, 6)));
    seen = true;
    out = &p.suffix;
    i = j;
  }
  if (!seen) badInput("invalid sequence pattern " + input + ": no %d field", input);
  return p;
}

// `number` written like the number field `model` of a listed file ("0042", "-007",
// "12"): zero-padded to the field's width, the sign included (printf's %0Nd), when
// the field starts with a padding zero; else as is.
std::string formatNumberLike(long long number, const std::string& model) {
  const std::size_t sign = !model.empty() && model[0] == '-' ? 1 : 0;
  const bool padded = model.size() > sign + 1 && model[sign] == '0';
  std::string digits = std::to_string(number < 0 ? -number : number);  // |number| < 10^15
  const std::size_t width = padded ? model.size() - (number < 0 ? 1 : 0) : 1;
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return number < 0 ? "-" + digits : digits;
}

// "a.png (frame 3)".
std::string describeFile(const SequenceFile& file) { return file.path + " (frame " + std::to_string(file.frame) + ")"; }

// Refuses a listing over kMaxSequenceFrames frames before any table over its frames.
void checkSpan(const std::vector<Entry>& entries, bool numbered) {
  const SequenceFile& first = entries.front().file;
  const SequenceFile& last = entries.back().file;
  const long long span = last.number - first.number + 1;  // |number| < 10^15: no overflow
  if (span <= kMaxSequenceFrames) return;
  const std::string numbers =
      numbered ? ", file numbers " + std::to_string(first.number) + " to " + std::to_string(last.number) : "";
  badInput("the sequence spans " + std::to_string(span) + " frames (frames 0.." + std::to_string(span - 1) + numbers +
               ": " + first.path + " to " + last.path + "); the limit is " + std::to_string(kMaxSequenceFrames) +
               " frames per sequence",
           last.path);
}

// Refuses the lowest-numbered candidate frame file that cannot be read as a file.
void checkReadable(const std::vector<Entry>& entries) {
  for (const Entry& e : entries)
    if (!e.problem.empty())
      badInput(describeFile(e.file) + ": " + e.problem + "; every frame of a sequence must be a readable image file",
               e.file.path, e.file.frame);
}

// Everything listSequence does after reading the folder: filter, number, order, find
// the gaps. `names` are the regular files of `dir`, in any order. No disk access, so
// the sequence scanner fuzz target drives it directly (via listSequenceNames).
// The entry for the folder entry `name` when it is a candidate frame file (an image
// extension, or matching `pattern`), numbered; nullopt otherwise.
std::optional<Entry> candidate(const std::string& name, const fs::path& dir, const std::optional<Pattern>& pattern) {
  Entry e;
  e.name = name;
  if (e.name.empty() || e.name[0] == '.') return std::nullopt;
  e.file.path = (dir / e.name).string();
  if (pattern) {
    const Pattern& p = *pattern;
    if (e.name.size() < p.prefix.size() + p.suffix.size() + p.width) return std::nullopt;
    if (e.name.compare(0, p.prefix.size(), p.prefix) != 0) return std::nullopt;
    if (e.name.compare(e.name.size() - p.suffix.size(), p.suffix.size(), p.suffix) != 0) return std::nullopt;
    // The field is what printf writes: an optional '-' and digits, the width counting the sign.
    const std::string field = e.name.substr(p.prefix.size(), e.name.size() - p.prefix.size() - p.suffix.size());
    const std::size_t sign = field[0] == '-' ? 1 : 0;
    if (field.size() == sign || !std::all_of(field.begin() + static_cast<std::ptrdiff_t>(sign), field.end(), isDigit))
      return std::nullopt;
    setNumber(e, p.prefix.size(), field.size());
  } else {
    if (!isImageExtension(fs::path(e.name))) return std::nullopt;
    findNumber(e);
  }
  return e;
}

DetailedListing orderNames(const std::string& input, const fs::path& dir, const std::optional<Pattern>& pattern,
                           const std::vector<std::string>& names, const std::vector<UnreadableName>& unreadable) {
  DetailedListing listing;
  listing.dir = dir;
  std::vector<Entry> entries;
  for (const std::string& name : names)
    if (std::optional<Entry> e = candidate(name, dir, pattern)) entries.push_back(std::move(*e));
  for (const UnreadableName& u : unreadable)
    if (std::optional<Entry> e = candidate(u.name, dir, pattern)) {
      e->problem = u.problem;
      entries.push_back(std::move(*e));
    }
  if (entries.empty()) {
    if (pattern) badInput("no file matches the sequence pattern " + input, input);
    badInput("no image (png, jpg, jpeg, bmp, tga, pgm, ppm, exr, tif, tiff) in folder " + input, input);
  }

  const bool all_numbered = std::all_of(entries.begin(), entries.end(), [](const Entry& e) { return e.file.has_number; });
  if (all_numbered) {
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.file.number != b.file.number ? a.file.number < b.file.number : a.name < b.name;
    });
  } else {
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return naturalLess(a.name, b.name); });
    for (std::size_t i = 0; i < entries.size(); ++i) {
      entries[i].file.number = static_cast<long long>(i);
      entries[i].file.has_number = false;
      entries[i].digit_len = 0;
    }
  }
  checkSpan(entries, all_numbered);
  const long long first = entries.front().file.number;
  for (Entry& e : entries) e.file.frame = static_cast<int>(e.file.number - first);  // < kMaxSequenceFrames
  checkReadable(entries);
  for (std::size_t i = 1; i < entries.size(); ++i)
    if (entries[i].file.number == entries[i - 1].file.number)
      badInput("two files have the same frame number " + std::to_string(entries[i].file.number) + ": " +
                   entries[i - 1].file.path + " and " + entries[i].file.path,
               entries[i].file.path);
  listing.pub.source_first_frame = first;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i > 0)
      for (int f = entries[i - 1].file.frame + 1; f < entries[i].file.frame; ++f) listing.pub.missing_frames.push_back(f);
    listing.pub.files.push_back(entries[i].file);
    listing.names.push_back({entries[i].name, entries[i].digit_pos, entries[i].digit_len});
  }

  if (pattern) {
    listing.pub.pattern = input;
  } else {
    // Describe the folder as a pattern when every file shares the text around its number.
    const Entry& e0 = entries.front();
    bool uniform = all_numbered;
    bool same_width = true;
    for (const Entry& e : entries) {
      if (!uniform) break;
      uniform = e.name.compare(0, e.digit_pos, e0.name, 0, e0.digit_pos) == 0 &&
                e.name.substr(e.digit_pos + e.digit_len) == e0.name.substr(e0.digit_pos + e0.digit_len);
      same_width = same_width && e.digit_len == e0.digit_len;
    }
    if (uniform) {
      std::string field = same_width && e0.digit_len > 1 ? "%0" + std::to_string(e0.digit_len) + "d" : "%d";
      listing.pub.pattern = (listing.dir / (e0.name.substr(0, e0.digit_pos) + field + e0.name.substr(e0.digit_pos + e0.digit_len))).string();
    } else {
      listing.pub.pattern = (listing.dir / "*").string() + " (" + std::to_string(entries.size()) + " images)";
    }
  }
  return listing;
}

// Why the folder entry `path`, not a regular file once symlinks are followed, cannot
// be a frame file.
std::string whyNotAFile(const fs::path& path) {
  std::error_code ec;
  const bool is_link = fs::is_symlink(fs::symlink_status(path, ec));
  const fs::file_status target = fs::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels) return "symlink loop (following it never reaches a file)";
  if (is_link && target.type() == fs::file_type::not_found) {
    std::error_code link_ec;
    return "dangling symlink (its target " + fs::read_symlink(path, link_ec).string() + " does not exist)";
  }
  if (ec) return "cannot be read (" + ec.message() + ")";
  if (fs::is_directory(target)) return is_link ? "is a symlink to a folder" : "is a folder";
  return is_link ? "is a symlink to something that is not a regular file" : "is not a regular file";
}

bool isTiffPath(const fs::path& p) {
  const std::string ext = lower(p.extension().string());
  return ext == ".tif" || ext == ".tiff";
}

// The frames of one multi-frame file: TIFF pages or video frames, numbered from 0.
DetailedListing multiFrameListing(const std::string& input) {
  const ImageFile file(input, 0);
  DetailedListing listing;
  const fs::path path(input);
  listing.dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  int frames = 0;
  if (isTiffPath(path)) {
    frames = countTiffPages(file.source(), kMaxSequenceFrames);
    listing.pub.pattern = input + " (" + std::to_string(frames) + (frames == 1 ? " page)" : " pages)");
  } else {
    const VideoInfo info = probeVideo(file.source(), kMaxSequenceFrames);
    frames = info.frames;
    listing.pub.video = true;
    listing.pub.rate_numerator = info.rate_numerator;
    listing.pub.rate_denominator = info.rate_denominator;
    listing.pub.pattern = input + " (" + std::to_string(frames) + (frames == 1 ? " frame)" : " frames)");
  }
  for (int k = 0; k < frames; ++k) {
    listing.pub.files.push_back({input, k, true, k, k});
    listing.names.push_back({path.filename().string(), 0, 0});
  }
  return listing;
}

}  // namespace

DetailedListing listSequenceDetailed(const std::string& input) {
  std::error_code ec;
  const fs::path in(input);
  const bool is_dir = fs::is_directory(in, ec);
  fs::path dir;
  std::optional<Pattern> pattern;
  if (is_dir) {
    dir = in;
  } else if (in.filename().string().find('%') != std::string::npos) {
    dir = in.has_parent_path() ? in.parent_path() : fs::path(".");
    pattern = parsePattern(in.filename().string(), input);
    if (!fs::is_directory(dir, ec))
      badInput("input folder not found: " + dir.string() + " (from pattern " + input + ")", input);
  } else if (fs::exists(in, ec)) {
    if (isTiffPath(in) || isVideoPath(input)) return multiFrameListing(input);
    badInput("input " + input + " is a file; give its folder or a pattern such as dir/shot.%04d.png (a single file "
             "may be a multi-page TIFF or a video)", input);
  } else {
    badInput("input folder not found: " + input, input);
  }

  fs::directory_iterator it(dir, ec);
  std::vector<std::string> names;
  std::vector<UnreadableName> unreadable;
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    std::error_code fec;
    const std::string name = it->path().filename().string();
    if (it->is_regular_file(fec))
      names.push_back(name);
    else
      unreadable.push_back({name, whyNotAFile(it->path())});
  }
  if (ec) badInput("cannot list folder " + dir.string() + ": " + ec.message(), dir.string());
  return orderNames(input, dir, pattern, names, unreadable);
}

std::string expectedPath(const DetailedListing& listing, int frame) {
  std::size_t model = 0;
  for (std::size_t i = 0; i < listing.pub.files.size(); ++i)
    if (listing.pub.files[i].frame < frame) model = i;
  const ListedName& name = listing.names[model];
  const long long number = listing.pub.source_first_frame + frame;
  std::string path = name.name;
  path.replace(name.digit_pos, name.digit_len, formatNumberLike(number, name.name.substr(name.digit_pos, name.digit_len)));
  return (listing.dir / path).string();
}

}  // namespace detail

SequenceListing listSequence(const std::string& input) { return detail::listSequenceDetailed(input).pub; }

SequenceListing listSequenceNames(const std::string& input, const std::vector<std::string>& names) {
  const std::filesystem::path in(input);
  std::optional<detail::Pattern> pattern;
  std::filesystem::path dir = in;
  if (in.filename().string().find('%') != std::string::npos) {
    dir = in.has_parent_path() ? in.parent_path() : std::filesystem::path(".");
    pattern = detail::parsePattern(in.filename().string(), input);
  }
  return detail::orderNames(input, dir, pattern, names, {}).pub;
}

}  // namespace tutrace
